#pragma once
/// @file
/// Column-wise softmax and the mean sparse softmax cross-entropy over a minibatch.

#include <vector>

#include "strata/export.hpp"
#include "strata/nn/matrix.hpp"

namespace strata::nn {

/// Numerically stable softmax of each column of `logits`.
template <class Scalar>
STRATA_EXPORT Matrix<Scalar> softmax_columns(const Matrix<Scalar>& logits);

/// Mean over columns of -log softmax(logits)[label]; writes d loss / d logits when asked.
template <class Scalar>
STRATA_EXPORT Scalar softmax_cross_entropy(const Matrix<Scalar>& logits,
                                           const std::vector<int>& labels,
                                           Matrix<Scalar>* d_logits);

}  // namespace strata::nn
