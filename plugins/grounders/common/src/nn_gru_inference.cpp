// GRU inference from a per-word projection table and an aligned, lane-padded recurrent weight
// (see gru_inference.hpp). The step products are register-blocked like small_product's
// few-column kernels (same summation order), reading whole aligned lanes without a tail.
#include <algorithm>
#include <array>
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

// The same products for two columns at once (x0 -> out0, x1 -> out1): each weight lane is
// loaded once for both, and each column's sums run in the same order as lanes_product_add's.
template <class Scalar, int Lanes>
void lanes_product_add_pair(const Scalar* w, std::size_t stride, int depth, const Scalar* x0,
                            const Scalar* x1, const Scalar* add0, const Scalar* add1, Scalar* out0,
                            Scalar* out1) {
  using Vector = typename InferenceLane<Scalar>::type;
  constexpr int kWidth = InferenceLane<Scalar>::kWidth;
  Vector sums0[Lanes];
  Vector sums1[Lanes];
  for (int lane = 0; lane < Lanes; ++lane) sums0[lane] = sums1[lane] = Vector{};
  for (int k = 0; k < depth; ++k) {
    const Vector xk0 = Vector{} + x0[k];
    const Vector xk1 = Vector{} + x1[k];
    const Scalar* column = w + static_cast<std::size_t>(k) * stride;
    for (int lane = 0; lane < Lanes; ++lane) {
      const Vector weights = load_inference_lane<Scalar>(column + lane * kWidth);
      sums0[lane] += weights * xk0;
      sums1[lane] += weights * xk1;
    }
  }
  for (int lane = 0; lane < Lanes; ++lane) {
    store_inference_lane<Scalar>(out0 + lane * kWidth,
                                 sums0[lane] + load_inference_lane<Scalar>(add0 + lane * kWidth));
    store_inference_lane<Scalar>(out1 + lane * kWidth,
                                 sums1[lane] + load_inference_lane<Scalar>(add1 + lane * kWidth));
  }
}

// Accumulators per pass of the pair kernel: two columns of 6 lanes, two inputs and a weight
// lane make 15 of the 16 vector registers.
constexpr int kMaxPairLanes = 6;

template <class Scalar>
void group_product_add_pair(int lanes, const Scalar* w, std::size_t stride, int depth,
                            const Scalar* x0, const Scalar* x1, const Scalar* add0,
                            const Scalar* add1, Scalar* out0, Scalar* out1) {
  switch (lanes) {
    case 1:
      return lanes_product_add_pair<Scalar, 1>(w, stride, depth, x0, x1, add0, add1, out0, out1);
    case 2:
      return lanes_product_add_pair<Scalar, 2>(w, stride, depth, x0, x1, add0, add1, out0, out1);
    case 3:
      return lanes_product_add_pair<Scalar, 3>(w, stride, depth, x0, x1, add0, add1, out0, out1);
    case 4:
      return lanes_product_add_pair<Scalar, 4>(w, stride, depth, x0, x1, add0, add1, out0, out1);
    case 5:
      return lanes_product_add_pair<Scalar, 5>(w, stride, depth, x0, x1, add0, add1, out0, out1);
    default:
      return lanes_product_add_pair<Scalar, kMaxPairLanes>(w, stride, depth, x0, x1, add0, add1,
                                                           out0, out1);
  }
}

// product_add for two columns, the lanes spread over passes as product_add spreads them.
template <class Scalar>
void product_add_pair(const Scalar* w, std::size_t stride, int rows, int depth, const Scalar* x0,
                      const Scalar* x1, const Scalar* add0, const Scalar* add1, Scalar* out0,
                      Scalar* out1) {
  constexpr int kWidth = InferenceLane<Scalar>::kWidth;
  int lanes_left = rows / kWidth;
  const int passes = (lanes_left + kMaxPairLanes - 1) / kMaxPairLanes;
  int row = 0;
  for (int pass = 0; pass < passes; ++pass) {
    const int pass_lanes = (lanes_left + (passes - pass) - 1) / (passes - pass);
    lanes_left -= pass_lanes;
    group_product_add_pair<Scalar>(pass_lanes, w + row, stride, depth, x0, x1, add0 + row,
                                   add1 + row, out0 + row, out1 + row);
    row += pass_lanes * kWidth;
  }
}

