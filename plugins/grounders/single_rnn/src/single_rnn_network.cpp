// Single-RNN forward and backward.
#include "strata_single_rnn/single_rnn_network.hpp"

#include "strata/nn/softmax_cross_entropy.hpp"

namespace strata::single_rnn {

template <class Scalar>
SingleRnnNetwork<Scalar>::SingleRnnNetwork(const SingleRnnSizes& sizes)
    : sizes_(sizes),
      encoder_(sizes.vocabulary, sizes.embedding, sizes.gru, sizes.keep_probability),
      hidden1_("hidden1", sizes.gru, sizes.hidden1, nn::Activation::kRelu),
      hidden2_("hidden2", sizes.hidden1, sizes.hidden2, nn::Activation::kRelu),
      hidden2_dropout_(sizes.keep_probability),
      output_("output", sizes.hidden2, sizes.classes, nn::Activation::kLinear) {}

template <class Scalar>
void SingleRnnNetwork<Scalar>::initialize(double stddev, nn::Random* random) {
  encoder_.initialize(stddev, random);
  hidden1_.initialize(stddev, random);
  hidden2_.initialize(stddev, random);
  output_.initialize(stddev, random);
}

template <class Scalar>
Scalar SingleRnnNetwork<Scalar>::train_step(const std::vector<const std::vector<int>*>& sentences,
                                            const std::vector<int>& labels, int max_length,
                                            nn::Random* random) {
  typename nn::GruEncoder<Scalar>::Cache encoder_cache;
  typename nn::Dense<Scalar>::Cache hidden1_cache, hidden2_cache, output_cache;
  typename nn::Dropout<Scalar>::Cache dropout_cache;
  const nn::Matrix<Scalar> encoding =
      encoder_.forward(sentences, max_length, random, &encoder_cache);
  const nn::Matrix<Scalar> hidden1 = hidden1_.forward(encoding, &hidden1_cache);
  const nn::Matrix<Scalar> hidden2 = hidden2_.forward(hidden1, &hidden2_cache);
  const nn::Matrix<Scalar> dropped = hidden2_dropout_.forward(hidden2, random, &dropout_cache);
  const nn::Matrix<Scalar> logits = output_.forward(dropped, &output_cache);
  nn::Matrix<Scalar> d_logits;
  const Scalar loss = nn::softmax_cross_entropy(logits, labels, &d_logits);
  const nn::Matrix<Scalar> d_dropped = output_.backward(d_logits, output_cache);
  const nn::Matrix<Scalar> d_hidden2 = hidden2_dropout_.backward(d_dropped, dropout_cache);
  const nn::Matrix<Scalar> d_hidden1 = hidden2_.backward(d_hidden2, hidden2_cache);
  encoder_.backward(hidden1_.backward(d_hidden1, hidden1_cache), &encoder_cache);
  return loss;
}

template <class Scalar>
nn::Matrix<Scalar> SingleRnnNetwork<Scalar>::predict(
    const std::vector<const std::vector<int>*>& sentences, int max_length) const {
  const nn::Matrix<Scalar> encoding = encoder_.forward(sentences, max_length, nullptr, nullptr);
  const nn::Matrix<Scalar> hidden = hidden2_.forward(hidden1_.forward(encoding, nullptr), nullptr);
  return nn::softmax_columns<Scalar>(output_.forward(hidden, nullptr));
}

template <class Scalar>
nn::ParameterList<Scalar> SingleRnnNetwork<Scalar>::parameters() {
  nn::ParameterList<Scalar> list = encoder_.parameters();
  for (auto* layer : {&hidden1_, &hidden2_, &output_}) {
    for (nn::Parameter<Scalar>* parameter : layer->parameters()) list.push_back(parameter);
  }
  return list;
}

template class SingleRnnNetwork<float>;
template class SingleRnnNetwork<double>;

}  // namespace strata::single_rnn
