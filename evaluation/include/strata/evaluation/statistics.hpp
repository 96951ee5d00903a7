#pragma once
/// @file
/// Small descriptive statistics and the Wilcoxon signed-rank test, for the benchmarks.

#include <vector>

#include "strata/export.hpp"

namespace strata {

/// The median; std::invalid_argument on an empty sample.
STRATA_EXPORT double median(std::vector<double> values);

/// The q-th percentile (q in [0, 100]) with linear interpolation between order statistics
/// (numpy's default). std::invalid_argument on an empty sample or q outside [0, 100].
STRATA_EXPORT double percentile(std::vector<double> values, double q);

/// Result of a two-sided Wilcoxon signed-rank test on paired samples.
struct WilcoxonSignedRank {
  int pairs = 0;           ///< pairs with a non-zero difference (zeros are dropped)
  double w_plus = 0.0;     ///< rank sum of the positive differences x - y
  double w_minus = 0.0;    ///< rank sum of the negative differences
  double statistic = 0.0;  ///< min(w_plus, w_minus)
  double z = 0.0;          ///< normal approximation of w_plus, tie-corrected, no continuity term
  double p_value = 1.0;    ///< two-sided, from z
};

/// Wilcoxon signed-rank test of x against y (paired). Zero differences are dropped (Wilcoxon's
/// method), tied |differences| get average ranks and the variance is corrected for the ties:
/// var = n(n+1)(2n+1)/24 - sum(t^3 - t)/48. std::invalid_argument if the sizes differ.
STRATA_EXPORT WilcoxonSignedRank wilcoxon_signed_rank(const std::vector<double>& x,
                                                      const std::vector<double>& y);

}  // namespace strata
