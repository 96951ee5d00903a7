#pragma once
/// @file
/// Inverted dropout: kept elements are scaled by 1/keep_probability in training, so inference
/// is the identity.

#include "strata/export.hpp"
#include "strata/nn/matrix.hpp"
#include "strata/nn/random.hpp"

namespace strata::nn {

template <class Scalar>
class STRATA_EXPORT Dropout {
 public:
  struct Cache {
    Matrix<Scalar> scaled_mask;  ///< 0 or 1/keep_probability per element
  };

  explicit Dropout(double keep_probability = 1.0);

  /// Draws a fresh mask from `random` when training (cache non-null and keep < 1).
  Matrix<Scalar> forward(const Matrix<Scalar>& input, Random* random, Cache* cache) const;
  Matrix<Scalar> backward(const Matrix<Scalar>& d_output, const Cache& cache) const;
  double keep_probability() const { return keep_probability_; }

 private:
  double keep_probability_ = 1.0;
};

extern template class Dropout<float>;
extern template class Dropout<double>;

}  // namespace strata::nn
