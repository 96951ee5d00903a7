#pragma once
/// @file
/// A trainable tensor and its accumulated gradient.

#include <string>
#include <utility>
#include <vector>

#include "strata/nn/matrix.hpp"

namespace strata::nn {

template <class Scalar>
struct Parameter {
  Parameter() = default;
  Parameter(std::string parameter_name, int rows, int cols)
      : name(std::move(parameter_name)),
        value(Matrix<Scalar>::Zero(rows, cols)),
        gradient(Matrix<Scalar>::Zero(rows, cols)) {}

  void zero_gradient() { gradient.setZero(value.rows(), value.cols()); }

  std::string name;
  Matrix<Scalar> value;
  Matrix<Scalar> gradient;
};

template <class Scalar>
using ParameterList = std::vector<Parameter<Scalar>*>;

template <class Scalar>
void zero_gradients(const ParameterList<Scalar>& parameters) {
  for (Parameter<Scalar>* parameter : parameters) parameter->zero_gradient();
}

}  // namespace strata::nn
