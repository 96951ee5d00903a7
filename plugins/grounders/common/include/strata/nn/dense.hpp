#pragma once
/// @file
/// Fully connected layer y = act(W x + b) over a minibatch (one column per sample).

#include <string>

#include "strata/export.hpp"
#include "strata/nn/parameter.hpp"
#include "strata/nn/random.hpp"

namespace strata::nn {

enum class Activation : int { kLinear = 0, kRelu = 1 };

template <class Scalar>
class STRATA_EXPORT Dense {
 public:
  /// What backward() needs from one forward() call.
  struct Cache {
    Matrix<Scalar> input;
    Matrix<Scalar> output;
  };

  Dense() = default;
  Dense(const std::string& name, int inputs, int outputs, Activation activation);

  /// The paper's initialiser: truncated normal on the weights and the bias.
  void initialize(double stddev, Random* random);

  /// `input` is [inputs x batch]. Pass a cache to train, nullptr to infer (thread-safe).
  Matrix<Scalar> forward(const Matrix<Scalar>& input, Cache* cache) const;
  /// Accumulates the parameter gradients and returns d loss / d input.
  Matrix<Scalar> backward(const Matrix<Scalar>& d_output, const Cache& cache);

  ParameterList<Scalar> parameters() { return {&weight_, &bias_}; }
  int inputs() const { return static_cast<int>(weight_.value.cols()); }
  int outputs() const { return static_cast<int>(weight_.value.rows()); }
  const Matrix<Scalar>& weight() const { return weight_.value; }
  const Matrix<Scalar>& bias() const { return bias_.value; }

 private:
  Parameter<Scalar> weight_;  // [outputs x inputs]
  Parameter<Scalar> bias_;    // [outputs x 1]
  Activation activation_ = Activation::kLinear;
};

extern template class Dense<float>;
extern template class Dense<double>;

}  // namespace strata::nn
