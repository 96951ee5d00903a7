// Fully connected layer: forward and hand-written backward.
#include "strata/nn/dense.hpp"
#include "strata/nn/initializers.hpp"
#include "strata/nn/small_product.hpp"

namespace strata::nn {

template <class Scalar>
Dense<Scalar>::Dense(const std::string& name, int inputs, int outputs, Activation activation)
    : weight_(name + ".weight", outputs, inputs),
      bias_(name + ".bias", outputs, 1),
      activation_(activation) {}

template <class Scalar>
void Dense<Scalar>::initialize(double stddev, Random* random) {
  fill_truncated_normal(&weight_.value, stddev, random);
  fill_truncated_normal(&bias_.value, stddev, random);
}

template <class Scalar>
Matrix<Scalar> Dense<Scalar>::forward(const Matrix<Scalar>& input, Cache* cache) const {
  Matrix<Scalar> output(weight_.value.rows(), input.cols());
  multiply<Scalar>(weight_.value, input, output);
  output.colwise() += bias_.value.col(0);
  if (activation_ == Activation::kRelu) output = output.cwiseMax(Scalar(0));
  if (cache != nullptr) {
    cache->input = input;
    cache->output = output;
  }
  return output;
}

template <class Scalar>
Matrix<Scalar> Dense<Scalar>::backward(const Matrix<Scalar>& d_output, const Cache& cache) {
  Matrix<Scalar> d_pre = d_output;
  if (activation_ == Activation::kRelu) {
    d_pre = (cache.output.array() > Scalar(0)).select(d_output, Scalar(0));
  }
  weight_.gradient.noalias() += d_pre * cache.input.transpose();
  bias_.gradient.col(0) += d_pre.rowwise().sum();
  Matrix<Scalar> d_input(weight_.value.cols(), d_output.cols());
  multiply_transposed<Scalar>(weight_.value, d_pre, d_input);
  return d_input;
}

template class Dense<float>;
template class Dense<double>;

}  // namespace strata::nn
