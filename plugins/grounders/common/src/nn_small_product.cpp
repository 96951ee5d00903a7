// Register-blocked products for few columns (see small_product.hpp). Written with the
// compiler's vector extensions: 256-bit lanes, which the build's AVX2/FMA flags map to single
// instructions, and which compilers without those flags still lower correctly.
#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>

#include "strata/nn/small_product.hpp"

namespace strata::nn {
namespace {

template <class Scalar>
struct Lane;
template <>
struct Lane<float> {
  typedef float type __attribute__((vector_size(32)));
  static constexpr int kWidth = 8;
};
template <>
struct Lane<double> {
  typedef double type __attribute__((vector_size(32)));
  static constexpr int kWidth = 4;
};

template <class Scalar>
typename Lane<Scalar>::type load_lane(const Scalar* from) {
  typename Lane<Scalar>::type lane;
  std::memcpy(&lane, from, sizeof lane);  // an unaligned load
  return lane;
}

template <class Scalar>
void store_lane(Scalar* to, const typename Lane<Scalar>::type& lane) {
  std::memcpy(to, &lane, sizeof lane);
}

// y = W x for the `Lanes` lanes of rows starting at w (the last one starting at `last`, which
// may overlap the one before it: its rows then get the same sums computed the same way).
// Independent accumulators hide the latency of the fused multiply-adds.
template <class Scalar, int Lanes>
void lanes_times_vector(const Scalar* w, Eigen::Index stride, Eigen::Index depth, const Scalar* x,
                        Scalar* y, Eigen::Index last) {
  using Vector = typename Lane<Scalar>::type;
  constexpr int kWidth = Lane<Scalar>::kWidth;
  Vector sums[Lanes];
  for (int lane = 0; lane < Lanes; ++lane) sums[lane] = Vector{};
  for (Eigen::Index k = 0; k < depth; ++k) {
    const Vector xk = Vector{} + x[k];
    const Scalar* column = w + k * stride;
    for (int lane = 0; lane < Lanes - 1; ++lane)
      sums[lane] += load_lane<Scalar>(column + lane * kWidth) * xk;
    sums[Lanes - 1] += load_lane<Scalar>(column + last) * xk;
  }
  for (int lane = 0; lane < Lanes - 1; ++lane) store_lane<Scalar>(y + lane * kWidth, sums[lane]);
  store_lane<Scalar>(y + last, sums[Lanes - 1]);
}

constexpr int kMaxLanes = 8;  // accumulators per pass; 16 vector registers in all

template <class Scalar>
void group_times_vector(int lanes, const Scalar* w, Eigen::Index stride, Eigen::Index depth,
                        const Scalar* x, Scalar* y, Eigen::Index last) {
  switch (lanes) {
    case 1: return lanes_times_vector<Scalar, 1>(w, stride, depth, x, y, last);
    case 2: return lanes_times_vector<Scalar, 2>(w, stride, depth, x, y, last);
    case 3: return lanes_times_vector<Scalar, 3>(w, stride, depth, x, y, last);
    case 4: return lanes_times_vector<Scalar, 4>(w, stride, depth, x, y, last);
    case 5: return lanes_times_vector<Scalar, 5>(w, stride, depth, x, y, last);
    case 6: return lanes_times_vector<Scalar, 6>(w, stride, depth, x, y, last);
    case 7: return lanes_times_vector<Scalar, 7>(w, stride, depth, x, y, last);
    default: return lanes_times_vector<Scalar, kMaxLanes>(w, stride, depth, x, y, last);
  }
}

// Dot products of `Columns` weight columns with x at once, sharing x's loads.
template <class Scalar, int Columns>
void columns_dot_vector(const Scalar* w, Eigen::Index stride, Eigen::Index rows, const Scalar* x,
                        Scalar* y) {
  using Vector = typename Lane<Scalar>::type;
  constexpr int kWidth = Lane<Scalar>::kWidth;
  Vector sums[Columns];
  for (int c = 0; c < Columns; ++c) sums[c] = Vector{};
  Eigen::Index r = 0;
  for (; r + kWidth <= rows; r += kWidth) {
    const Vector xr = load_lane<Scalar>(x + r);
    for (int c = 0; c < Columns; ++c) sums[c] += load_lane<Scalar>(w + c * stride + r) * xr;
  }
  for (int c = 0; c < Columns; ++c) {
    Scalar total = 0;
    for (int i = 0; i < kWidth; ++i) total += sums[c][i];
    for (Eigen::Index tail = r; tail < rows; ++tail) total += w[c * stride + tail] * x[tail];
    y[c] = total;
  }
}

template <class Scalar>
void check_shapes(const char* what, Eigen::Index out_rows, Eigen::Index out_cols,
                  Eigen::Index inner, Eigen::Index input_rows, Eigen::Index input_cols,
                  Eigen::Index expected_rows) {
  if (inner != input_rows || out_rows != expected_rows || out_cols != input_cols) {
    throw std::invalid_argument(std::string(what) + ": shapes do not agree (inner " +
                                std::to_string(inner) + " vs input rows " +
                                std::to_string(input_rows) + ", output " +
                                std::to_string(out_rows) + " x " + std::to_string(out_cols) + ")");
  }
}

}  // namespace

template <class Scalar>
void multiply_few_columns(const ConstMatrixRef<Scalar>& weight, const ConstMatrixRef<Scalar>& input,
                          MatrixRef<Scalar> output) {
  check_shapes<Scalar>("multiply_few_columns", output.rows(), output.cols(), weight.cols(),
                       input.rows(), input.cols(), weight.rows());
  constexpr int kWidth = Lane<Scalar>::kWidth;
  const Eigen::Index rows = weight.rows();
  if (rows < kWidth) {  // too short for one lane
    output.noalias() = weight.lazyProduct(input);
    return;
  }
  const Eigen::Index lanes = (rows + kWidth - 1) / kWidth;
  const Eigen::Index passes = (lanes + kMaxLanes - 1) / kMaxLanes;
  for (Eigen::Index j = 0; j < input.cols(); ++j) {
    const Scalar* x = input.data() + j * input.outerStride();
    Scalar* y = output.data() + j * output.outerStride();
    Eigen::Index lanes_left = lanes;
    Eigen::Index row = 0;
    for (Eigen::Index pass = 0; pass < passes; ++pass) {
      // Lanes spread evenly over the passes; the last lane of all ends at the last row.
      const Eigen::Index pass_lanes = (lanes_left + (passes - pass) - 1) / (passes - pass);
      lanes_left -= pass_lanes;
      const Eigen::Index last = std::min((pass_lanes - 1) * kWidth, rows - kWidth - row);
      group_times_vector<Scalar>(static_cast<int>(pass_lanes), weight.data() + row,
                                 weight.outerStride(), weight.cols(), x, y + row, last);
      row += pass_lanes * kWidth;
    }
  }
}

template <class Scalar>
void multiply_transposed_few_columns(const ConstMatrixRef<Scalar>& weight,
                                     const ConstMatrixRef<Scalar>& input,
                                     MatrixRef<Scalar> output) {
  check_shapes<Scalar>("multiply_transposed_few_columns", output.rows(), output.cols(),
                       weight.rows(), input.rows(), input.cols(), weight.cols());
  constexpr int kColumns = 4;
  const Eigen::Index stride = weight.outerStride();
  for (Eigen::Index j = 0; j < input.cols(); ++j) {
    const Scalar* x = input.data() + j * input.outerStride();
    Scalar* y = output.data() + j * output.outerStride();
    Eigen::Index c = 0;
    for (; c + kColumns <= weight.cols(); c += kColumns)
      columns_dot_vector<Scalar, kColumns>(weight.data() + c * stride, stride, weight.rows(), x,
                                           y + c);
    for (; c < weight.cols(); ++c)
      columns_dot_vector<Scalar, 1>(weight.data() + c * stride, stride, weight.rows(), x, y + c);
  }
}

template STRATA_EXPORT void multiply_few_columns<float>(const ConstMatrixRef<float>&,
                                                        const ConstMatrixRef<float>&,
                                                        MatrixRef<float>);
template STRATA_EXPORT void multiply_few_columns<double>(const ConstMatrixRef<double>&,
                                                         const ConstMatrixRef<double>&,
                                                         MatrixRef<double>);
template STRATA_EXPORT void multiply_transposed_few_columns<float>(const ConstMatrixRef<float>&,
                                                                   const ConstMatrixRef<float>&,
                                                                   MatrixRef<float>);
template STRATA_EXPORT void multiply_transposed_few_columns<double>(const ConstMatrixRef<double>&,
                                                                    const ConstMatrixRef<double>&,
                                                                    MatrixRef<double>);

}  // namespace strata::nn
