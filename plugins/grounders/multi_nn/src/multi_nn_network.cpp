// Multi-NN forward and backward.
#include "strata_multi_nn/multi_nn_network.hpp"

#include <string>

namespace strata::multi_nn {

void MultiNnSizes::write(BinaryWriter* writer) const {
  for (const int size : {vocabulary, embedding, hidden1, hidden2, level_hidden, classes[0],
                         classes[1], classes[2]}) {
    writer->u32(static_cast<std::uint32_t>(size));
  }
  writer->f64(keep_probability);
}

MultiNnSizes MultiNnSizes::read(BinaryReader* reader) {
  MultiNnSizes sizes;
  for (int* size : {&sizes.vocabulary, &sizes.embedding, &sizes.hidden1, &sizes.hidden2,
                    &sizes.level_hidden, &sizes.classes[0], &sizes.classes[1], &sizes.classes[2]}) {
    const std::uint32_t value = reader->u32();
    if (value > (1u << 24)) throw ModelFileError("implausible layer size " + std::to_string(value));
    *size = static_cast<int>(value);
  }
  if (sizes.vocabulary < 2 || sizes.embedding == 0 || sizes.hidden1 == 0 || sizes.hidden2 == 0 ||
      sizes.level_hidden == 0) {
    throw ModelFileError("model has a zero layer size");
  }
  sizes.keep_probability = reader->f64();
  return sizes;
}

template <class Scalar>
MultiNnSizes MultiNnNetwork<Scalar>::make_sizes(const nn::GrounderOptions& options, int vocabulary,
                                                const std::array<int, kNumLevels>& classes) {
  Sizes sizes;
  sizes.vocabulary = vocabulary;
  sizes.embedding = options.embedding_size;
  sizes.hidden1 = options.hidden1_size;
  sizes.hidden2 = options.hidden2_size;
  sizes.level_hidden = options.level_hidden_size;
  sizes.classes = classes;
  sizes.keep_probability = options.keep_probability;
  return sizes;
}

namespace {

nn::MultiLevelHeadSizes head_sizes(const MultiNnSizes& sizes) {
  nn::MultiLevelHeadSizes heads;
  heads.input = sizes.embedding;
  heads.shared = sizes.hidden1;
  heads.head_hidden = sizes.hidden2;
  heads.level_hidden = sizes.level_hidden;
  heads.classes = sizes.classes;
  heads.keep_probability = sizes.keep_probability;
  return heads;
}

}  // namespace

template <class Scalar>
MultiNnNetwork<Scalar>::MultiNnNetwork(const Sizes& sizes)
    : sizes_(sizes),
      embedding_("embedding", sizes.vocabulary, sizes.embedding),
      embedding_dropout_(sizes.keep_probability),
      heads_(head_sizes(sizes)) {}

template <class Scalar>
void MultiNnNetwork<Scalar>::initialize(double stddev, nn::Random* random) {
  embedding_.initialize(stddev, random);
  heads_.initialize(stddev, random);
}

template <class Scalar>
Scalar MultiNnNetwork<Scalar>::train_step(const std::vector<const std::vector<int>*>& sentences,
                                          int level, const std::vector<int>& labels,
                                          int /*max_length*/, nn::Random* random) {
  typename nn::Dropout<Scalar>::Cache dropout_cache;
  const nn::Matrix<Scalar> summed = embedding_.bag_sum(sentences);
  const nn::Matrix<Scalar> dropped = embedding_dropout_.forward(summed, random, &dropout_cache);
  nn::Matrix<Scalar> d_dropped;
  const Scalar loss = heads_.train_step(dropped, level, labels, random, &d_dropped);
  embedding_.backward_bag_sum(sentences, embedding_dropout_.backward(d_dropped, dropout_cache));
  return loss;
}

template <class Scalar>
typename nn::MultiLevelHeads<Scalar>::Prediction MultiNnNetwork<Scalar>::predict(
    const std::vector<const std::vector<int>*>& sentences, int /*max_length*/) const {
  return heads_.predict(embedding_.bag_sum(sentences));
}

template <class Scalar>
nn::ParameterList<Scalar> MultiNnNetwork<Scalar>::level_parameters(int level) {
  nn::ParameterList<Scalar> list = embedding_.parameters();
  for (nn::Parameter<Scalar>* parameter : heads_.level_parameters(level)) list.push_back(parameter);
  return list;
}

template <class Scalar>
nn::ParameterList<Scalar> MultiNnNetwork<Scalar>::parameters() {
  nn::ParameterList<Scalar> list = embedding_.parameters();
  for (nn::Parameter<Scalar>* parameter : heads_.parameters()) list.push_back(parameter);
  return list;
}

template class MultiNnNetwork<float>;
template class MultiNnNetwork<double>;

}  // namespace strata::multi_nn
