// Sentence encoder -> MultiLevelHeads forward and backward.
#include "strata/nn/multi_level_network.hpp"

namespace strata::nn {

template <class Scalar, class Encoder>
void MultiLevelNetwork<Scalar, Encoder>::initialize(double stddev, Random* random) {
  encoder_.initialize(stddev, random);
  heads_.initialize(stddev, random);
}

template <class Scalar, class Encoder>
Scalar MultiLevelNetwork<Scalar, Encoder>::train_step(
    const std::vector<const std::vector<int>*>& sentences, int level,
    const std::vector<int>& labels, int max_length, Random* random) {
  typename Encoder::Cache encoder_cache;
  const Matrix<Scalar> encoding = encoder_.forward(sentences, max_length, random, &encoder_cache);
  Matrix<Scalar> d_encoding;
  const Scalar loss = heads_.train_step(encoding, level, labels, random, &d_encoding);
  encoder_.backward(d_encoding, &encoder_cache);
  return loss;
}

template <class Scalar, class Encoder>
typename MultiLevelHeads<Scalar>::Prediction MultiLevelNetwork<Scalar, Encoder>::predict(
    const std::vector<const std::vector<int>*>& sentences, int max_length) const {
  return heads_.predict(encoder_.forward(sentences, max_length, nullptr, nullptr));
}

template <class Scalar, class Encoder>
ParameterList<Scalar> MultiLevelNetwork<Scalar, Encoder>::level_parameters(int level) {
  ParameterList<Scalar> list = encoder_.parameters();
  for (Parameter<Scalar>* parameter : heads_.level_parameters(level)) list.push_back(parameter);
  return list;
}

template <class Scalar, class Encoder>
ParameterList<Scalar> MultiLevelNetwork<Scalar, Encoder>::parameters() {
  ParameterList<Scalar> list = encoder_.parameters();
  for (Parameter<Scalar>* parameter : heads_.parameters()) list.push_back(parameter);
  return list;
}

template class MultiLevelNetwork<float, BagOfWordsEncoder<float>>;
template class MultiLevelNetwork<double, BagOfWordsEncoder<double>>;
template class MultiLevelNetwork<float, GruEncoder<float>>;
template class MultiLevelNetwork<double, GruEncoder<double>>;

}  // namespace strata::nn
