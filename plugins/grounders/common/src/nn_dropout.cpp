// Inverted dropout with a mask drawn from the caller's seeded generator.
#include <cstdint>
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
  // keep iff a 32-bit uniform integer is below keep * 2^32: two draws per 64-bit output.
  const std::uint64_t threshold = static_cast<std::uint64_t>(keep_probability_ * 4294967296.0);
  Eigen::Index i = 0;
  for (; i + 1 < input.size(); i += 2) {
    const std::uint64_t bits = random->next_u64();
    mask[i] = (bits & 0xffffffffULL) < threshold ? scale : Scalar(0);
    mask[i + 1] = (bits >> 32) < threshold ? scale : Scalar(0);
  }
  if (i < input.size()) mask[i] = (random->next_u64() >> 32) < threshold ? scale : Scalar(0);
  return input.cwiseProduct(cache->scaled_mask);
}

template <class Scalar>
Matrix<Scalar> Dropout<Scalar>::backward(const Matrix<Scalar>& d_output, const Cache& cache) const {
  return d_output.cwiseProduct(cache.scaled_mask);
}

template class Dropout<float>;
template class Dropout<double>;

}  // namespace strata::nn
