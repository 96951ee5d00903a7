#pragma once
/// @file
/// Matrix aliases for the neural-network layers. Column-major; a minibatch is one column per
/// sample, so every layer is a GEMM over the batch.

#include <Eigen/Core>

namespace strata::nn {

template <class Scalar>
using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;

template <class Scalar>
using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;

}  // namespace strata::nn
