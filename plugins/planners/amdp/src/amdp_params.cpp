#include "strata_amdp/amdp_params.hpp"

#include <algorithm>

namespace strata::amdp {
namespace {

// The agent and 2 blocks in 36 rooms have 36^3 = 46,656 L2 states, searched jointly in tens of
// milliseconds; 3 blocks in 36 rooms have 1.7 M, where one object at a time needs 36^2 each.
constexpr double kDefaultMaxJointStates = 100'000;

}  // namespace

std::string level_suffix(const int level) {
  return "_l" + std::to_string(level);
}

ParameterSchema AmdpParams::schema() {
  ParameterSchema schema = {
      ParameterSpec::text("heuristic",
                          "manhattan: the L0 Manhattan-distance upper bound (the paper's AMDP); "
                          "none: upper bound 1 (the paper's NH)",
                          "manhattan", {"manhattan", "none"}),
      ParameterSpec::text("subtask_planner",
                          "planner plugin whose MdpSolver solves each subtask, created with its "
                          "defaults; every solve is told the heuristic, max_diff, seed and the "
                          "level's limits",
                          "brtdp"),
      ParameterSpec::real("max_diff",
                          "bound gap at which a subtask solve stops (paper 0.01; 1e-4 keeps "
                          "deterministic subtask plans optimal, see brtdp's max_diff)",
                          1e-4, 0.0, 1.0),
      ParameterSpec::integer("seed", "seed of the subtask solver's outcome sampler", 1, 0.0,
                             9.2e18),
      ParameterSpec::text("subtask_termination",
                          "left_state: a subtask also ends (failing, value 0) where the world "
                          "leaves the abstract state its action was taken in (Gopalan et al.'s "
                          "AMDP); goal: a subtask ends only at its goal and may wander the whole "
                          "level below",
                          "left_state", {"left_state", "goal"}),
      ParameterSpec::integer("max_steps",
                             "primitive steps of a plan at most; 0: the paper's 255, or twice the "
                             "map's cell count on larger maps",
                             0, 0.0, 1e7),
      ParameterSpec::integer("max_abstract_actions",
                             "abstract actions one subtask may take before planning gives up; 0: "
                             "64, or twice the map's rooms and doors on larger maps",
                             0, 0.0, 1e6),
      ParameterSpec::text("abstract_solver",
                          "exact: L1 and L2 (deterministic, few states) are solved exactly by "
                          "breadth-first search, whose cost grows with the states the plan "
                          "needs; subtask_planner: by the subtask planner on the max_*_l1/_l2 "
                          "budgets (the paper's AMDP)",
                          "exact", {"exact", "subtask_planner"}),
      ParameterSpec::integer("max_abstract_states",
                             "states one exact L1/L2 search may expand before it gives up",
                             2'000'000, 1.0, 1e9),
      ParameterSpec::integer("max_joint_states",
                             "a command naming several objects (a conjunction) is first searched "
                             "jointly at its level with at most this many states; beyond, it is "
                             "planned one object at a time (the blocks in the goal's order, then "
                             "the agent), each with only that object in the abstract state; 0: "
                             "always jointly (exact abstract_solver only)",
                             kDefaultMaxJointStates, 0.0, 1e9),
      ParameterSpec::text("abstract_ties",
                          "both: a goal naming a block is planned twice, equally short abstract "
                          "paths chosen by the lowest and by the highest action index, and the "
                          "shorter primitive plan kept (a block's turns and its line with the "
                          "doors cost steps the abstraction does not see); first: once, lowest "
                          "index (the paper's AMDP); exact abstract_solver only",
                          "both", {"both", "first"}),
  };
  // The paper's settings: rollout depths L0 100, L1 200, L2 50; at most 2000 rollouts at L1;
  // 80k Bellman backups split 30/65/5 % over L0/L1/L2 (24k/52k/4k). A budget only matters when
  // a solve has not converged, and then it makes the plan suboptimal or impossible: 24k is too
  // few for an L0 command planned flat without the heuristic (NH), so L0 defaults to BASE's
  // 10.24M; subtasks converge long before either.
  const int depths[kNumLevels] = {100, 200, 50};
  const std::int64_t rollouts[kNumLevels] = {10'000'000, 2000, 10'000'000};
  const std::int64_t budgets[kNumLevels] = {10'240'000, 52'000, 4'000};
  for (int level = 0; level < kNumLevels; ++level) {
    const std::string name = to_string(static_cast<Level>(level));
    schema.push_back(ParameterSpec::integer("max_depth" + level_suffix(level),
                                            name + " rollout depth", depths[level], 1.0, 1e6));
    schema.push_back(ParameterSpec::integer("max_rollouts" + level_suffix(level),
                                            name + " rollouts per subtask solve", rollouts[level],
                                            1.0, 1e12));
    schema.push_back(ParameterSpec::integer("max_bellman_updates" + level_suffix(level),
                                            name + " Bellman backups per subtask solve",
                                            budgets[level], 1.0, 1e12));
  }
  return schema;
}

AmdpParams AmdpParams::read(const ParameterValues& values) {
  AmdpParams params;
  params.heuristic =
      values.get_string("heuristic") == "manhattan" ? Heuristic::kManhattan : Heuristic::kNone;
  params.subtask_planner = values.get_string("subtask_planner");
  params.max_diff = values.get_double("max_diff");
  params.seed = static_cast<std::uint64_t>(values.get_int("seed"));
  params.end_subtasks_outside = values.get_string("subtask_termination") == "left_state";
  params.max_steps = static_cast<int>(values.get_int("max_steps"));
  params.max_abstract_actions = static_cast<int>(values.get_int("max_abstract_actions"));
  params.exact_abstract_levels = values.get_string("abstract_solver") == "exact";
  params.max_abstract_states = values.get_int("max_abstract_states");
  params.max_joint_states = values.get_int("max_joint_states");
  params.both_tie_breaks = values.get_string("abstract_ties") == "both";
  for (int level = 0; level < kNumLevels; ++level) {
    SolveLimits& limits = params.level_limits[level];
    limits.max_depth = static_cast<int>(values.get_int("max_depth" + level_suffix(level)));
    limits.max_rollouts = static_cast<int>(values.get_int("max_rollouts" + level_suffix(level)));
    limits.max_bellman_updates = values.get_int("max_bellman_updates" + level_suffix(level));
  }
  return params;
}

int AmdpParams::step_limit(const WorldMap& map) const {
  if (max_steps > 0) return max_steps;
  return std::max(255, 2 * map.width * map.height);
}

int AmdpParams::abstract_action_limit(const WorldMap& map) const {
  if (max_abstract_actions > 0) return max_abstract_actions;
  return std::max(64, 2 * static_cast<int>(map.rooms.size() + map.doors.size()));
}

SolveLimits AmdpParams::solve_limits(Level level) const {
  SolveLimits limits = level_limits[static_cast<int>(level)];
  limits.heuristic = heuristic;
  limits.max_diff = max_diff;
  limits.seed = seed;
  return limits;
}

}  // namespace strata::amdp
