// See parameter_average.hpp.
#include <algorithm>
#include <stdexcept>
#include <string>

#include "strata/nn/parameter_average.hpp"

namespace strata::nn {

template <class Scalar>
ParameterAverage<Scalar>::ParameterAverage(const ParameterList<Scalar>& parameters,
                                           const double decay)
    : parameters_(parameters), decay_(decay) {
  if (!(decay >= 0.0 && decay < 1.0))
    throw std::invalid_argument("ParameterAverage: decay " + std::to_string(decay) +
                                " is not in [0, 1)");
  averages_.reserve(parameters_.size());
  for (const Parameter<Scalar>* parameter : parameters_) averages_.push_back(parameter->value);
}

template <class Scalar>
void ParameterAverage<Scalar>::update() {
  ++updates_;
  const double n = static_cast<double>(updates_);
  const Scalar keep = static_cast<Scalar>(std::min(decay_, (n - 1.0) / n));
  for (std::size_t i = 0; i < parameters_.size(); ++i) {
    if (keep == Scalar(0)) {
      averages_[i] = parameters_[i]->value;  // exactly the value, not to rounding
    } else {
      averages_[i] += (Scalar(1) - keep) * (parameters_[i]->value - averages_[i]);
    }
  }
}

template <class Scalar>
void ParameterAverage<Scalar>::apply() const {
  for (std::size_t i = 0; i < parameters_.size(); ++i) parameters_[i]->value = averages_[i];
}

template class ParameterAverage<float>;
template class ParameterAverage<double>;

}  // namespace strata::nn
