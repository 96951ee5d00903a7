// Grounded goals resolved to the domain's indices, and their evaluation at each level.
#pragma once

#include <vector>

#include "cleanup_state.hpp"
#include "strata/goal.hpp"

namespace strata::cleanup {

struct ResolvedAtom {
  Predicate predicate = Predicate::kAgentInRegion;
  int object = -1;       ///< -1 = the agent, else a block index
  int region_id = -1;    ///< L1 region id of the target room/door; -1 for go*
  Rect target_rect;      ///< the target's cells: a room's interior or a door's rectangle
  int target_cell = -1;  ///< go* only
  int direction = 0;     ///< go* only
};

struct ResolvedGoal {
  Level level = Level::kL0;
  std::vector<ResolvedAtom> atoms;
};

/// Resolves names against the map. Throws std::invalid_argument for unknown or lifted names,
/// a door where a room is needed, go* without a target cell, or an empty goal.
ResolvedGoal resolve_goal(const DomainData& data, const Goal& goal);

/// The goal on an L0 state (any goal level).
bool holds_on_grid(const Geometry& geometry, const ResolvedGoal& goal, const GridState& state);
/// The goal on an L1 state (region ids) or L2 state (room indices); goal level >= that level.
bool holds_on_abstract(const ResolvedGoal& goal, const AbstractState& state);

/// A lower bound on the primitive steps to reach the goal (spec §5, max over atoms).
int steps_lower_bound(const Geometry& geometry, const ResolvedGoal& goal, const GridState& state);

}  // namespace strata::cleanup
