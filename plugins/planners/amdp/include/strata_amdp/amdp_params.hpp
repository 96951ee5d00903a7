#pragma once
// The amdp plugin's parameters: declared once, read once into a typed struct.

#include <array>
#include <cstdint>
#include <string>

#include "strata/parameters.hpp"
#include "strata/planner.hpp"
#include "strata/world.hpp"

namespace strata::amdp {

/// "_l<level>": the suffix of the per-level budget keys (max_depth_l1, max_rollouts_l2, ...).
std::string level_suffix(int level);

struct AmdpParams {
  Heuristic heuristic = Heuristic::kManhattan;
  /// The planner plugin whose MdpSolver solves the subtasks (created with its defaults).
  std::string subtask_planner = "brtdp";
  double max_diff = 1e-4;
  std::uint64_t seed = 1;
  /// A subtask also ends where the world leaves the abstract state its action was taken in.
  bool end_subtasks_outside = true;
  /// Primitive steps of a plan at most; 0 = scaled to the map (see step_limit).
  int max_steps = 0;
  /// Abstract actions one subtask may take; 0 = scaled to the map (see abstract_action_limit).
  int max_abstract_actions = 0;
  /// Solve the (deterministic) L1 and L2 levels exactly by search instead of by the subtask
  /// solver's budgets; falls back to the subtask solver on a level that is not deterministic.
  bool exact_abstract_levels = true;
  std::int64_t max_abstract_states = 2'000'000;
  /// A command naming several objects is first solved jointly at its level with at most this
  /// many exact-search states; beyond, it is planned one object at a time. 0 = always jointly.
  std::int64_t max_joint_states = 0;
  /// Block goals are planned twice, equal abstract paths broken by the lowest and by the
  /// highest action index, and the shorter plan kept (exact abstract levels only).
  bool both_tie_breaks = true;
  /// Per-level limits of a subtask solve, index = level.
  std::array<SolveLimits, kNumLevels> level_limits{};

  static ParameterSchema schema();
  static AmdpParams read(const ParameterValues& values);

  /// max_steps, or when 0: the paper's 255, or twice the map's cells on larger maps.
  int step_limit(const WorldMap& map) const;
  /// max_abstract_actions, or when 0: 64, or twice the map's rooms and doors on larger maps.
  int abstract_action_limit(const WorldMap& map) const;

  /// What one solve at `level` gets: its limits, and the heuristic, max_diff and seed.
  SolveLimits solve_limits(Level level) const;
};

}  // namespace strata::amdp
