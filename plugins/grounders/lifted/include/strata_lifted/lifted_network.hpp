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
  /// The same from the sentences' encodings [gru x sentences] (e.g. the encoder's
  /// GruInference's); thread-safe.
  std::array<nn::Matrix<Scalar>, kHeads> predict_encoded(const nn::Matrix<Scalar>& encoding) const;

  const nn::GruEncoder<Scalar>& encoder() const { return encoder_; }

  nn::ParameterList<Scalar> parameters();
  const LiftedSizes& sizes() const { return sizes_; }

 private:
  LiftedSizes sizes_;
  nn::GruEncoder<Scalar> encoder_;
  nn::Dense<Scalar> hidden_;
  nn::Dropout<Scalar> hidden_dropout_;
  std::array<nn::Dense<Scalar>, kHeads> heads_;
};

extern template class LiftedNetwork<float>;
extern template class LiftedNetwork<double>;

}  // namespace strata::lifted
