#pragma once
// EM training of IBM Model 2 as the paper ran it: IBM1 bake-in (tau only), then IBM2 (tau and
// delta), with the M-step inside the per-pair loop (online EM) and a per-type normaliser.

#include <cstdint>
#include <functional>
#include <vector>

#include "strata_ibm2/ibm2_tables.hpp"

namespace strata::ibm2 {

/// One training pair on integer ids. `source` starts with NULL (id 0) at position 0.
struct IdPair {
  std::vector<int> english;
  std::vector<int> source;
};

struct EmSchedule {
  int ibm1_iterations = 10;
  int ibm2_iterations = 15;
};

/// Trains the three tables from `pairs` in the given order (the order matters: online EM).
/// `progress(done, total)` is called once per iteration.
Ibm2Tables train_ibm2(const std::vector<IdPair>& pairs, int english_size, int source_size,
                      const EmSchedule& schedule,
                      const std::function<void(std::int64_t, std::int64_t)>& progress);

}  // namespace strata::ibm2
