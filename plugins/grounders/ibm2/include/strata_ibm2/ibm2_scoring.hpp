#pragma once
// The three ways to score a candidate machine-language sentence f for English e with trained
// tables (spec grounders-and-data.md §4.2). Higher is better for all three.

#include <cstdint>
#include <vector>

#include "strata_ibm2/ibm2_tables.hpp"

namespace strata::ibm2 {

enum class ScorerKind : int {
  kAdditive = 0,    ///< the paper's Fig. 5: eta * sum_i sum_j delta * tau (not a likelihood)
  kLikelihood = 1,  ///< log(eta * prod_j sum_i delta * tau), the proper IBM2 likelihood
  kSampled = 2,     ///< the paper's Fig. 4: eta * sum over sampled alignments of prod_j delta * tau
};

/// `english` ids (-1 = unseen word), `source` ids with NULL first.
double additive_score(const Ibm2Tables& tables, const std::vector<int>& english,
                      const std::vector<int>& source);
/// Natural log; -infinity when eta or a word's alignment sum is 0.
double log_likelihood_score(const Ibm2Tables& tables, const std::vector<int>& english,
                            const std::vector<int>& source);
/// `samples` uniform alignments drawn from a generator seeded with `seed`.
double sampled_score(const Ibm2Tables& tables, const std::vector<int>& english,
                     const std::vector<int>& source, int samples, std::uint64_t seed);

}  // namespace strata::ibm2
