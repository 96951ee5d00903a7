#pragma once
// The lifted grounder's network: embedding + dropout, GRU, ReLU hidden layer, then five heads
// over the lifted structure of a goal: level, template (a move, agent, block, agent + block),
// the agent's region and the block's region (each a mention slot or a literal region), and the
// whole structure as one class (the structures seen in training: it keeps what the factored
// heads cannot, e.g. which slot goes with the agent when the block takes the other).

#include <array>
#include <vector>

#include "strata/nn/dense.hpp"
#include "strata/nn/dropout.hpp"
#include "strata/nn/gru_encoder.hpp"
#include "strata/nn/gru_inference.hpp"

namespace strata::lifted {

/// The heads, in output order.
enum Head : int {
  kLevelHead = 0,
  kTemplateHead = 1,
  kAgentRegionHead = 2,
  kBlockRegionHead = 3,
  kJointHead = 4
};
inline constexpr int kHeads = 5;
/// The factored heads, whose targets make up a joint class.
inline constexpr int kFactoredHeads = 4;

/// "No target" for a head in a training example (e.g. the agent region of a block-only goal).
inline constexpr int kNoTarget = -1;

struct LiftedSizes {
  int vocabulary = 2;
  int embedding = 30;
  int gru = 50;
  int hidden = 60;
  std::array<int, kHeads> classes{3, 7, 1, 1, 1};
  double keep_probability = 0.5;
};

template <class Scalar>
class LiftedInference;

template <class Scalar>
class LiftedNetwork {
 public:
  explicit LiftedNetwork(const LiftedSizes& sizes);

  void initialize(double embedding_stddev, double dense_stddev, nn::Random* random);
  /// Forward and backward of one minibatch; targets[h][b] is head h's class for sentence b or
  /// kNoTarget. Accumulates gradients; returns the summed mean losses of the heads.
  Scalar train_step(const std::vector<const std::vector<int>*>& sentences,
                    const std::array<std::vector<int>, kHeads>& targets, int max_length,
                    nn::Random* random);
  /// Per head, class probabilities [classes x sentences], no dropout; thread-safe.
  std::array<nn::Matrix<Scalar>, kHeads> predict(
      const std::vector<const std::vector<int>*>& sentences, int max_length) const;

  /// A snapshot of the weights as they are now for inference (see LiftedInference).
  LiftedInference<Scalar> inference() const;

  nn::ParameterList<Scalar> parameters();
  const LiftedSizes& sizes() const { return sizes_; }

 private:
  LiftedSizes sizes_;
  nn::GruEncoder<Scalar> encoder_;
  nn::Dense<Scalar> hidden_;
  nn::Dropout<Scalar> hidden_dropout_;
  std::array<nn::Dense<Scalar>, kHeads> heads_;
};

/// A trained network's inference: the encoder's GruInference (a per-word projection table and
/// aligned step weights), the hidden layer, and the five heads stacked into one product. The
/// same probabilities as LiftedNetwork::predict to rounding; a snapshot of the weights it was
/// made from, so make it again after they change.
template <class Scalar>
class LiftedInference {
 public:
  LiftedInference() = default;
  LiftedInference(nn::GruInference<Scalar> encoder, const nn::Dense<Scalar>& hidden,
                  const std::array<nn::Dense<Scalar>, kHeads>& heads);

  bool empty() const { return encoder_.empty(); }
  /// Per head, class probabilities [classes x sentences]; thread-safe.
  std::array<nn::Matrix<Scalar>, kHeads> predict(
      const std::vector<const std::vector<int>*>& sentences, int max_length) const;
  /// The heads' logits, one above the other [all classes x sentences].
  nn::Matrix<Scalar> logits(const std::vector<const std::vector<int>*>& sentences,
                            int max_length) const;
  /// Per head, the softmax of its rows of `logits` (as logits() stacks them).
  std::array<nn::Matrix<Scalar>, kHeads> probabilities(const nn::Matrix<Scalar>& logits) const;

 private:
  nn::GruInference<Scalar> encoder_;
  nn::Dense<Scalar> hidden_;
  nn::Matrix<Scalar> head_weights_;        // the heads' weights, one above the other
  nn::Matrix<Scalar> head_bias_;           // [all classes x 1]
  std::array<int, kHeads + 1> offsets_{};  // head h's rows: [offsets_[h], offsets_[h + 1])
};

extern template class LiftedNetwork<float>;
extern template class LiftedNetwork<double>;
extern template class LiftedInference<float>;
extern template class LiftedInference<double>;

}  // namespace strata::lifted
