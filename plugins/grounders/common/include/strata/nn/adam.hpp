#pragma once
/// @file
/// Adam with TensorFlow's update (bias correction folded into the step size). One step counter
/// is shared by every update, and a step may update only some parameters: that is how the
/// Multi models' three per-level minimize ops share one optimiser.

#include <unordered_map>
#include <vector>

#include "strata/export.hpp"
#include "strata/nn/parameter.hpp"

namespace strata::nn {

struct AdamOptions {
  double learning_rate = 1e-3;
  double beta1 = 0.9;
  double beta2 = 0.999;
  double epsilon = 1e-8;
};

template <class Scalar>
class STRATA_EXPORT Adam {
 public:
  Adam(const ParameterList<Scalar>& parameters, const AdamOptions& options);

  /// Applies the gradients of `updated` (a subset of the registered parameters).
  void step(const ParameterList<Scalar>& updated);
  void step() { step(parameters_); }
  long long steps_taken() const { return steps_; }

 private:
  struct Moments {
    Matrix<Scalar> first;
    Matrix<Scalar> second;
  };
  ParameterList<Scalar> parameters_;
  std::unordered_map<const Parameter<Scalar>*, Moments> moments_;
  AdamOptions options_;
  long long steps_ = 0;
};

extern template class Adam<float>;
extern template class Adam<double>;

}  // namespace strata::nn
