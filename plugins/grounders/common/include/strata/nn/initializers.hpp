#pragma once
/// @file
/// Weight initialisers: the paper's truncated normal (stddev 0.5, mean 0) for embeddings and
/// dense layers, Glorot-uniform for the GRU's matrices (TensorFlow 1.0's default).

#include "strata/export.hpp"
#include "strata/nn/matrix.hpp"
#include "strata/nn/random.hpp"

namespace strata::nn {

template <class Scalar>
STRATA_EXPORT void fill_truncated_normal(Matrix<Scalar>* values, double stddev, Random* random);

template <class Scalar>
STRATA_EXPORT void fill_glorot_uniform(Matrix<Scalar>* values, int fan_in, int fan_out,
                                       Random* random);

}  // namespace strata::nn
