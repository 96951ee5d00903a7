// The whole lifted-network loss (five heads, some targets missing) against central finite
// differences in double precision.
#include "strata_lifted/lifted_network.hpp"

#include <gtest/gtest.h>

#include "strata_testing/gradient_check.hpp"

namespace strata::lifted {
namespace {

TEST(LiftedNetwork, WholeLossGradientMatchesFiniteDifferences) {
  LiftedSizes sizes;
  sizes.vocabulary = 9;
  sizes.embedding = 4;
  sizes.gru = 5;
  sizes.hidden = 6;
  sizes.classes = {3, 4, 5, 5, 4};
  LiftedNetwork<double> network(sizes);
  nn::Random init(3);
  network.initialize(0.5, 0.3, &init);
  const std::vector<int> a = {2, 3, 4, 3}, b = {5}, c = {6, 7, 1}, d = {8, 2};
  const std::vector<const std::vector<int>*> batch = {&a, &b, &c, &d};
  // A move (no regions), an agent goal, a block goal, and an agent + block goal.
  const std::array<std::vector<int>, kHeads> targets = {
      std::vector<int>{0, 2, 1, 2}, std::vector<int>{0, 1, 2, 3},
      std::vector<int>{kNoTarget, 4, kNoTarget, 0}, std::vector<int>{kNoTarget, kNoTarget, 3, 1},
      std::vector<int>{0, 1, 2, 3}};
  const int max_length = 3;
  const auto loss = [&]() {
    nn::Random dropout(17);
    LiftedNetwork<double> copy = network;
    return copy.train_step(batch, targets, max_length, &dropout);
  };
  const nn::ParameterList<double> parameters = network.parameters();
  nn::zero_gradients(parameters);
  nn::Random dropout(17);
  const double value = network.train_step(batch, targets, max_length, &dropout);
  EXPECT_NEAR(value, loss(), 1e-12);
  EXPECT_GT(value, 0.0);
  nn::testing::expect_network_gradients_match(parameters, parameters, loss, 30);
}

TEST(LiftedNetwork, PredictionsAreDistributionsPerHead) {
  LiftedSizes sizes;
  sizes.vocabulary = 5;
  sizes.classes = {3, 7, 9, 9, 12};
  LiftedNetwork<float> network(sizes);
  nn::Random init(1);
  network.initialize(0.5, 0.1, &init);
  const std::vector<int> a = {2, 3, 4};
  const auto probabilities = network.predict({&a}, 10);
  for (int head = 0; head < kHeads; ++head) {
    EXPECT_EQ(probabilities[head].rows(), sizes.classes[head]);
    EXPECT_NEAR(probabilities[head].sum(), 1.0f, 1e-5f);
  }
}

// The inference snapshot (projection table, aligned step weights, stacked heads) against the
// network's own predict: the same probabilities to rounding, for one sentence and a batch of
// unequal ones, and none of the network's changes after the snapshot was made.
template <class Scalar>
void expect_inference_matches_predict(double tolerance) {
  LiftedSizes sizes;
  sizes.vocabulary = 9;
  sizes.embedding = 7;
  sizes.gru = 13;
  sizes.hidden = 11;
  sizes.classes = {3, 7, 9, 9, 21};
  LiftedNetwork<Scalar> network(sizes);
  nn::Random init(4);
  network.initialize(0.7, 0.4, &init);
  const std::vector<int> a = {2, 3, 4, 8, 1, 0, 5, 6, 7, 2, 2, 3};
  const std::vector<int> b = {5};
  const std::vector<int> c = {8, 7, 6};
  const LiftedInference<Scalar> inference = network.inference();
  for (const std::vector<const std::vector<int>*>& batch :
       {std::vector<const std::vector<int>*>{&a}, {&a, &b, &c}, {&b, &c}}) {
    const auto direct = network.predict(batch, 10);
    const auto fast = inference.predict(batch, 10);
    for (int head = 0; head < kHeads; ++head) {
      ASSERT_EQ(fast[head].rows(), direct[head].rows());
      ASSERT_EQ(fast[head].cols(), direct[head].cols());
      EXPECT_LT((fast[head] - direct[head]).cwiseAbs().maxCoeff(), tolerance) << "head " << head;
    }
  }
  const std::vector<const std::vector<int>*> batch = {&a, &c};
  const auto before = network.predict(batch, 0);
  for (nn::Parameter<Scalar>* parameter : network.parameters()) parameter->value *= Scalar(1.3);
  const auto after = network.predict(batch, 0);
  EXPECT_GT((after[kJointHead] - before[kJointHead]).cwiseAbs().maxCoeff(), 1e-3);
  EXPECT_LT((inference.predict(batch, 0)[kJointHead] - before[kJointHead]).cwiseAbs().maxCoeff(),
            tolerance)
      << "a snapshot keeps the weights it was made from";
}

TEST(LiftedNetwork, InferenceSnapshotPredictsAsTheNetworkInSinglePrecision) {
  expect_inference_matches_predict<float>(1e-6);
}

TEST(LiftedNetwork, InferenceSnapshotPredictsAsTheNetworkInDoublePrecision) {
  expect_inference_matches_predict<double>(1e-12);
}

}  // namespace
}  // namespace strata::lifted
