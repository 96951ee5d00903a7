#include "strata/evaluation/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

namespace strata {

double median(std::vector<double> values) {
  if (values.empty()) throw std::invalid_argument("median of an empty sample");
  return percentile(std::move(values), 50.0);
}

double percentile(std::vector<double> values, double q) {
  if (values.empty()) throw std::invalid_argument("percentile of an empty sample");
  if (!(q >= 0.0 && q <= 100.0)) {
    throw std::invalid_argument("percentile " + std::to_string(q) + " is outside [0, 100]");
  }
  std::sort(values.begin(), values.end());
  const double position = q / 100.0 * static_cast<double>(values.size() - 1);
  const std::size_t below = static_cast<std::size_t>(std::floor(position));
  const std::size_t above = std::min(below + 1, values.size() - 1);
  const double fraction = position - static_cast<double>(below);
  return values[below] + fraction * (values[above] - values[below]);
}

WilcoxonSignedRank wilcoxon_signed_rank(const std::vector<double>& x,
                                        const std::vector<double>& y) {
  if (x.size() != y.size()) {
    throw std::invalid_argument("wilcoxon_signed_rank: " + std::to_string(x.size()) + " and " +
                                std::to_string(y.size()) + " values are not paired");
  }
  std::vector<double> differences;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (x[i] - y[i] != 0.0) differences.push_back(x[i] - y[i]);
  }
  WilcoxonSignedRank result;
  result.pairs = static_cast<int>(differences.size());
  if (differences.empty()) return result;

  std::vector<std::size_t> order(differences.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return std::abs(differences[a]) < std::abs(differences[b]);
  });
  double tie_term = 0.0;
  for (std::size_t first = 0; first < order.size();) {
    std::size_t last = first;
    while (last + 1 < order.size() &&
           std::abs(differences[order[last + 1]]) == std::abs(differences[order[first]])) {
      ++last;
    }
    const double average_rank = (static_cast<double>(first + last) / 2.0) + 1.0;
    const double ties = static_cast<double>(last - first + 1);
    tie_term += ties * ties * ties - ties;
    for (std::size_t i = first; i <= last; ++i) {
      (differences[order[i]] > 0 ? result.w_plus : result.w_minus) += average_rank;
    }
    first = last + 1;
  }
  const double n = static_cast<double>(differences.size());
  const double mean = n * (n + 1.0) / 4.0;
  const double variance = n * (n + 1.0) * (2.0 * n + 1.0) / 24.0 - tie_term / 48.0;
  result.statistic = std::min(result.w_plus, result.w_minus);
  if (variance > 0.0) {
    result.z = (result.w_plus - mean) / std::sqrt(variance);
    result.p_value = std::erfc(std::abs(result.z) / std::sqrt(2.0));
  }
  return result;
}

}  // namespace strata
