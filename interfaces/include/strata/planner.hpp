#pragma once
/// @file
/// Planner plugins: plan a grounded goal through a task hierarchy.

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "strata/export.hpp"
#include "strata/failure.hpp"
#include "strata/goal.hpp"
#include "strata/hierarchy.hpp"
#include "strata/mdp.hpp"
#include "strata/plugin.hpp"

namespace strata {

/// A grounded goal to reach from a start state.
struct PlanningProblem {
  const TaskHierarchy* hierarchy = nullptr;
  Goal goal;  ///< grounded (room ids), at its level
  WorldState start;
  std::function<bool()> cancelled;  ///< optional; polled, a true result stops planning
  bool with_trace = false;          ///< fill Plan::trace (strings built during planning)
};

struct PlanStep {
  PrimitiveAction action = PrimitiveAction::kNorth;
  WorldState expected;  ///< the state the model predicts after the action
};

struct PlanStats {
  double plan_ms = 0.0;
  std::int64_t bellman_updates = 0;
  std::int64_t rollouts = 0;
  int subtasks = 0;  ///< AMDP: subtask MDPs solved
};

/// A primitive plan from the start state, and what happened while making it.
struct Plan {
  bool solved = false;
  /// Why not, when !solved: kGoalUnreachable when the planner proved no plan exists,
  /// kNoPlanInBudget when it stopped first (detail gives the budget used and its limit).
  Failure failure;
  std::vector<PlanStep> steps;
  std::vector<std::string> trace;  ///< human-readable trace, when the problem asked for it
  PlanStats stats;
};

/// Limits and settings for one flat solve, so a hierarchical planner tells its subtask solver
/// what each solve needs without knowing the solver's parameter names. 0 / nullopt means the
/// solver's configured value; a solver ignores settings it has no use for.
struct SolveLimits {
  std::int64_t max_bellman_updates = 0;
  int max_depth = 0;
  int max_rollouts = 0;
  std::optional<Heuristic> heuristic;  ///< initialise upper bounds with Mdp::upper_bound or not
  std::optional<double> max_diff;      ///< the bound gap at which a solve stops
  std::optional<std::uint64_t> seed;   ///< seed of the solver's outcome sampler
};

/// A solved MDP: greedy action choice and the bounds at any state it saw.
class STRATA_EXPORT MdpPolicy {
 public:
  virtual ~MdpPolicy();
  /// The greedy action in `state`, or -1 when the state has no applicable action.
  virtual int action(StateKey state) const = 0;
  virtual double lower(StateKey state) const = 0;
  virtual double upper(StateKey state) const = 0;
  virtual std::int64_t bellman_updates() const = 0;
  virtual std::int64_t rollouts() const = 0;
  /// True when the solve stopped on a limit (backups, rollouts) before its bounds converged,
  /// so a state without a known path may still have one.
  virtual bool stopped_on_limit() const { return false; }
};

/// A flat planner that solves any Mdp (BRTDP does).
class STRATA_EXPORT MdpSolver {
 public:
  virtual ~MdpSolver();
  virtual std::unique_ptr<MdpPolicy> solve(const Mdp& mdp, const SolveLimits& limits) = 0;
};

class STRATA_EXPORT Planner : public Plugin {
 public:
  ~Planner() override;
  /// Plans the whole task from the start state. Never throws for an unsolvable goal: returns
  /// a Plan with solved == false and the reason.
  virtual Plan plan(const PlanningProblem& problem) = 0;
  /// The flat-solver face of this planner, or nullptr if it has none.
  virtual MdpSolver* mdp_solver();
};

}  // namespace strata
