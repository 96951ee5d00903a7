// Interleaved per-level minibatch order of the Multi models.
#include <algorithm>

#include "strata/nn/minibatches.hpp"
#include "strata/nn/multi_level_schedule.hpp"

namespace strata::nn {

std::vector<LevelStep> multi_level_schedule(const std::array<int, kNumLevels>& level_sizes,
                                            int batch_size) {
  std::array<std::vector<std::pair<int, int>>, kNumLevels> batches;
  std::size_t most = 0;
  for (int level = 0; level < kNumLevels; ++level) {
    batches[level] = paper_minibatches(level_sizes[level], batch_size);
    most = std::max(most, batches[level].size());
  }
  std::vector<LevelStep> steps;
  for (std::size_t b = 0; b < most; ++b) {
    for (int level = 0; level < kNumLevels; ++level) {
      if (b < batches[level].size()) {
        steps.push_back({level, batches[level][b].first, batches[level][b].second});
      }
    }
  }
  return steps;
}

}  // namespace strata::nn
