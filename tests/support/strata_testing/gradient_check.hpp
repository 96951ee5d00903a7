#pragma once
// Central finite differences against hand-written backprop, in double precision.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>

#include "strata/nn/parameter.hpp"

namespace strata::nn::testing {

/// `loss()` must be a deterministic function of the parameter values (fixed dropout masks).
/// Checks every entry of small tensors, every (size / `strided_sample_size`)-th of large ones.
inline void expect_gradient_matches(Parameter<double>* parameter,
                                    const Matrix<double>& analytic_gradient,
                                    const std::function<double()>& loss, double epsilon = 1e-6,
                                    Eigen::Index strided_sample_size = 40) {
  const Eigen::Index size = parameter->value.size();
  const Eigen::Index stride = std::max<Eigen::Index>(1, size / strided_sample_size);
  for (Eigen::Index i = 0; i < size; i += stride) {
    double& value = parameter->value.data()[i];
    const double saved = value;
    value = saved + epsilon;
    const double plus = loss();
    value = saved - epsilon;
    const double minus = loss();
    value = saved;
    const double numeric = (plus - minus) / (2.0 * epsilon);
    const double analytic = analytic_gradient.data()[i];
    const double tolerance = 1e-6 + 1e-4 * std::max(std::abs(numeric), std::abs(analytic));
    EXPECT_NEAR(analytic, numeric, tolerance) << parameter->name << " entry " << i;
  }
}

/// Same for an input tensor that is not a Parameter.
inline void expect_input_gradient_matches(Matrix<double>* input,
                                          const Matrix<double>& analytic_gradient,
                                          const std::function<double()>& loss,
                                          const std::string& what, double epsilon = 1e-6) {
  Parameter<double> wrapper;
  wrapper.name = what;
  wrapper.value = *input;
  expect_gradient_matches(
      &wrapper, analytic_gradient,
      [&]() {
        *input = wrapper.value;
        return loss();
      },
      epsilon);
  *input = wrapper.value;
}

/// A whole network after one training step: the gradient accumulated in each of `updated`
/// against `loss()` (the same step on a copy of the network), and none in the other
/// `parameters`, which the step must leave alone.
inline void expect_network_gradients_match(const ParameterList<double>& parameters,
                                           const ParameterList<double>& updated,
                                           const std::function<double()>& loss,
                                           Eigen::Index strided_sample_size = 40) {
  for (Parameter<double>* parameter : parameters) {
    if (std::find(updated.begin(), updated.end(), parameter) == updated.end()) {
      EXPECT_TRUE(parameter->gradient.isZero()) << parameter->name;
      continue;
    }
    const Matrix<double> analytic = parameter->gradient;
    expect_gradient_matches(parameter, analytic, loss, 1e-6, strided_sample_size);
  }
}

}  // namespace strata::nn::testing
