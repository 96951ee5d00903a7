// The whole MultiNn loss of each level's training step against central finite differences (double
// precision), and the model file's sizes.
#include "strata_multi_nn/multi_nn_network.hpp"

#include <gtest/gtest.h>

#include "strata_testing/multi_level_network_check.hpp"

namespace strata::multi_nn {
namespace {

class MultiNnLevelStep : public ::testing::TestWithParam<int> {};

TEST_P(MultiNnLevelStep, WholeLossGradientMatchesFiniteDifferences) {
  const MultiNnSizes sizes{nn::testing::small_multi_level_sizes()};
  nn::testing::expect_level_step_gradients_match<MultiNnNetwork<double>>(sizes, GetParam());
}

INSTANTIATE_TEST_SUITE_P(Levels, MultiNnLevelStep, ::testing::Values(0, 1, 2));

TEST(MultiNnSizes, RoundTripAndRefuseZeroSizes) {
  nn::testing::expect_sizes_round_trip_and_refuse_zero_sizes<MultiNnSizes>();
}

}  // namespace
}  // namespace strata::multi_nn
