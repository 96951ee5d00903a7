// Candidate scores from trained IBM2 tables (spec grounders-and-data.md §4.2).
#include "strata_ibm2/ibm2_scoring.hpp"

#include <cmath>
#include <limits>
#include <random>

namespace strata::ibm2 {

double additive_score(const Ibm2Tables& tables, const std::vector<int>& english,
                      const std::vector<int>& source) {
  const int m = static_cast<int>(english.size());
  const int l = static_cast<int>(source.size()) - 1;
  const double eta = tables.length.at(l, m);
  if (eta == 0.0) return 0.0;
  double sum = 0.0;
  for (int i = 0; i <= l; ++i) {
    for (int j = 1; j <= m; ++j) {
      sum += tables.distortion.at(i, j, l, m) * tables.translation.at(english[j - 1], source[i]);
    }
  }
  return eta * sum;
}

double log_likelihood_score(const Ibm2Tables& tables, const std::vector<int>& english,
                            const std::vector<int>& source) {
  const int m = static_cast<int>(english.size());
  const int l = static_cast<int>(source.size()) - 1;
  const double eta = tables.length.at(l, m);
  constexpr double kNegativeInfinity = -std::numeric_limits<double>::infinity();
  if (eta == 0.0) return kNegativeInfinity;
  double log_score = std::log(eta);
  for (int j = 1; j <= m; ++j) {
    double word = 0.0;
    for (int i = 0; i <= l; ++i) {
      word += tables.distortion.at(i, j, l, m) * tables.translation.at(english[j - 1], source[i]);
    }
    if (word <= 0.0) return kNegativeInfinity;
    log_score += std::log(word);
  }
  return log_score;
}

double sampled_score(const Ibm2Tables& tables, const std::vector<int>& english,
                     const std::vector<int>& source, int samples, std::uint64_t seed) {
  const int m = static_cast<int>(english.size());
  const int l = static_cast<int>(source.size()) - 1;
  const double eta = tables.length.at(l, m);
  if (eta == 0.0 || m == 0) return 0.0;
  // delta * tau for every (j, i), then products along sampled alignments.
  std::vector<double> joint(static_cast<std::size_t>(m) * (l + 1));
  for (int j = 1; j <= m; ++j) {
    for (int i = 0; i <= l; ++i) {
      joint[static_cast<std::size_t>(j - 1) * (l + 1) + i] =
          tables.distortion.at(i, j, l, m) * tables.translation.at(english[j - 1], source[i]);
    }
  }
  std::mt19937_64 generator(seed);
  std::uniform_int_distribution<int> position(0, l);
  double sum = 0.0;
  for (int sample = 0; sample < samples; ++sample) {
    double product = 1.0;
    for (int j = 1; j <= m; ++j)
      product *= joint[static_cast<std::size_t>(j - 1) * (l + 1) + position(generator)];
    sum += product;
  }
  return eta * sum;
}

}  // namespace strata::ibm2
