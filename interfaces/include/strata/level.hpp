#pragma once
/// @file
/// Abstraction levels of the Cleanup World hierarchy.

#include <optional>
#include <string>
#include <string_view>

#include "strata/export.hpp"

namespace strata {

/// L0 = grid cells, L1 = rooms and doors, L2 = rooms only.
enum class Level : int { kL0 = 0, kL1 = 1, kL2 = 2 };

inline constexpr int kNumLevels = 3;

/// "L0", "L1", "L2".
STRATA_EXPORT std::string to_string(Level level);
/// Parses "L0"/"L1"/"L2" (also "l1", "0"); nullopt on anything else.
STRATA_EXPORT std::optional<Level> parse_level(std::string_view text);

}  // namespace strata
