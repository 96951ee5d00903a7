// The lifted network's forward and backward passes.
#include "strata_lifted/lifted_network.hpp"

#include <string>
#include <utility>

#include "strata/nn/small_product.hpp"
#include "strata/nn/softmax_cross_entropy.hpp"

namespace strata::lifted {

namespace {

constexpr const char* kHeadNames[kHeads] = {"level", "template", "agent_region", "block_region",
                                            "joint"};

// Mean cross-entropy over the columns that have a target; d_logits is zero elsewhere.
template <class Scalar>
Scalar masked_cross_entropy(const nn::Matrix<Scalar>& logits, const std::vector<int>& targets,
                            nn::Matrix<Scalar>* d_logits) {
  d_logits->setZero(logits.rows(), logits.cols());
  std::vector<int> columns;
  std::vector<int> labels;
  for (int b = 0; b < static_cast<int>(targets.size()); ++b) {
    if (targets[b] == kNoTarget) continue;
    columns.push_back(b);
    labels.push_back(targets[b]);
  }
  if (columns.empty()) return Scalar(0);
  nn::Matrix<Scalar> picked(logits.rows(), static_cast<int>(columns.size()));
  for (int j = 0; j < static_cast<int>(columns.size()); ++j) picked.col(j) = logits.col(columns[j]);
  nn::Matrix<Scalar> d_picked;
  const Scalar loss = nn::softmax_cross_entropy(picked, labels, &d_picked);
  // Mean over the labelled columns, scaled to the batch so every head weighs by its share.
  const Scalar share = static_cast<Scalar>(columns.size()) / static_cast<Scalar>(targets.size());
  for (int j = 0; j < static_cast<int>(columns.size()); ++j)
    d_logits->col(columns[j]) = d_picked.col(j) * share;
  return loss * share;
}

}  // namespace

template <class Scalar>
LiftedNetwork<Scalar>::LiftedNetwork(const LiftedSizes& sizes)
    : sizes_(sizes),
      encoder_(sizes.vocabulary, sizes.embedding, sizes.gru, sizes.keep_probability),
      hidden_("hidden", sizes.gru, sizes.hidden, nn::Activation::kRelu),
      hidden_dropout_(sizes.keep_probability) {
  for (int head = 0; head < kHeads; ++head) {
    heads_[head] = nn::Dense<Scalar>(kHeadNames[head], sizes.hidden, sizes.classes[head],
                                     nn::Activation::kLinear);
  }
}

template <class Scalar>
void LiftedNetwork<Scalar>::initialize(double embedding_stddev, double dense_stddev,
                                       nn::Random* random) {
  encoder_.initialize(embedding_stddev, random);
  hidden_.initialize(dense_stddev, random);
  for (auto& head : heads_) head.initialize(dense_stddev, random);
}

template <class Scalar>
Scalar LiftedNetwork<Scalar>::train_step(const std::vector<const std::vector<int>*>& sentences,
                                         const std::array<std::vector<int>, kHeads>& targets,
                                         int max_length, nn::Random* random) {
  typename nn::GruEncoder<Scalar>::Cache encoder_cache;
  typename nn::Dense<Scalar>::Cache hidden_cache;
  typename nn::Dropout<Scalar>::Cache dropout_cache;
  const nn::Matrix<Scalar> encoding =
      encoder_.forward(sentences, max_length, random, &encoder_cache);
  const nn::Matrix<Scalar> hidden = hidden_.forward(encoding, &hidden_cache);
  const nn::Matrix<Scalar> dropped = hidden_dropout_.forward(hidden, random, &dropout_cache);
  nn::Matrix<Scalar> d_dropped = nn::Matrix<Scalar>::Zero(dropped.rows(), dropped.cols());
  Scalar loss = 0;
  for (int head = 0; head < kHeads; ++head) {
    typename nn::Dense<Scalar>::Cache head_cache;
    const nn::Matrix<Scalar> logits = heads_[head].forward(dropped, &head_cache);
    nn::Matrix<Scalar> d_logits;
    loss += masked_cross_entropy(logits, targets[head], &d_logits);
    d_dropped += heads_[head].backward(d_logits, head_cache);
  }
  const nn::Matrix<Scalar> d_hidden = hidden_dropout_.backward(d_dropped, dropout_cache);
  encoder_.backward(hidden_.backward(d_hidden, hidden_cache), &encoder_cache);
  return loss;
}

template <class Scalar>
std::array<nn::Matrix<Scalar>, kHeads> LiftedNetwork<Scalar>::predict(
    const std::vector<const std::vector<int>*>& sentences, int max_length) const {
  const nn::Matrix<Scalar> hidden =
      hidden_.forward(encoder_.forward(sentences, max_length, nullptr, nullptr), nullptr);
  std::array<nn::Matrix<Scalar>, kHeads> probabilities;
  for (int head = 0; head < kHeads; ++head)
    probabilities[head] = nn::softmax_columns<Scalar>(heads_[head].forward(hidden, nullptr));
  return probabilities;
}

template <class Scalar>
LiftedInference<Scalar> LiftedNetwork<Scalar>::inference() const {
  return LiftedInference<Scalar>(encoder_.inference(), hidden_, heads_);
}

template <class Scalar>
LiftedInference<Scalar>::LiftedInference(nn::GruInference<Scalar> encoder,
                                         const nn::Dense<Scalar>& hidden,
                                         const std::array<nn::Dense<Scalar>, kHeads>& heads)
    : encoder_(std::move(encoder)), hidden_(hidden) {
  for (int head = 0; head < kHeads; ++head)
    offsets_[head + 1] = offsets_[head] + heads[head].outputs();
  head_weights_.resize(offsets_[kHeads], hidden.outputs());
  head_bias_.resize(offsets_[kHeads], 1);
  for (int head = 0; head < kHeads; ++head) {
    head_weights_.middleRows(offsets_[head], heads[head].outputs()) = heads[head].weight();
    head_bias_.middleRows(offsets_[head], heads[head].outputs()) = heads[head].bias();
  }
}

template <class Scalar>
nn::Matrix<Scalar> LiftedInference<Scalar>::logits(
    const std::vector<const std::vector<int>*>& sentences, int max_length) const {
  const nn::Matrix<Scalar> hidden =
      hidden_.forward(encoder_.encode(sentences, max_length), nullptr);
  // One product for all heads: each head alone has too few rows for the few-column kernels.
  nn::Matrix<Scalar> logits(head_weights_.rows(), hidden.cols());
  nn::multiply<Scalar>(head_weights_, hidden, logits);
  logits.colwise() += head_bias_.col(0);
  return logits;
}

template <class Scalar>
std::array<nn::Matrix<Scalar>, kHeads> LiftedInference<Scalar>::probabilities(
    const nn::Matrix<Scalar>& logits) const {
  std::array<nn::Matrix<Scalar>, kHeads> probabilities;
  for (int head = 0; head < kHeads; ++head) {
    probabilities[head] = nn::softmax_columns<Scalar>(
        logits.middleRows(offsets_[head], offsets_[head + 1] - offsets_[head]));
  }
  return probabilities;
}

template <class Scalar>
std::array<nn::Matrix<Scalar>, kHeads> LiftedInference<Scalar>::predict(
    const std::vector<const std::vector<int>*>& sentences, int max_length) const {
  return probabilities(logits(sentences, max_length));
}

template <class Scalar>
nn::ParameterList<Scalar> LiftedNetwork<Scalar>::parameters() {
  nn::ParameterList<Scalar> list = encoder_.parameters();
  for (nn::Parameter<Scalar>* parameter : hidden_.parameters()) list.push_back(parameter);
  for (auto& head : heads_) {
    for (nn::Parameter<Scalar>* parameter : head.parameters()) list.push_back(parameter);
  }
  return list;
}

template class LiftedNetwork<float>;
template class LiftedNetwork<double>;
template class LiftedInference<float>;
template class LiftedInference<double>;

}  // namespace strata::lifted
