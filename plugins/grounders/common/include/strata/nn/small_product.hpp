#pragma once
/// @file
/// Matrix products for inputs of few columns (one sentence, a few clauses, the last steps of a
/// minibatch): Eigen's GEMM packs the whole weight matrix on every call, which for a GRU step of
/// one to eight columns costs more than the arithmetic. These register-blocked kernels read the
/// weight in place instead; `multiply` picks them or the GEMM by the number of columns.

#include <Eigen/Core>

#include "strata/export.hpp"
#include "strata/nn/matrix.hpp"

namespace strata::nn {

/// Up to this many columns `multiply` uses the few-column kernels (measured crossover with the
/// GEMM for the GRU's 100 x 50 and 50 x 50 step products).
inline constexpr Eigen::Index kFewColumns = 8;

template <class Scalar>
using ConstMatrixRef = Eigen::Ref<const Matrix<Scalar>, 0, Eigen::OuterStride<>>;
template <class Scalar>
using MatrixRef = Eigen::Ref<Matrix<Scalar>, 0, Eigen::OuterStride<>>;

/// output = weight * input, one column at a time with every output row of the column in
/// registers; each output is the sum over the inner index in increasing order.
template <class Scalar>
STRATA_EXPORT void multiply_few_columns(const ConstMatrixRef<Scalar>& weight,
                                        const ConstMatrixRef<Scalar>& input,
                                        MatrixRef<Scalar> output);

/// output = weight^T * input (the backward pass's products), a few weight columns at a time.
template <class Scalar>
STRATA_EXPORT void multiply_transposed_few_columns(const ConstMatrixRef<Scalar>& weight,
                                                   const ConstMatrixRef<Scalar>& input,
                                                   MatrixRef<Scalar> output);

/// output = weight * input: the few-column kernel up to kFewColumns columns, else the GEMM.
template <class Scalar>
void multiply(const ConstMatrixRef<Scalar>& weight, const ConstMatrixRef<Scalar>& input,
              MatrixRef<Scalar> output) {
  if (input.cols() <= kFewColumns) {
    multiply_few_columns<Scalar>(weight, input, output);
  } else {
    output.noalias() = weight * input;
  }
}

/// output = weight^T * input: the few-column kernel up to kFewColumns columns, else the GEMM.
template <class Scalar>
void multiply_transposed(const ConstMatrixRef<Scalar>& weight, const ConstMatrixRef<Scalar>& input,
                         MatrixRef<Scalar> output) {
  if (input.cols() <= kFewColumns) {
    multiply_transposed_few_columns<Scalar>(weight, input, output);
  } else {
    output.noalias() = weight.transpose() * input;
  }
}

}  // namespace strata::nn
