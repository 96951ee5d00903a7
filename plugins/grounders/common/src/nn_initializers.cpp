// Truncated-normal and Glorot-uniform initialisers.
#include <cmath>

#include "strata/nn/initializers.hpp"

namespace strata::nn {

template <class Scalar>
void fill_truncated_normal(Matrix<Scalar>* values, double stddev, Random* random) {
  // Column-major fill order, fixed, so a seed always gives the same network.
  for (Eigen::Index i = 0; i < values->size(); ++i) {
    values->data()[i] = static_cast<Scalar>(random->truncated_normal(stddev));
  }
}

template <class Scalar>
void fill_glorot_uniform(Matrix<Scalar>* values, int fan_in, int fan_out, Random* random) {
  const double limit = std::sqrt(6.0 / static_cast<double>(fan_in + fan_out));
  for (Eigen::Index i = 0; i < values->size(); ++i) {
    values->data()[i] = static_cast<Scalar>((2.0 * random->uniform() - 1.0) * limit);
  }
}

template STRATA_EXPORT void fill_truncated_normal<float>(Matrix<float>*, double, Random*);
template STRATA_EXPORT void fill_truncated_normal<double>(Matrix<double>*, double, Random*);
template STRATA_EXPORT void fill_glorot_uniform<float>(Matrix<float>*, int, int, Random*);
template STRATA_EXPORT void fill_glorot_uniform<double>(Matrix<double>*, int, int, Random*);

}  // namespace strata::nn
