// The few-column product kernels against Eigen's GEMM, and the GRU and Dense layers that use
// them: the same results to rounding, and gradients that still match finite differences.
#include <gtest/gtest.h>

#include <vector>

#include "strata/nn/dense.hpp"
#include "strata/nn/gru.hpp"
#include "strata/nn/initializers.hpp"
#include "strata/nn/small_product.hpp"
#include "strata_testing/gradient_check.hpp"

namespace strata::nn {
namespace {

using testing::expect_gradient_matches;
using testing::expect_input_gradient_matches;

template <class Scalar>
Matrix<Scalar> random_values(Eigen::Index rows, Eigen::Index cols, Random* random) {
  Matrix<Scalar> values(rows, cols);
  fill_truncated_normal(&values, 1.0, random);
  return values;
}

// Largest |a - b| relative to the largest |b| (1 when b is all zero).
template <class Scalar>
double relative_difference(const Matrix<Scalar>& a, const Matrix<Scalar>& b) {
  const double scale = std::max(1.0, static_cast<double>(b.cwiseAbs().maxCoeff()));
  return static_cast<double>((a - b).cwiseAbs().maxCoeff()) / scale;
}

template <class Scalar>
void expect_kernels_match_gemm(double tolerance) {
  Random random(3);
  // Row counts below one lane, at lane multiples and between them (the overlapping last lane),
  // and past one pass of accumulators; weights and inputs are blocks of larger matrices.
  for (const Eigen::Index rows : {1, 3, 4, 7, 8, 9, 16, 30, 31, 50, 65, 100, 150}) {
    for (const Eigen::Index depth : {1, 5, 30, 50}) {
      for (const Eigen::Index cols : {1, 2, 3, 8}) {
        const Matrix<Scalar> weight_store = random_values<Scalar>(rows + 3, depth + 2, &random);
        const auto weight = weight_store.block(2, 1, rows, depth);
        const Matrix<Scalar> input_store = random_values<Scalar>(depth + 4, cols + 1, &random);
        const auto input = input_store.block(1, 1, depth, cols);
        Matrix<Scalar> fast = Matrix<Scalar>::Constant(rows, cols, Scalar(7));
        multiply_few_columns<Scalar>(weight, input, fast);
        const Matrix<Scalar> gemm = weight * input;
        EXPECT_LT(relative_difference(fast, gemm), tolerance)
            << rows << " x " << depth << " times " << cols << " columns";

        const Matrix<Scalar> back_store = random_values<Scalar>(rows + 2, cols, &random);
        const auto back = back_store.bottomRows(rows);
        Matrix<Scalar> fast_transposed = Matrix<Scalar>::Constant(depth, cols, Scalar(7));
        multiply_transposed_few_columns<Scalar>(weight, back, fast_transposed);
        const Matrix<Scalar> gemm_transposed = weight.transpose() * back;
        EXPECT_LT(relative_difference(fast_transposed, gemm_transposed), tolerance)
            << "transposed " << rows << " x " << depth << " times " << cols << " columns";
      }
    }
  }
}

TEST(FewColumnProducts, MatchEigensGemmInSinglePrecision) {
  expect_kernels_match_gemm<float>(1e-5);
}

TEST(FewColumnProducts, MatchEigensGemmInDoublePrecision) {
  expect_kernels_match_gemm<double>(1e-12);
}

TEST(FewColumnProducts, RefuseShapesThatDoNotAgree) {
  const Matrix<float> weight = Matrix<float>::Ones(10, 4);
  const Matrix<float> input = Matrix<float>::Ones(5, 2);
  Matrix<float> output(10, 2);
  EXPECT_THROW(multiply_few_columns<float>(weight, input, output), std::invalid_argument);
}

// The GRU takes the few-column path when few sequences are active and the GEMM when many are:
// ten copies of a batch (GEMM at every step) give each sentence's state read alone (kernels).
TEST(FewColumnProducts, GruStatesAgreeBetweenTheGemmAndTheFewColumnPath) {
  Random random(17);
  Gru<float> gru("gru", 30, 50);
  gru.initialize(&random);
  const std::vector<std::vector<int>> sentences = {{0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11},
                                                   {3, 1, 4, 1, 5, 9, 2, 6, 5, 3, 5, 8}};
  const Matrix<float> vocabulary = random_values<float>(30, 12, &random);
  const auto embed = [&](const PackedSequences& packing) {
    Matrix<float> inputs(30, packing.columns());
    for (std::size_t j = 0; j < packing.ids.size(); ++j)
      inputs.col(static_cast<Eigen::Index>(j)) = vocabulary.col(packing.ids[j]);
    return inputs;
  };
  std::vector<const std::vector<int>*> many;
  for (int copy = 0; copy < 10; ++copy) many.push_back(&sentences[copy % 2]);
  const PackedSequences many_packing = PackedSequences::pack(many);
  ASSERT_GT(many_packing.batch_sizes.front(), kFewColumns);
  const Matrix<float> many_states = gru.forward(embed(many_packing), many_packing, nullptr);
  for (int s = 0; s < 2; ++s) {
    const PackedSequences alone = PackedSequences::pack({&sentences[s]});
    const Matrix<float> state = gru.forward(embed(alone), alone, nullptr);
    // Equal lengths keep their batch order, so packed column j is copy j.
    EXPECT_LT(relative_difference<float>(state, many_states.col(s)), 1e-5) << "sentence " << s;
  }
}

// Widths that give the kernels an overlapping last lane and a scalar tail (hidden 10: rows 20
// and 10 in lanes of four doubles), checked against finite differences.
TEST(FewColumnProducts, GruAndDenseGradientsMatchFiniteDifferencesAtOddWidths) {
  Random random(23);
  Gru<double> gru("gru", 7, 10);
  gru.initialize(&random);
  Dense<double> dense("dense", 10, 13, Activation::kRelu);
  dense.initialize(0.5, &random);
  const std::vector<int> a = {1, 2, 3, 4}, b = {5, 6};
  const PackedSequences packing = PackedSequences::pack({&a, &b});
  Matrix<double> inputs = random_values<double>(7, packing.columns(), &random);
  const Matrix<double> weights = random_values<double>(13, 2, &random);
  const auto loss = [&]() {
    return dense.forward(gru.forward(inputs, packing, nullptr), nullptr)
        .cwiseProduct(weights)
        .sum();
  };
  typename Gru<double>::Cache gru_cache;
  typename Dense<double>::Cache dense_cache;
  dense.forward(gru.forward(inputs, packing, &gru_cache), &dense_cache);
  for (Parameter<double>* parameter : gru.parameters()) parameter->zero_gradient();
  for (Parameter<double>* parameter : dense.parameters()) parameter->zero_gradient();
  const Matrix<double> d_inputs = gru.backward(dense.backward(weights, dense_cache), gru_cache);
  for (Parameter<double>* parameter : gru.parameters())
    expect_gradient_matches(parameter, parameter->gradient, loss);
  for (Parameter<double>* parameter : dense.parameters())
    expect_gradient_matches(parameter, parameter->gradient, loss);
  expect_input_gradient_matches(&inputs, d_inputs, loss, "gru inputs");
}

}  // namespace
}  // namespace strata::nn
