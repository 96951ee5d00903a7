// The whole MultiRnn loss of each level's training step against central finite differences
// (double precision), and the model file's sizes.
#include "strata_multi_rnn/multi_rnn_network.hpp"

#include <gtest/gtest.h>

#include "strata_testing/multi_level_network_check.hpp"

namespace strata::multi_rnn {
namespace {

class MultiRnnLevelStep : public ::testing::TestWithParam<int> {};

TEST_P(MultiRnnLevelStep, WholeLossGradientMatchesFiniteDifferences) {
  const MultiRnnSizes sizes{nn::testing::small_multi_level_sizes(), /*gru=*/5};
  nn::testing::expect_level_step_gradients_match<MultiRnnNetwork<double>>(sizes, GetParam());
}

INSTANTIATE_TEST_SUITE_P(Levels, MultiRnnLevelStep, ::testing::Values(0, 1, 2));

TEST(MultiRnnSizes, RoundTripAndRefuseZeroSizes) {
  nn::testing::expect_sizes_round_trip_and_refuse_zero_sizes<MultiRnnSizes>();
}

}  // namespace
}  // namespace strata::multi_rnn
