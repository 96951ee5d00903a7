#pragma once
/// @file
/// The Multi models' step order within one epoch (spec §3.1): batch b of L0, then batch b of
/// L1, then batch b of L2, for b = 0, 1, ...; a level takes part while its batch ends strictly
/// below its size (so 73 / 49 / 48 steps for the CV train sizes 1179 / 785 / 780).

#include <array>
#include <vector>

#include "strata/export.hpp"
#include "strata/level.hpp"

namespace strata::nn {

struct LevelStep {
  int level = 0;
  int begin = 0;  ///< range in that level's own list
  int end = 0;
};

STRATA_EXPORT std::vector<LevelStep> multi_level_schedule(
    const std::array<int, kNumLevels>& level_sizes, int batch_size);

}  // namespace strata::nn
