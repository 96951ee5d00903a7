// Adam as TensorFlow applies it: lr_t = lr * sqrt(1 - b2^t) / (1 - b1^t),
// theta -= lr_t * m / (sqrt(v) + eps).
#include <cmath>
#include <stdexcept>

#include "strata/nn/adam.hpp"

namespace strata::nn {

template <class Scalar>
Adam<Scalar>::Adam(const ParameterList<Scalar>& parameters, const AdamOptions& options)
    : parameters_(parameters), options_(options) {
  for (const Parameter<Scalar>* parameter : parameters_) {
    moments_[parameter] =
        Moments{Matrix<Scalar>::Zero(parameter->value.rows(), parameter->value.cols()),
                Matrix<Scalar>::Zero(parameter->value.rows(), parameter->value.cols())};
  }
}

template <class Scalar>
void Adam<Scalar>::step(const ParameterList<Scalar>& updated) {
  ++steps_;
  const double t = static_cast<double>(steps_);
  const Scalar step_size =
      static_cast<Scalar>(options_.learning_rate * std::sqrt(1.0 - std::pow(options_.beta2, t)) /
                          (1.0 - std::pow(options_.beta1, t)));
  const Scalar beta1 = static_cast<Scalar>(options_.beta1);
  const Scalar beta2 = static_cast<Scalar>(options_.beta2);
  const Scalar epsilon = static_cast<Scalar>(options_.epsilon);
  for (Parameter<Scalar>* parameter : updated) {
    const auto found = moments_.find(parameter);
    if (found == moments_.end()) {
      throw std::logic_error("Adam::step: parameter '" + parameter->name + "' is not registered");
    }
    Moments& moments = found->second;
    moments.first = beta1 * moments.first + (Scalar(1) - beta1) * parameter->gradient;
    moments.second = beta2 * moments.second +
                     (Scalar(1) - beta2) * parameter->gradient.cwiseProduct(parameter->gradient);
    parameter->value.array() -=
        step_size * moments.first.array() / (moments.second.array().sqrt() + epsilon);
  }
}

template class Adam<float>;
template class Adam<double>;

}  // namespace strata::nn
