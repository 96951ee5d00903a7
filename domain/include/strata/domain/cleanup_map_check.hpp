#pragma once
// Consistency checks of a WorldMap, shared by the hierarchy (std::invalid_argument) and the world
// config reader (ConfigError with the offending item's line).

#include <string>
#include <vector>

#include "strata/export.hpp"
#include "strata/world.hpp"

namespace strata::cleanup {

/// One thing wrong with a map: which item ("grid", "rooms", "doors", "blocks", "agent"), its
/// index in that list (-1 for grid/agent), and what is wrong.
struct MapProblem {
  std::string section;
  int index = -1;
  std::string message;
};

/// Largest grid side accepted; keeps precomputed tables small and keys packable.
inline constexpr int kMaxGridSide = 1024;
/// Most blocks a map may have (the L0 state packs them into 64 bits).
inline constexpr int kMaxBlocks = 16;

/// Every problem found, in a fixed order (grid, rooms, doors, agent, blocks).
STRATA_EXPORT std::vector<MapProblem> check_world_map(const WorldMap& map);

/// "rooms[1] (room1): ..." for messages.
STRATA_EXPORT std::string describe(const MapProblem& problem, const WorldMap& map);

/// Letters, digits and '_' only, 1..64 characters (goal identifiers).
STRATA_EXPORT bool is_identifier(const std::string& text);

}  // namespace strata::cleanup