template <class Scalar>
using AlignedArray = Eigen::Map<Eigen::Array<Scalar, Eigen::Dynamic, 1>, Eigen::Aligned32>;
template <class Scalar>
using ConstAlignedArray =
    Eigen::Map<const Eigen::Array<Scalar, Eigen::Dynamic, 1>, Eigen::Aligned32>;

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
  const auto whole_lanes = [](int count) { return (count + kWidth - 1) / kWidth * kWidth; };
  hidden_ = static_cast<int>(h);
  padded_ = whole_lanes(hidden_);
  rows_ = whole_lanes(3 * hidden_);
  gate_rows_ = whole_lanes(2 * hidden_);
  candidate_first_ = 2 * hidden_ / kWidth * kWidth;
  vocabulary_ = static_cast<int>(embedding.cols());
  const std::size_t rows = static_cast<std::size_t>(rows_);
  // Every word's projection as Gru::forward computes it for a column: W_in e, then + b.
  Matrix<Scalar> projected(3 * h, embedding.cols());
  multiply<Scalar>(input_weight, embedding, projected);
  projected.colwise() += bias.col(0);
  projection_ = allocate(rows * static_cast<std::size_t>(vocabulary_));
  recurrent_ = allocate(rows * static_cast<std::size_t>(hidden_));
  for (Eigen::Index i = 0; i < 3 * h; ++i) {
    for (Eigen::Index v = 0; v < embedding.cols(); ++v)
      projection_[static_cast<std::size_t>(v) * rows + static_cast<std::size_t>(i)] =
          projected(i, v);
    for (Eigen::Index k = 0; k < h; ++k)
      recurrent_[static_cast<std::size_t>(k) * rows + static_cast<std::size_t>(i)] =
          hidden_weight(i, k);
  }
}

namespace {

// Between a step's two products: the gates [2p] through the logistic, then the reset hidden
// state r * state.
template <class Scalar>
void open_gates(Scalar* gates, const Scalar* state, Scalar* reset_hidden, std::size_t p) {
  AlignedArray<Scalar> gate_values(gates, static_cast<Eigen::Index>(2 * p));
  gate_values = gate_values.logistic();
  const Eigen::Index n = static_cast<Eigen::Index>(p);
  AlignedArray<Scalar>(reset_hidden, n) =
      ConstAlignedArray<Scalar>(gates, n) * ConstAlignedArray<Scalar>(state, n);
}

// After the candidate's product: its tanh, and the state moved towards it by the update gate.
template <class Scalar>
void update_state(Scalar* candidate, const Scalar* gates, Scalar* state, std::size_t p) {
  const Eigen::Index n = static_cast<Eigen::Index>(p);
  AlignedArray<Scalar> candidate_values(candidate, n);
  candidate_values = candidate_values.tanh();
  const ConstAlignedArray<Scalar> update(gates + p, n);
  AlignedArray<Scalar> previous(state, n);
  previous = update * previous + (Scalar(1) - update) * candidate_values;
}

}  // namespace

namespace {

// `count` values into a lane-padded block of `padded`, the rest zero (as a padded row gives).
template <class Scalar>
void unpack(const Scalar* from, int count, int padded, Scalar* to) {
  std::copy(from, from + count, to);
  std::fill(to + count, to + padded, Scalar(0));
}

}  // namespace

template <class Scalar>
void GruInference<Scalar>::step(const Scalar* projection, Scalar* state, Scalar* scratch) const {
  const std::size_t p = static_cast<std::size_t>(padded_);
  const std::size_t stride = static_cast<std::size_t>(rows_);
  Scalar* gates = scratch;                 // [2p]: r, u
  Scalar* reset_hidden = scratch + 2 * p;  // [p]
  Scalar* candidate = scratch + 3 * p;     // [p]
  Scalar* raw = scratch + 4 * p;           // [rows]: a product's output rows
  // The gate blocks are packed (r, u, c one after the other, padded once at the end) so that
  // the weight is as small as whole lanes allow; each block is then unpacked into its own
  // padded, aligned block, whose padding stays zero: u * 0 + (1 - u) * tanh(0).
  product_add<Scalar>(recurrent_.get(), stride, gate_rows_, hidden_, state, projection, raw);
  unpack(raw, hidden_, padded_, gates);
  unpack(raw + hidden_, hidden_, padded_, gates + p);
  open_gates(gates, state, reset_hidden, p);
  product_add<Scalar>(recurrent_.get() + candidate_first_, stride, rows_ - candidate_first_,
                      hidden_, reset_hidden, projection + candidate_first_, raw);
  unpack(raw + (2 * hidden_ - candidate_first_), hidden_, padded_, candidate);
  update_state(candidate, gates, state, p);
}

