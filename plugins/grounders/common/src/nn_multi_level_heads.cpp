// Shared layer, per-level heads and the level head of the Multi models.
#include <stdexcept>
#include <string>

#include "strata/nn/multi_level_heads.hpp"
#include "strata/nn/softmax_cross_entropy.hpp"

namespace strata::nn {

template <class Scalar>
MultiLevelHeads<Scalar>::MultiLevelHeads(const MultiLevelHeadSizes& sizes)
    : sizes_(sizes),
      shared_("shared", sizes.input, sizes.shared, Activation::kRelu),
      level_hidden_("level_hidden", sizes.shared, sizes.level_hidden, Activation::kRelu),
      level_output_("level_output", sizes.level_hidden, kNumLevels, Activation::kLinear),
      head_dropout_(sizes.keep_probability) {
  for (int level = 0; level < kNumLevels; ++level) {
    const std::string name = "head" + std::to_string(level);
    head_hidden_[level] =
        Dense<Scalar>(name + "_hidden", sizes.shared, sizes.head_hidden, Activation::kRelu);
    head_output_[level] = Dense<Scalar>(name + "_output", sizes.head_hidden, sizes.classes[level],
                                        Activation::kLinear);
  }
}

template <class Scalar>
void MultiLevelHeads<Scalar>::initialize(double stddev, Random* random) {
  shared_.initialize(stddev, random);
  for (int level = 0; level < kNumLevels; ++level) {
    head_hidden_[level].initialize(stddev, random);
    head_output_[level].initialize(stddev, random);
  }
  level_hidden_.initialize(stddev, random);
  level_output_.initialize(stddev, random);
}

template <class Scalar>
Scalar MultiLevelHeads<Scalar>::train_step(const Matrix<Scalar>& encoding, int level,
                                           const std::vector<int>& labels, Random* random,
                                           Matrix<Scalar>* d_encoding) {
  if (level < 0 || level >= kNumLevels || sizes_.classes[level] == 0) {
    throw std::invalid_argument("MultiLevelHeads: no head for level " + std::to_string(level));
  }
  Cache cache;
  const Matrix<Scalar> shared = shared_.forward(encoding, &cache.shared);
  const Matrix<Scalar> head_hidden = head_hidden_[level].forward(shared, &cache.head_hidden);
  const Matrix<Scalar> head_dropped =
      head_dropout_.forward(head_hidden, random, &cache.head_dropout);
  const Matrix<Scalar> head_logits = head_output_[level].forward(head_dropped, &cache.head_output);
  const Matrix<Scalar> level_hidden = level_hidden_.forward(shared, &cache.level_hidden);
  const Matrix<Scalar> level_logits = level_output_.forward(level_hidden, &cache.level_output);

  Matrix<Scalar> d_head_logits;
  Matrix<Scalar> d_level_logits;
  const std::vector<int> level_targets(labels.size(), level);
  const Scalar loss = softmax_cross_entropy(head_logits, labels, &d_head_logits) +
                      softmax_cross_entropy(level_logits, level_targets, &d_level_logits);

  Matrix<Scalar> d_shared = head_hidden_[level].backward(
      head_dropout_.backward(head_output_[level].backward(d_head_logits, cache.head_output),
                             cache.head_dropout),
      cache.head_hidden);
  d_shared += level_hidden_.backward(level_output_.backward(d_level_logits, cache.level_output),
                                     cache.level_hidden);
  *d_encoding = shared_.backward(d_shared, cache.shared);
  return loss;
}

template <class Scalar>
typename MultiLevelHeads<Scalar>::Prediction MultiLevelHeads<Scalar>::predict(
    const Matrix<Scalar>& encoding) const {
  Prediction prediction;
  const Matrix<Scalar> shared = shared_.forward(encoding, nullptr);
  prediction.level_probabilities = softmax_columns<Scalar>(
      level_output_.forward(level_hidden_.forward(shared, nullptr), nullptr));
  for (int level = 0; level < kNumLevels; ++level) {
    if (sizes_.classes[level] == 0) continue;
    prediction.label_probabilities[level] = softmax_columns<Scalar>(
        head_output_[level].forward(head_hidden_[level].forward(shared, nullptr), nullptr));
  }
  return prediction;
}

template <class Scalar>
ParameterList<Scalar> MultiLevelHeads<Scalar>::level_parameters(int level) {
  ParameterList<Scalar> list = shared_.parameters();
  for (auto* layer : {&head_hidden_[level], &head_output_[level], &level_hidden_, &level_output_}) {
    for (Parameter<Scalar>* parameter : layer->parameters()) list.push_back(parameter);
  }
  return list;
}

template <class Scalar>
ParameterList<Scalar> MultiLevelHeads<Scalar>::parameters() {
  ParameterList<Scalar> list = shared_.parameters();
  for (int level = 0; level < kNumLevels; ++level) {
    for (auto* layer : {&head_hidden_[level], &head_output_[level]}) {
      for (Parameter<Scalar>* parameter : layer->parameters()) list.push_back(parameter);
    }
  }
  for (auto* layer : {&level_hidden_, &level_output_}) {
    for (Parameter<Scalar>* parameter : layer->parameters()) list.push_back(parameter);
  }
  return list;
}

template class MultiLevelHeads<float>;
template class MultiLevelHeads<double>;

}  // namespace strata::nn
