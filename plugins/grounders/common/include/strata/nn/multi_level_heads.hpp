#pragma once
/// @file
/// The Multi models' output network (spec §3.2-3.3) on top of a sentence encoding:
///   shared   = ReLU(W1 x + b1)                      (e.g. 30 or 50 -> 60)
///   level k  = Linear(Dropout(ReLU(60 -> 50)))      (-> |classes of level k|)
///   level    = Linear(ReLU(60 -> 20)) -> 3
/// A training step at level k minimises CE(level-k head) + CE(level head, target k) and updates
/// the shared layer, head k and the level head only.

#include <array>
#include <vector>

#include "strata/export.hpp"
#include "strata/level.hpp"
#include "strata/nn/dense.hpp"
#include "strata/nn/dropout.hpp"

namespace strata::nn {

struct MultiLevelHeadSizes {
  int input = 50;
  int shared = 60;
  int head_hidden = 50;
  int level_hidden = 20;
  std::array<int, kNumLevels> classes{};  ///< per-level class count; 0 = no head for that level
  double keep_probability = 0.5;
};

template <class Scalar>
class STRATA_EXPORT MultiLevelHeads {
 public:
  struct Cache {
    typename Dense<Scalar>::Cache shared, level_hidden, level_output, head_hidden, head_output;
    typename Dropout<Scalar>::Cache head_dropout;
  };

  struct Prediction {
    Matrix<Scalar> level_probabilities;                          ///< [3 x batch]
    std::array<Matrix<Scalar>, kNumLevels> label_probabilities;  ///< [classes_k x batch]
  };

  MultiLevelHeads() = default;
  explicit MultiLevelHeads(const MultiLevelHeadSizes& sizes);

  void initialize(double stddev, Random* random);

  /// Loss of a batch of level `level` with per-level label indices; accumulates gradients of
  /// level_parameters(level) and returns d loss / d encoding in `d_encoding`.
  Scalar train_step(const Matrix<Scalar>& encoding, int level, const std::vector<int>& labels,
                    Random* random, Matrix<Scalar>* d_encoding);
  Prediction predict(const Matrix<Scalar>& encoding) const;

  ParameterList<Scalar> level_parameters(int level);
  ParameterList<Scalar> parameters();
  const MultiLevelHeadSizes& sizes() const { return sizes_; }

 private:
  MultiLevelHeadSizes sizes_;
  Dense<Scalar> shared_;
  Dense<Scalar> level_hidden_;
  Dense<Scalar> level_output_;
  std::array<Dense<Scalar>, kNumLevels> head_hidden_;
  std::array<Dense<Scalar>, kNumLevels> head_output_;
  Dropout<Scalar> head_dropout_;
};

extern template class MultiLevelHeads<float>;
extern template class MultiLevelHeads<double>;

}  // namespace strata::nn