template <class Scalar>
void GruInference<Scalar>::step_pair(const Scalar* const projection[2], Scalar* const state[2],
                                     Scalar* const scratch[2]) const {
  const std::size_t p = static_cast<std::size_t>(padded_);
  const std::size_t stride = static_cast<std::size_t>(rows_);
  Scalar* const raw[2] = {scratch[0] + 4 * p, scratch[1] + 4 * p};
  product_add_pair<Scalar>(recurrent_.get(), stride, gate_rows_, hidden_, state[0], state[1],
                           projection[0], projection[1], raw[0], raw[1]);
  for (int c = 0; c < 2; ++c) {
    unpack(raw[c], hidden_, padded_, scratch[c]);
    unpack(raw[c] + hidden_, hidden_, padded_, scratch[c] + p);
    open_gates(scratch[c], state[c], scratch[c] + 2 * p, p);
  }
  product_add_pair<Scalar>(recurrent_.get() + candidate_first_, stride, rows_ - candidate_first_,
                           hidden_, scratch[0] + 2 * p, scratch[1] + 2 * p,
                           projection[0] + candidate_first_, projection[1] + candidate_first_,
                           raw[0], raw[1]);
  for (int c = 0; c < 2; ++c) {
    unpack(raw[c] + (2 * hidden_ - candidate_first_), hidden_, padded_, scratch[c] + 3 * p);
    update_state(scratch[c] + 3 * p, scratch[c], state[c], p);
  }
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
  // The sentences read (each its own reader) in two columns stepped together, so that each
  // step loads the recurrent weight once for both: the longest in column 0, each other in the
  // column with fewer steps so far; a column reads its sentences one after another.
  std::vector<std::size_t> runs;
  for (std::size_t a = 0; a < count; ++a)
    if (reader[a] == a && lengths[a] > 0) runs.push_back(a);
  std::stable_sort(runs.begin(), runs.end(),
                   [&](std::size_t x, std::size_t y) { return lengths[x] > lengths[y]; });
  std::array<std::vector<std::size_t>, 2> columns;
  std::array<std::size_t, 2> steps = {0, 0};
  for (const std::size_t a : runs) {
    const int column = steps[0] <= steps[1] ? 0 : 1;
    columns[column].push_back(a);
    steps[column] += lengths[a];
  }
  // Per column: the state, then the step's scratch.
  const std::size_t column_size = 5 * p + static_cast<std::size_t>(rows_);
  const Buffer buffers = allocate(2 * column_size);
  Scalar* const state[2] = {buffers.get(), buffers.get() + column_size};
  Scalar* const scratch[2] = {state[0] + p, state[1] + p};
  std::array<std::size_t, 2> run = {0, 0};  // per column: which of its sentences
  std::array<std::size_t, 2> at = {0, 0};   // and how many of its words are read
  for (;;) {
    int active[2];
    int actives = 0;
    for (int c = 0; c < 2; ++c)
      if (run[c] < columns[c].size()) active[actives++] = c;
    if (actives == 0) break;
    const Scalar* projection[2] = {nullptr, nullptr};
    for (int i = 0; i < actives; ++i) {
      const int c = active[i];
      const std::vector<int>& ids = *sentences[columns[c][run[c]]];
      if (at[c] == 0) std::fill(state[c], state[c] + p, Scalar(0));
      projection[i] = projection_.get() +
                      static_cast<std::size_t>(ids[at[c]]) * static_cast<std::size_t>(rows_);
    }
    if (actives == 2) {
      step_pair(projection, state, scratch);
    } else {
      step(projection[0], state[active[0]], scratch[active[0]]);
    }
    for (int i = 0; i < actives; ++i) {
      const int c = active[i];
      const std::size_t a = columns[c][run[c]];
      ++at[c];
      for (std::size_t b = 0; b < count; ++b) {
        if (reader[b] != a || lengths[b] != at[c]) continue;
        for (int h = 0; h < hidden_; ++h) encoding(h, static_cast<Eigen::Index>(b)) = state[c][h];
      }
      if (at[c] == lengths[a]) {
        ++run[c];
        at[c] = 0;
      }
    }
  }
  return encoding;
}

template class GruInference<float>;
template class GruInference<double>;

}  // namespace strata::nn
