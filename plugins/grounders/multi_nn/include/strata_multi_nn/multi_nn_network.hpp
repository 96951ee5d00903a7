#pragma once
// The Multi-NN network (spec §3.2): count bag-of-words x embedding (= sum of the words'
// embeddings), dropout, then the shared layer, per-level heads and the level head.

#include <array>
#include <vector>

#include "strata/model_file.hpp"
#include "strata/nn/dropout.hpp"
#include "strata/nn/embedding.hpp"
#include "strata/nn/grounder_options.hpp"
#include "strata/nn/multi_level_heads.hpp"

namespace strata::multi_nn {

struct MultiNnSizes {
  int vocabulary = 2;
  int embedding = 30;
  int hidden1 = 60;
  int hidden2 = 50;
  int level_hidden = 20;
  std::array<int, kNumLevels> classes{};
  double keep_probability = 0.5;

  void write(BinaryWriter* writer) const;
  /// Throws ModelFileError on implausible sizes.
  static MultiNnSizes read(BinaryReader* reader);
};

template <class Scalar>
class MultiNnNetwork {
 public:
  using Sizes = MultiNnSizes;
  static Sizes make_sizes(const nn::GrounderOptions& options, int vocabulary,
                          const std::array<int, kNumLevels>& classes);

  explicit MultiNnNetwork(const Sizes& sizes);
  void initialize(double stddev, nn::Random* random);
  /// One level-`level` minibatch: CE(level head k) + CE(level head); accumulates gradients of
  /// level_parameters(level). `max_length` is unused: a bag of words has no length limit.
  Scalar train_step(const std::vector<const std::vector<int>*>& sentences, int level,
                    const std::vector<int>& labels, int max_length, nn::Random* random);
  typename nn::MultiLevelHeads<Scalar>::Prediction predict(
      const std::vector<const std::vector<int>*>& sentences, int max_length) const;

  nn::ParameterList<Scalar> level_parameters(int level);
  nn::ParameterList<Scalar> parameters();
  const Sizes& sizes() const { return sizes_; }

 private:
  Sizes sizes_;
  nn::Embedding<Scalar> embedding_;
  nn::Dropout<Scalar> embedding_dropout_;
  nn::MultiLevelHeads<Scalar> heads_;
};

extern template class MultiNnNetwork<float>;
extern template class MultiNnNetwork<double>;

}  // namespace strata::multi_nn
