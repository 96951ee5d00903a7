#pragma once
// The Multi-RNN network (spec §3.3): embedding + dropout, GRU final state, then the shared
// layer, per-level heads and the level head.

#include <array>
#include <vector>

#include "strata/model_file.hpp"
#include "strata/nn/grounder_options.hpp"
#include "strata/nn/gru_encoder.hpp"
#include "strata/nn/multi_level_heads.hpp"

namespace strata::multi_rnn {

struct MultiRnnSizes {
  int vocabulary = 2;
  int embedding = 30;
  int gru = 50;
  int hidden1 = 60;
  int hidden2 = 50;
  int level_hidden = 20;
  std::array<int, kNumLevels> classes{};
  double keep_probability = 0.5;

  void write(BinaryWriter* writer) const;
  /// Throws ModelFileError on implausible sizes.
  static MultiRnnSizes read(BinaryReader* reader);
};

template <class Scalar>
class MultiRnnNetwork {
 public:
  using Sizes = MultiRnnSizes;
  static Sizes make_sizes(const nn::GrounderOptions& options, int vocabulary,
                          const std::array<int, kNumLevels>& classes);

  explicit MultiRnnNetwork(const Sizes& sizes);
  void initialize(double stddev, nn::Random* random);
  /// One level-`level` minibatch: CE(level head k) + CE(level head); accumulates gradients of
  /// level_parameters(level). Sentences are cut to `max_length` tokens.
  Scalar train_step(const std::vector<const std::vector<int>*>& sentences, int level,
                    const std::vector<int>& labels, int max_length, nn::Random* random);
  typename nn::MultiLevelHeads<Scalar>::Prediction predict(
      const std::vector<const std::vector<int>*>& sentences, int max_length) const;

  nn::ParameterList<Scalar> level_parameters(int level);
  nn::ParameterList<Scalar> parameters();
  const Sizes& sizes() const { return sizes_; }

 private:
  Sizes sizes_;
  nn::GruEncoder<Scalar> encoder_;
  nn::MultiLevelHeads<Scalar> heads_;
};

extern template class MultiRnnNetwork<float>;
extern template class MultiRnnNetwork<double>;

}  // namespace strata::multi_rnn
