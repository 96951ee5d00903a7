// Every layer's backward pass against central finite differences (double precision).
#include <gtest/gtest.h>

#include <vector>

#include "strata/nn/dense.hpp"
#include "strata/nn/dropout.hpp"
#include "strata/nn/embedding.hpp"
#include "strata/nn/gru.hpp"
#include "strata/nn/gru_encoder.hpp"
#include "strata/nn/initializers.hpp"
#include "strata/nn/multi_level_heads.hpp"
#include "strata/nn/softmax_cross_entropy.hpp"
#include "strata_testing/gradient_check.hpp"

namespace strata::nn {
namespace {

using testing::expect_gradient_matches;
using testing::expect_input_gradient_matches;

Matrix<double> random_matrix(int rows, int cols, Random* random) {
  Matrix<double> values(rows, cols);
  fill_truncated_normal(&values, 0.7, random);
  return values;
}

// L = sum(R .* Y): dL/dY = R.
double projection(const Matrix<double>& output, const Matrix<double>& weights) {
  return output.cwiseProduct(weights).sum();
}

class DenseGradient : public ::testing::TestWithParam<Activation> {};

TEST_P(DenseGradient, WeightsBiasAndInputMatchFiniteDifferences) {
  Random random(7);
  Dense<double> layer("dense", 5, 4, GetParam());
  layer.initialize(0.5, &random);
  Matrix<double> input = random_matrix(5, 3, &random);
  const Matrix<double> weights = random_matrix(4, 3, &random);
  typename Dense<double>::Cache cache;
  layer.forward(input, &cache);
  for (Parameter<double>* parameter : layer.parameters()) parameter->zero_gradient();
  const Matrix<double> d_input = layer.backward(weights, cache);
  const auto loss = [&]() { return projection(layer.forward(input, nullptr), weights); };
  for (Parameter<double>* parameter : layer.parameters()) {
    const Matrix<double> analytic = parameter->gradient;
    expect_gradient_matches(parameter, analytic, loss);
  }
  expect_input_gradient_matches(&input, d_input, loss, "dense input");
}

INSTANTIATE_TEST_SUITE_P(Activations, DenseGradient,
                         ::testing::Values(Activation::kLinear, Activation::kRelu));

TEST(EmbeddingGradient, LookupAndBagSumScatterIntoTheirRows) {
  Random random(3);
  Embedding<double> embedding("embedding", 6, 4);
  embedding.initialize(0.5, &random);
  const std::vector<int> ids = {2, 5, 2, 1};
  const Matrix<double> weights = random_matrix(4, 4, &random);
  embedding.parameters()[0]->zero_gradient();
  embedding.backward_lookup(ids, weights);
  Matrix<double> analytic = embedding.parameters()[0]->gradient;
  expect_gradient_matches(embedding.parameters()[0], analytic,
                          [&]() { return projection(embedding.lookup(ids), weights); });

  const std::vector<int> first = {1, 3, 3};
  const std::vector<int> second = {};
  const std::vector<int> third = {5, 0};
  const std::vector<const std::vector<int>*> bags = {&first, &second, &third};
  const Matrix<double> bag_weights = random_matrix(4, 3, &random);
  embedding.parameters()[0]->zero_gradient();
  embedding.backward_bag_sum(bags, bag_weights);
  analytic = embedding.parameters()[0]->gradient;
  expect_gradient_matches(embedding.parameters()[0], analytic,
                          [&]() { return projection(embedding.bag_sum(bags), bag_weights); });
  // A repeated word counts twice, an empty bag is zero.
  const Matrix<double> sums = embedding.bag_sum(bags);
  const Matrix<double> table = embedding.parameters()[0]->value;
  EXPECT_TRUE(sums.col(0).isApprox(table.col(1) + 2.0 * table.col(3)));
  EXPECT_TRUE(sums.col(1).isZero());
}

TEST(GruGradient, VariableLengthBatchMatchesFiniteDifferences) {
  Random random(11);
  Gru<double> gru("gru", 3, 4);
  gru.initialize(&random);
  // Lengths 3, 0, 5, 1: zero-length and unsorted input exercise the packing.
  const std::vector<int> a = {1, 2, 3}, b = {}, c = {4, 5, 6, 7, 8}, d = {9};
  const PackedSequences packing = PackedSequences::pack({&a, &b, &c, &d});
  EXPECT_EQ(packing.batch_sizes, (std::vector<int>{3, 2, 2, 1, 1}));
  Matrix<double> inputs = random_matrix(3, packing.columns(), &random);
  const Matrix<double> weights = random_matrix(4, 4, &random);
  typename Gru<double>::Cache cache;
  const Matrix<double> final_state = gru.forward(inputs, packing, &cache);
  // Column 3 of the packed order is the empty sequence: its state stays zero.
  EXPECT_TRUE(final_state.col(3).isZero());
  for (Parameter<double>* parameter : gru.parameters()) parameter->zero_gradient();
  const Matrix<double> d_inputs = gru.backward(weights, cache);
  const auto loss = [&]() { return projection(gru.forward(inputs, packing, nullptr), weights); };
  for (Parameter<double>* parameter : gru.parameters()) {
    const Matrix<double> analytic = parameter->gradient;
    expect_gradient_matches(parameter, analytic, loss);
  }
  expect_input_gradient_matches(&inputs, d_inputs, loss, "gru inputs");
}

TEST(GruForward, FollowsTensorFlowsConventionOnOneStep) {
  Random random(5);
  Gru<double> gru("gru", 2, 3);
  gru.initialize(&random);
  const std::vector<int> one = {0};
  const PackedSequences packing = PackedSequences::pack({&one});
  Matrix<double> x(2, 1);
  x << 0.3, -0.8;
  const Matrix<double> h = gru.forward(x, packing, nullptr);
  // From h0 = 0: u = sigmoid(Wu x + 1), c = tanh(Wc x), h1 = u*0 + (1-u)*c.
  const Matrix<double>& w = gru.parameters()[0]->value;
  const Matrix<double>& bias = gru.parameters()[2]->value;
  for (int i = 0; i < 3; ++i) {
    EXPECT_DOUBLE_EQ(bias(i, 0), 1.0);
    EXPECT_DOUBLE_EQ(bias(3 + i, 0), 1.0);
    EXPECT_DOUBLE_EQ(bias(6 + i, 0), 0.0);
    const double u = 1.0 / (1.0 + std::exp(-(w.row(3 + i).dot(x.col(0)) + 1.0)));
    const double c = std::tanh(w.row(6 + i).dot(x.col(0)));
    EXPECT_NEAR(h(i, 0), (1.0 - u) * c, 1e-12);
  }
}

TEST(GruEncoderGradient, EmbeddingDropoutGruChainMatchesFiniteDifferences) {
  Random init(2);
  GruEncoder<double> encoder(7, 3, 4, 0.5);
  encoder.initialize(0.5, &init);
  const std::vector<int> a = {1, 2, 3, 2}, b = {6}, c = {4, 5};
  const std::vector<const std::vector<int>*> sentences = {&a, &b, &c};
  Random weight_random(9);
  const Matrix<double> weights = random_matrix(4, 3, &weight_random);
  const auto loss = [&]() {
    Random dropout(42);  // the same masks at every evaluation
    typename GruEncoder<double>::Cache cache;
    return projection(encoder.forward(sentences, 3, &dropout, &cache), weights);
  };
  for (Parameter<double>* parameter : encoder.parameters()) parameter->zero_gradient();
  Random dropout(42);
  typename GruEncoder<double>::Cache cache;
  encoder.forward(sentences, 3, &dropout, &cache);
  encoder.backward(weights, &cache);
  for (Parameter<double>* parameter : encoder.parameters()) {
    const Matrix<double> analytic = parameter->gradient;
    expect_gradient_matches(parameter, analytic, loss);
  }
}

TEST(DropoutGradient, MaskIsAppliedForwardAndBackward) {
  Random random(1);
  Dropout<double> dropout(0.5);
  Matrix<double> input = random_matrix(6, 50, &random);
  typename Dropout<double>::Cache cache;
  const Matrix<double> output = dropout.forward(input, &random, &cache);
  int kept = 0;
  for (Eigen::Index i = 0; i < input.size(); ++i) {
    const double scale = cache.scaled_mask.data()[i];
    ASSERT_TRUE(scale == 0.0 || scale == 2.0);
    kept += scale > 0.0;
    EXPECT_DOUBLE_EQ(output.data()[i], input.data()[i] * scale);
  }
  EXPECT_GT(kept, 110);  // about half of 300
  EXPECT_LT(kept, 190);
  const Matrix<double> upstream = random_matrix(6, 50, &random);
  EXPECT_TRUE(dropout.backward(upstream, cache).isApprox(upstream.cwiseProduct(cache.scaled_mask)));
  // Inference is the identity.
  EXPECT_TRUE(dropout.forward(input, &random, nullptr).isApprox(input));
}

TEST(SoftmaxCrossEntropyGradient, MatchesFiniteDifferences) {
  Random random(4);
  Matrix<double> logits = random_matrix(5, 3, &random) * 3.0;
  const std::vector<int> labels = {4, 0, 2};
  Matrix<double> d_logits;
  const double loss = softmax_cross_entropy(logits, labels, &d_logits);
  const Matrix<double> probabilities = softmax_columns(logits);
  double expected = 0.0;
  for (int j = 0; j < 3; ++j) expected -= std::log(probabilities(labels[j], j)) / 3.0;
  EXPECT_NEAR(loss, expected, 1e-12);
  expect_input_gradient_matches(
      &logits, d_logits, [&]() { return softmax_cross_entropy<double>(logits, labels, nullptr); },
      "logits");
  EXPECT_THROW(softmax_cross_entropy<double>(logits, {0, 1}, nullptr), std::invalid_argument);
  EXPECT_THROW(softmax_cross_entropy<double>(logits, {0, 1, 5}, nullptr), std::invalid_argument);
}

TEST(MultiLevelHeadsGradient, LevelStepMatchesFiniteDifferences) {
  MultiLevelHeadSizes sizes;
  sizes.input = 4;
  sizes.shared = 5;
  sizes.head_hidden = 4;
  sizes.level_hidden = 3;
  sizes.classes = {3, 4, 2};
  MultiLevelHeads<double> heads(sizes);
  Random init(8);
  heads.initialize(0.5, &init);
  Matrix<double> encoding = random_matrix(4, 3, &init);
  const std::vector<int> labels = {3, 0, 1};
  const auto loss = [&]() {
    Random dropout(5);
    Matrix<double> ignored;
    MultiLevelHeads<double> copy = heads;
    return copy.train_step(encoding, 1, labels, &dropout, &ignored);
  };
  for (Parameter<double>* parameter : heads.parameters()) parameter->zero_gradient();
  Random dropout(5);
  Matrix<double> d_encoding;
  heads.train_step(encoding, 1, labels, &dropout, &d_encoding);
  const ParameterList<double> level_parameters = heads.level_parameters(1);
  for (Parameter<double>* parameter : heads.parameters()) {
    const bool in_step = std::find(level_parameters.begin(), level_parameters.end(), parameter) !=
                         level_parameters.end();
    if (!in_step) {
      // The other levels' heads get no gradient from a level-1 step.
      EXPECT_TRUE(parameter->gradient.isZero()) << parameter->name;
      continue;
    }
    const Matrix<double> analytic = parameter->gradient;
    expect_gradient_matches(parameter, analytic, loss);
  }
  expect_input_gradient_matches(&encoding, d_encoding, loss, "encoding");
}

}  // namespace
}  // namespace strata::nn
