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

}  // namespace
}  // namespace strata::lifted
