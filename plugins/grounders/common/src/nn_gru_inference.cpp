// GRU inference from a per-word projection table and an aligned, lane-padded recurrent weight
// (see gru_inference.hpp). The step products are register-blocked like small_product's
// few-column kernels (same summation order), reading whole aligned lanes without a tail.
#include <algorithm>
#include <cstring>
#include <new>
#include <stdexcept>
#include <string>

#include "strata/nn/gru_inference.hpp"
#include "strata/nn/small_product.hpp"

namespace strata::nn {
namespace {

constexpr std::size_t kAlignment = 32;  // one 256-bit lane

template <class Scalar>
struct InferenceLane {
  typedef Scalar type __attribute__((vector_size(kAlignment)));
  static constexpr int kWidth = static_cast<int>(kAlignment / sizeof(Scalar));
};

template <class Scalar>
typename InferenceLane<Scalar>::type load_inference_lane(const Scalar* from) {
  typename InferenceLane<Scalar>::type lane;
  std::memcpy(&lane, from, sizeof lane);
  return lane;
}

template <class Scalar>
void store_inference_lane(Scalar* to, const typename InferenceLane<Scalar>::type& lane) {
  std::memcpy(to, &lane, sizeof lane);
}

// out = W x + add over `Lanes` whole lanes of rows of W (column stride `stride`), the products
// summed over the inner index in increasing order before `add`, as the few-column kernels do.
template <class Scalar, int Lanes>
void lanes_product_add(const Scalar* w, std::size_t stride, int depth, const Scalar* x,
                       const Scalar* add, Scalar* out) {
  using Vector = typename InferenceLane<Scalar>::type;
  constexpr int kWidth = InferenceLane<Scalar>::kWidth;
  Vector sums[Lanes];
  for (int lane = 0; lane < Lanes; ++lane) sums[lane] = Vector{};
  for (int k = 0; k < depth; ++k) {
    const Vector xk = Vector{} + x[k];
    const Scalar* column = w + static_cast<std::size_t>(k) * stride;
    for (int lane = 0; lane < Lanes; ++lane)
      sums[lane] += load_inference_lane<Scalar>(column + lane * kWidth) * xk;
  }
  for (int lane = 0; lane < Lanes; ++lane)
    store_inference_lane<Scalar>(out + lane * kWidth,
                                 sums[lane] + load_inference_lane<Scalar>(add + lane * kWidth));
}

constexpr int kMaxInferenceLanes =
    8;  // accumulators per pass: with x and a weight lane, 10 registers

template <class Scalar>
void group_product_add(int lanes, const Scalar* w, std::size_t stride, int depth, const Scalar* x,
                       const Scalar* add, Scalar* out) {
  switch (lanes) {
    case 1: return lanes_product_add<Scalar, 1>(w, stride, depth, x, add, out);
    case 2: return lanes_product_add<Scalar, 2>(w, stride, depth, x, add, out);
    case 3: return lanes_product_add<Scalar, 3>(w, stride, depth, x, add, out);
    case 4: return lanes_product_add<Scalar, 4>(w, stride, depth, x, add, out);
    case 5: return lanes_product_add<Scalar, 5>(w, stride, depth, x, add, out);
    case 6: return lanes_product_add<Scalar, 6>(w, stride, depth, x, add, out);
    case 7: return lanes_product_add<Scalar, 7>(w, stride, depth, x, add, out);
    default: return lanes_product_add<Scalar, kMaxInferenceLanes>(w, stride, depth, x, add, out);
  }
}

// out[0, rows) = W x + add for `rows` a whole number of lanes, the lanes spread evenly over as
// few passes of at most kMaxInferenceLanes accumulators as they need.
template <class Scalar>
void product_add(const Scalar* w, std::size_t stride, int rows, int depth, const Scalar* x,
                 const Scalar* add, Scalar* out) {
  constexpr int kWidth = InferenceLane<Scalar>::kWidth;
  int lanes_left = rows / kWidth;
  const int passes = (lanes_left + kMaxInferenceLanes - 1) / kMaxInferenceLanes;
  int row = 0;
  for (int pass = 0; pass < passes; ++pass) {
    const int pass_lanes = (lanes_left + (passes - pass) - 1) / (passes - pass);
    lanes_left -= pass_lanes;
    group_product_add<Scalar>(pass_lanes, w + row, stride, depth, x, add + row, out + row);
    row += pass_lanes * kWidth;
  }
}

template <class Scalar>
using AlignedArray = Eigen::Map<Eigen::Array<Scalar, Eigen::Dynamic, 1>, Eigen::Aligned32>;

}  // namespace

template <class Scalar>
void GruInference<Scalar>::AlignedDelete::operator()(Scalar* data) const {
  ::operator delete[](data, std::align_val_t{kAlignment});
}

template <class Scalar>
typename GruInference<Scalar>::Buffer GruInference<Scalar>::allocate(std::size_t count) {
  Scalar* data =
      static_cast<Scalar*>(::operator new[](count * sizeof(Scalar), std::align_val_t{kAlignment}));
  std::fill(data, data + count, Scalar(0));
  return Buffer(data);
}

template <class Scalar>
GruInference<Scalar>::GruInference(const Matrix<Scalar>& embedding,
                                   const Matrix<Scalar>& input_weight,
                                   const Matrix<Scalar>& hidden_weight,
                                   const Matrix<Scalar>& bias) {
  const Eigen::Index h = hidden_weight.cols();
  if (h <= 0 || hidden_weight.rows() != 3 * h || input_weight.rows() != 3 * h ||
      input_weight.cols() != embedding.rows() || bias.rows() != 3 * h || bias.cols() != 1) {
    throw std::invalid_argument(
        "GruInference: shapes do not agree (embedding " + std::to_string(embedding.rows()) + " x " +
        std::to_string(embedding.cols()) + ", input weight " + std::to_string(input_weight.rows()) +
        " x " + std::to_string(input_weight.cols()) + ", recurrent weight " +
        std::to_string(hidden_weight.rows()) + " x " + std::to_string(h) + ", bias " +
        std::to_string(bias.rows()) + " x " + std::to_string(bias.cols()) +
        "; expected 3H x E, 3H x H and 3H x 1)");
  }
  constexpr int kWidth = InferenceLane<Scalar>::kWidth;
  hidden_ = static_cast<int>(h);
  padded_ = (hidden_ + kWidth - 1) / kWidth * kWidth;
  vocabulary_ = static_cast<int>(embedding.cols());
  const std::size_t rows = 3 * static_cast<std::size_t>(padded_);
  // Every word's projection as Gru::forward computes it for a column: W_in e, then + b.
  Matrix<Scalar> projected(3 * h, embedding.cols());
  multiply<Scalar>(input_weight, embedding, projected);
  projected.colwise() += bias.col(0);
  projection_ = allocate(rows * static_cast<std::size_t>(vocabulary_));
  recurrent_ = allocate(rows * static_cast<std::size_t>(hidden_));
  for (int block = 0; block < 3; ++block) {
    for (Eigen::Index v = 0; v < embedding.cols(); ++v)
      for (Eigen::Index i = 0; i < h; ++i)
        projection_[static_cast<std::size_t>(v) * rows + block * padded_ + i] =
            projected(block * h + i, v);
    for (Eigen::Index k = 0; k < h; ++k)
      for (Eigen::Index i = 0; i < h; ++i)
        recurrent_[static_cast<std::size_t>(k) * rows + block * padded_ + i] =
            hidden_weight(block * h + i, k);
  }
}

template <class Scalar>
void GruInference<Scalar>::step(const Scalar* projection, Scalar* state, Scalar* scratch) const {
  const std::size_t p = static_cast<std::size_t>(padded_);
  const std::size_t stride = 3 * p;
  Scalar* gates = scratch;                 // [2p]: r, u
  Scalar* reset_hidden = scratch + 2 * p;  // [p]
  Scalar* candidate = scratch + 3 * p;     // [p]
  // The padding rows stay zero: their weights and projections are zero, so the state's padding
  // is u * 0 + (1 - u) * tanh(0).
  product_add<Scalar>(recurrent_.get(), stride, static_cast<int>(2 * p), hidden_, state, projection,
                      gates);
  AlignedArray<Scalar> gate_values(gates, static_cast<Eigen::Index>(2 * p));
  gate_values = gate_values.logistic();
  const Eigen::Index n = static_cast<Eigen::Index>(p);
  AlignedArray<Scalar> previous(state, n);
  AlignedArray<Scalar>(reset_hidden, n) = AlignedArray<Scalar>(gates, n) * previous;
  product_add<Scalar>(recurrent_.get() + 2 * p, stride, static_cast<int>(p), hidden_, reset_hidden,
                      projection + 2 * p, candidate);
  AlignedArray<Scalar> candidate_values(candidate, n);
  candidate_values = candidate_values.tanh();
  const AlignedArray<Scalar> update(gates + p, n);
  previous = update * previous + (Scalar(1) - update) * candidate_values;
}

template <class Scalar>
Matrix<Scalar> GruInference<Scalar>::encode(const std::vector<const std::vector<int>*>& sentences,
                                            int max_length) const {
  const std::size_t p = static_cast<std::size_t>(padded_);
  const std::size_t count = sentences.size();
  Matrix<Scalar> encoding = Matrix<Scalar>::Zero(hidden_, static_cast<Eigen::Index>(count));
  if (empty()) return encoding;
  std::vector<std::size_t> lengths(count);
  for (std::size_t b = 0; b < count; ++b) {
    const std::vector<int>& ids = *sentences[b];
    lengths[b] =
        max_length > 0 ? std::min(ids.size(), static_cast<std::size_t>(max_length)) : ids.size();
    for (std::size_t t = 0; t < lengths[b]; ++t) {
      if (ids[t] < 0 || ids[t] >= vocabulary_) {
        throw std::out_of_range("GruInference: word id " + std::to_string(ids[t]) +
                                " outside the vocabulary of " + std::to_string(vocabulary_));
      }
    }
  }
  // A sentence that begins another (a command's first clause, a repeat) is that one's state at
  // its length: each is read by the longest sentence it begins (the first of equals), whose
  // steps are the same operations, so the states are the same.
  std::vector<std::size_t> reader(count);
  for (std::size_t b = 0; b < count; ++b) {
    reader[b] = b;
    for (std::size_t a = 0; a < count; ++a) {
      const bool before = lengths[a] > lengths[b] || (lengths[a] == lengths[b] && a < b);
      const bool longer_reader = reader[b] == b || lengths[a] > lengths[reader[b]];
      if (before && longer_reader &&
          std::equal(sentences[b]->begin(), sentences[b]->begin() + lengths[b],
                     sentences[a]->begin()))
        reader[b] = a;
    }
  }
  const Buffer buffers = allocate(5 * p);  // the state, then the step's scratch
  Scalar* state = buffers.get();
  for (std::size_t a = 0; a < count; ++a) {
    if (reader[a] != a) continue;
    const std::vector<int>& ids = *sentences[a];
    std::fill(state, state + p, Scalar(0));
    for (std::size_t t = 0; t < lengths[a]; ++t) {
      step(projection_.get() + static_cast<std::size_t>(ids[t]) * 3 * p, state, state + p);
      for (std::size_t b = 0; b < count; ++b) {
        if (reader[b] != a || lengths[b] != t + 1) continue;
        for (int i = 0; i < hidden_; ++i) encoding(i, static_cast<Eigen::Index>(b)) = state[i];
      }
    }
  }
  return encoding;
}

template class GruInference<float>;
template class GruInference<double>;

}  // namespace strata::nn
