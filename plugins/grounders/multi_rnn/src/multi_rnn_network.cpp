// Multi-RNN forward and backward.
#include "strata_multi_rnn/multi_rnn_network.hpp"

#include <string>

namespace strata::multi_rnn {

void MultiRnnSizes::write(BinaryWriter* writer) const {
  for (const int size : {vocabulary, embedding, gru, hidden1, hidden2, level_hidden, classes[0],
                         classes[1], classes[2]}) {
    writer->u32(static_cast<std::uint32_t>(size));
  }
  writer->f64(keep_probability);
}

MultiRnnSizes MultiRnnSizes::read(BinaryReader* reader) {
  MultiRnnSizes sizes;
  for (int* size : {&sizes.vocabulary, &sizes.embedding, &sizes.gru, &sizes.hidden1, &sizes.hidden2,
                    &sizes.level_hidden, &sizes.classes[0], &sizes.classes[1], &sizes.classes[2]}) {
    const std::uint32_t value = reader->u32();
    if (value > (1u << 24)) throw ModelFileError("implausible layer size " + std::to_string(value));
    *size = static_cast<int>(value);
  }
  if (sizes.vocabulary < 2 || sizes.embedding == 0 || sizes.gru == 0 || sizes.hidden1 == 0 ||
      sizes.hidden2 == 0 || sizes.level_hidden == 0) {
    throw ModelFileError("model has a zero layer size");
  }
  sizes.keep_probability = reader->f64();
  return sizes;
}

template <class Scalar>
MultiRnnSizes MultiRnnNetwork<Scalar>::make_sizes(const nn::GrounderOptions& options,
                                                  int vocabulary,
                                                  const std::array<int, kNumLevels>& classes) {
  Sizes sizes;
  sizes.vocabulary = vocabulary;
  sizes.embedding = options.embedding_size;
  sizes.gru = options.gru_size;
  sizes.hidden1 = options.hidden1_size;
  sizes.hidden2 = options.hidden2_size;
  sizes.level_hidden = options.level_hidden_size;
  sizes.classes = classes;
  sizes.keep_probability = options.keep_probability;
  return sizes;
}

namespace {

nn::MultiLevelHeadSizes head_sizes(const MultiRnnSizes& sizes) {
  nn::MultiLevelHeadSizes heads;
  heads.input = sizes.gru;
  heads.shared = sizes.hidden1;
  heads.head_hidden = sizes.hidden2;
  heads.level_hidden = sizes.level_hidden;
  heads.classes = sizes.classes;
  heads.keep_probability = sizes.keep_probability;
  return heads;
}

}  // namespace

template <class Scalar>
MultiRnnNetwork<Scalar>::MultiRnnNetwork(const Sizes& sizes)
    : sizes_(sizes),
      encoder_(sizes.vocabulary, sizes.embedding, sizes.gru, sizes.keep_probability),
      heads_(head_sizes(sizes)) {}

template <class Scalar>
void MultiRnnNetwork<Scalar>::initialize(double stddev, nn::Random* random) {
  encoder_.initialize(stddev, random);
  heads_.initialize(stddev, random);
}

template <class Scalar>
Scalar MultiRnnNetwork<Scalar>::train_step(const std::vector<const std::vector<int>*>& sentences,
                                           int level, const std::vector<int>& labels,
                                           int max_length, nn::Random* random) {
  typename nn::GruEncoder<Scalar>::Cache encoder_cache;
  const nn::Matrix<Scalar> encoding =
      encoder_.forward(sentences, max_length, random, &encoder_cache);
  nn::Matrix<Scalar> d_encoding;
  const Scalar loss = heads_.train_step(encoding, level, labels, random, &d_encoding);
  encoder_.backward(d_encoding, &encoder_cache);
  return loss;
}

template <class Scalar>
typename nn::MultiLevelHeads<Scalar>::Prediction MultiRnnNetwork<Scalar>::predict(
    const std::vector<const std::vector<int>*>& sentences, int max_length) const {
  return heads_.predict(encoder_.forward(sentences, max_length, nullptr, nullptr));
}

template <class Scalar>
nn::ParameterList<Scalar> MultiRnnNetwork<Scalar>::level_parameters(int level) {
  nn::ParameterList<Scalar> list = encoder_.parameters();
  for (nn::Parameter<Scalar>* parameter : heads_.level_parameters(level)) list.push_back(parameter);
  return list;
}

template <class Scalar>
nn::ParameterList<Scalar> MultiRnnNetwork<Scalar>::parameters() {
  nn::ParameterList<Scalar> list = encoder_.parameters();
  for (nn::Parameter<Scalar>* parameter : heads_.parameters()) list.push_back(parameter);
  return list;
}

template class MultiRnnNetwork<float>;
template class MultiRnnNetwork<double>;

}  // namespace strata::multi_rnn
