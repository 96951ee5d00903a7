#pragma once
/// @file
/// The goals a world can express at each level, in lifted form: the one place that enumerates
/// and validates them, for any number of rooms, doors and blocks.
///
/// - L0: goNorth, goSouth, goEast, goWest; agentInRoom / blockInRoom over rooms.
/// - L1: agentInRegion / blockInRegion over rooms and doors.
/// - L2: agentInRegion / blockInRegion over rooms.
/// A goal is one move (L0), or a conjunction of at most one agent atom and at most one atom per
/// block, the agent first and the blocks in map order. Rooms are named by colour (roomIsYellow)
/// when no other room shares it, else by name (room3); doors and blocks by name (door0, block1).

#include <cstdint>
#include <string>
#include <vector>

#include "strata/export.hpp"
#include "strata/level.hpp"
#include "strata/world.hpp"

namespace strata {

/// A world's argument choices at one level.
struct GoalGrammar {
  Level level = Level::kL2;
  std::string agent;                 ///< "agent0"
  std::vector<std::string> blocks;   ///< block names in map order
  std::vector<std::string> regions;  ///< lifted region names the level allows, rooms first
  std::size_t room_count = 0;        ///< regions[0, room_count) are rooms, the rest doors
};

/// The lifted name of a room: "roomIs" + its capitalised colour when unique, else its name.
STRATA_EXPORT std::string lifted_room_name(const WorldMap& map, std::size_t room_index);

STRATA_EXPORT GoalGrammar goal_grammar(const WorldMap& map, Level level);

/// The label of a conjunction: `agent_region` (empty = no agent atom) and one region per block
/// of the grammar (empty = no atom for that block). Empty when every part is empty.
STRATA_EXPORT std::string conjunction_label(const GoalGrammar& grammar,
                                            const std::string& agent_region,
                                            const std::vector<std::string>& block_regions);

/// How many goals expressible_goals() lists (without listing them).
STRATA_EXPORT std::uint64_t count_expressible_goals(const WorldMap& map, Level level);

/// Every goal label of the world at `level`, in a fixed order (moves first at L0, then the
/// conjunctions with the agent's choice varying fastest). Throws std::length_error beyond
/// `limit` goals.
STRATA_EXPORT std::vector<std::string> expressible_goals(const WorldMap& map, Level level,
                                                         std::uint64_t limit = 1000000);

/// Empty when `label` is a goal of the world at `level`; else why not, naming what exists.
STRATA_EXPORT std::string why_not_expressible(const WorldMap& map, Level level,
                                              const std::string& label);

}  // namespace strata
