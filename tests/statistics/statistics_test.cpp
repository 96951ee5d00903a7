#include "strata/evaluation/statistics.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace strata {
namespace {

TEST(Percentile, InterpolatesLinearlyBetweenOrderStatisticsLikeNumpy) {
  const std::vector<double> values = {15, 20, 35, 40, 50};
  EXPECT_DOUBLE_EQ(median(values), 35);
  EXPECT_DOUBLE_EQ(percentile(values, 0), 15);
  EXPECT_DOUBLE_EQ(percentile(values, 100), 50);
  EXPECT_DOUBLE_EQ(percentile(values, 40), 29);  // position 1.6: 20 + 0.6 * 15
  EXPECT_DOUBLE_EQ(percentile(values, 90), 46);  // position 3.6: 40 + 0.6 * 10
  EXPECT_DOUBLE_EQ(median({4, 1, 3, 2}), 2.5);
  EXPECT_THROW(median({}), std::invalid_argument);
  EXPECT_THROW(percentile(values, 101), std::invalid_argument);
}

// Darwin's Zea mays data (Fisher, The Design of Experiments): cross- minus self-fertilised
// heights in eighths of an inch. Normal approximation as in scipy.stats.wilcoxon(d,
// method="approx"), whose documentation gives statistic 24 and p = 0.04088813291185591.
TEST(WilcoxonSignedRank, MatchesTheTextbookZeaMaysResult) {
  const std::vector<double> d = {6, 8, 14, 16, 23, 24, 28, 29, 41, -48, 49, 56, 60, -67, 75};
  const std::vector<double> zeros(d.size(), 0.0);
  const WilcoxonSignedRank result = wilcoxon_signed_rank(d, zeros);
  EXPECT_EQ(result.pairs, 15);
  EXPECT_DOUBLE_EQ(result.w_minus, 24);
  EXPECT_DOUBLE_EQ(result.w_plus, 96);
  EXPECT_DOUBLE_EQ(result.statistic, 24);
  EXPECT_NEAR(result.p_value, 0.04088813291185591, 1e-12);
  EXPECT_NEAR(result.z, 2.0446626032894333, 1e-12);
  // Swapping the samples flips the sign of z, not the p-value.
  const WilcoxonSignedRank swapped = wilcoxon_signed_rank(zeros, d);
  EXPECT_NEAR(swapped.z, -result.z, 1e-12);
  EXPECT_NEAR(swapped.p_value, result.p_value, 1e-15);
}

// The Wikipedia example (10 pairs, one zero difference, one tie): W+ 27, W- 18 over n = 9;
// tie-corrected variance 71.25 - (2^3 - 2)/48 = 71.125, z = 4.5 / sqrt(71.125).
TEST(WilcoxonSignedRank, DropsZerosAndCorrectsTheVarianceForTies) {
  const std::vector<double> after = {125, 115, 130, 140, 140, 115, 140, 125, 140, 135};
  const std::vector<double> before = {110, 122, 125, 120, 140, 124, 123, 137, 135, 145};
  const WilcoxonSignedRank result = wilcoxon_signed_rank(after, before);
  EXPECT_EQ(result.pairs, 9);
  EXPECT_DOUBLE_EQ(result.w_plus, 27);
  EXPECT_DOUBLE_EQ(result.w_minus, 18);
  EXPECT_NEAR(result.z, 0.533582250055877, 1e-12);
  EXPECT_NEAR(result.p_value, 0.5936305914425295, 1e-12);
}

TEST(WilcoxonSignedRank, IdenticalSamplesGiveNoEvidenceAndUnpairedSamplesAreAnError) {
  const WilcoxonSignedRank same = wilcoxon_signed_rank({1, 2, 3}, {1, 2, 3});
  EXPECT_EQ(same.pairs, 0);
  EXPECT_EQ(same.p_value, 1.0);
  EXPECT_THROW(wilcoxon_signed_rank({1, 2}, {1}), std::invalid_argument);
}

}  // namespace
}  // namespace strata
