#pragma once
/// @file
/// An exponential moving average of a network's parameters over its training steps: the
/// averaged weights generalise better than the last step's (Polyak averaging).

#include <vector>

#include "strata/export.hpp"
#include "strata/nn/parameter.hpp"

namespace strata::nn {

template <class Scalar>
class STRATA_EXPORT ParameterAverage {
 public:
  /// `decay` in [0, 1) is the weight the average keeps at each update (0: the average is the
  /// last value). Throws std::invalid_argument outside.
  ParameterAverage(const ParameterList<Scalar>& parameters, double decay);

  /// average = d * average + (1 - d) * value for every parameter, with d = min(decay, (n - 1) /
  /// n) at the n-th update: the plain mean of the values until the moving average takes over,
  /// so a short training does not keep its initial weights.
  void update();
  /// Sets every parameter's value to its average.
  void apply() const;

 private:
  ParameterList<Scalar> parameters_;
  std::vector<Matrix<Scalar>> averages_;
  double decay_;
  long long updates_ = 0;
};

extern template class ParameterAverage<float>;
extern template class ParameterAverage<double>;

}  // namespace strata::nn
