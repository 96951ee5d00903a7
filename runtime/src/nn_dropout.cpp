// Inverted dropout with a mask drawn from the caller's seeded generator.
#include <stdexcept>
#include <string>

#include "strata/nn/dropout.hpp"

namespace strata::nn {

template <class Scalar>
Dropout<Scalar>::Dropout(double keep_probability) : keep_probability_(keep_probability) {
  if (!(keep_probability > 0.0 && keep_probability <= 1.0)) {
    throw std::invalid_argument("dropout keep probability must be in (0, 1], got " +
                                std::to_string(keep_probability));
  }
}

template <class Scalar>
Matrix<Scalar> Dropout<Scalar>::forward(const Matrix<Scalar>& input, Random* random,
                                        Cache* cache) const {
  if (cache == nullptr || random == nullptr || keep_probability_ >= 1.0) {
    if (cache != nullptr) cache->scaled_mask.setConstant(input.rows(), input.cols(), Scalar(1));
    return input;
  }
  const Scalar scale = static_cast<Scalar>(1.0 / keep_probability_);
  cache->scaled_mask.resize(input.rows(), input.cols());
  Scalar* mask = cache->scaled_mask.data();
  for (Eigen::Index i = 0; i < input.size(); ++i) {
    mask[i] = random->uniform() < keep_probability_ ? scale : Scalar(0);
  }
  return input.cwiseProduct(cache->scaled_mask);
}

template <class Scalar>
Matrix<Scalar> Dropout<Scalar>::backward(const Matrix<Scalar>& d_output, const Cache& cache) const {
  return d_output.cwiseProduct(cache.scaled_mask);
}

template class Dropout<float>;
template class Dropout<double>;

}  // namespace strata::nn
