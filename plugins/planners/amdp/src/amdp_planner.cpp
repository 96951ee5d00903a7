#include "strata_amdp/amdp_planner.hpp"

#include <chrono>
#include <exception>
#include <memory>
#include <stdexcept>

#include "strata/stopwatch.hpp"

namespace strata::amdp {

namespace {

std::string level_suffix(int level) {
  return "_l" + std::to_string(level);
}

}  // namespace

ParameterSchema AmdpPlanner::parameter_schema() {
  ParameterSchema schema = {
      {"heuristic",
       ParameterType::kString,
       "manhattan: the L0 Manhattan-distance upper bound (the paper's AMDP); none: upper bound 1 "
       "(the paper's NH)",
       std::string("manhattan"),
       std::nullopt,
       std::nullopt,
       {"manhattan", "none"}},
      {"subtask_planner",
       ParameterType::kString,
       "planner plugin whose MdpSolver solves each subtask (it gets heuristic, max_diff and seed "
       "when it is brtdp, its defaults otherwise)",
       std::string("brtdp"),
       std::nullopt,
       std::nullopt,
       {}},
      {"max_diff",
       ParameterType::kDouble,
       "bound gap at which a subtask solve stops (paper 0.01; 1e-4 keeps deterministic subtask "
       "plans optimal, see brtdp's max_diff)",
       1e-4,
       0.0,
       1.0,
       {}},
      {"seed",
       ParameterType::kInt,
       "seed of the subtask solver's outcome sampler",
       std::int64_t{1},
       0.0,
       9.2e18,
       {}},
      {"subtask_termination",
       ParameterType::kString,
       "left_state: a subtask also ends (failing, value 0) where the world leaves the abstract "
       "state its action was taken in (Gopalan et al.'s AMDP); goal: a subtask ends only at its "
       "goal and may wander the whole level below",
       std::string("left_state"),
       std::nullopt,
       std::nullopt,
       {"left_state", "goal"}},
      {"max_steps",
       ParameterType::kInt,
       "primitive steps of a plan at most (the paper: 255)",
       std::int64_t{255},
       1.0,
       1e6,
       {}},
      {"max_abstract_actions",
       ParameterType::kInt,
       "abstract actions one subtask may take before planning gives up",
       std::int64_t{64},
       1.0,
       1e6,
       {}},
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
    schema.push_back({"max_depth" + level_suffix(level),
                      ParameterType::kInt,
                      name + " rollout depth",
                      std::int64_t{depths[level]},
                      1.0,
                      1e6,
                      {}});
    schema.push_back({"max_rollouts" + level_suffix(level),
                      ParameterType::kInt,
                      name + " rollouts per subtask solve",
                      std::int64_t{rollouts[level]},
                      1.0,
                      1e12,
                      {}});
    schema.push_back({"max_bellman_updates" + level_suffix(level),
                      ParameterType::kInt,
                      name + " Bellman backups per subtask solve",
                      std::int64_t{budgets[level]},
                      1.0,
                      1e12,
                      {}});
  }
  return schema;
}

void AmdpPlanner::configure(const PluginContext& context, const ParameterValues& parameters) {
  heuristic_ =
      parameters.get_string("heuristic") == "manhattan" ? Heuristic::kManhattan : Heuristic::kNone;
  end_subtasks_outside_ = parameters.get_string("subtask_termination") == "left_state";
  max_steps_ = static_cast<int>(parameters.get_int("max_steps"));
  max_abstract_actions_ = static_cast<int>(parameters.get_int("max_abstract_actions"));
  for (int level = 0; level < kNumLevels; ++level) {
    SolveLimits& limits = limits_.solve[level];
    limits.max_depth = static_cast<int>(parameters.get_int("max_depth" + level_suffix(level)));
    limits.max_rollouts =
        static_cast<int>(parameters.get_int("max_rollouts" + level_suffix(level)));
    limits.max_bellman_updates = parameters.get_int("max_bellman_updates" + level_suffix(level));
  }
  const std::string& subtask_planner = parameters.get_string("subtask_planner");
  if (!context.make_planner) {
    throw std::invalid_argument(
        "amdp: the plugin context cannot create planners, so the "
        "subtask planner '" +
        subtask_planner + "' cannot be made");
  }
  std::map<std::string, ParameterValue> subtask_parameters;
  if (subtask_planner == "brtdp") {
    subtask_parameters["heuristic"] =
        std::string(heuristic_ == Heuristic::kManhattan ? "manhattan" : "none");
    subtask_parameters["max_diff"] = parameters.get_double("max_diff");
    subtask_parameters["seed"] = parameters.get_int("seed");
  }
  subtask_planner_ = context.make_planner(subtask_planner, subtask_parameters);
  solver_ = subtask_planner_ ? subtask_planner_->mdp_solver() : nullptr;
  if (solver_ == nullptr) {
    throw std::invalid_argument("amdp: subtask_planner '" + subtask_planner +
                                "' is not a flat MDP solver (its mdp_solver() is null)");
  }
}

// One plan() call: the simulated world state and the plan being built.
class AmdpPlanner::Run {
 public:
  Run(const AmdpPlanner& planner, const PlanningProblem& problem)
      : planner_(planner),
        problem_(problem),
        hierarchy_(*problem.hierarchy),
        state_(problem.start) {}

  // Reaches `goal` (evaluated at goal.level) by planning at `level`; false = failure set.
  // Each goal test resolves the goal's names, so every state is tested once.
  bool achieve(Level level, const Goal& goal, int depth) {
    if (level == Level::kL0) {
      // A subtask's goal is its action's effect, which never holds yet; the L0 run checks it.
      return (depth == 0 && hierarchy_.holds(goal, state_)) || achieve_with_primitives(goal, depth);
    }
    if (hierarchy_.holds(goal, state_)) return true;

    std::unique_ptr<LevelMdp> mdp;
    std::unique_ptr<MdpPolicy> policy;
    for (int taken = 0;; ++taken) {
      if (taken >= planner_.max_abstract_actions_) {
        return fail(FailureKind::kNoPlanInBudget, "planning " + to_string(goal) + " at " +
                                                      to_string(level) + ": no progress after " +
                                                      std::to_string(taken) +
                                                      " abstract actions (max_abstract_actions)");
      }
      StateKey key = mdp ? mdp->key_of(state_) : 0;
      // Plan (again) when the true state left the part of the abstract MDP already solved.
      if (!mdp || policy->lower(key) <= 0.0) {
        if (!solve(level, goal, depth, &mdp, &policy)) return false;
        key = mdp->initial_state();
        if (mdp->is_terminal(key)) {
          // The abstraction says the goal holds but the world does not: L2 counts an object on
          // a door cell as in the room it faces. One level down doors are regions of their own.
          return achieve(static_cast<Level>(static_cast<int>(level) - 1), goal, depth);
        }
        if (policy->lower(key) <= 0.0) {
          return fail_without_path(level, goal, *mdp, *policy, key);
        }
      }
      const int action = policy->action(key);
      if (action < 0) {
        return fail(FailureKind::kGoalUnreachable,
                    "no applicable " + to_string(level) + " action in " + mdp->state_name(key));
      }
      const Goal subgoal = hierarchy_.subtask_goal(*mdp, key, action);
      plan_.trace.push_back(std::string(2 * depth, ' ') + to_string(level) + " " +
                            mdp->action_name(action));
      if (!achieve(static_cast<Level>(static_cast<int>(level) - 1), subgoal, depth + 1)) {
        return false;
      }
      if (hierarchy_.holds(goal, state_)) return true;
      if (mdp->key_of(state_) == key) {
        return fail(FailureKind::kInternal, to_string(level) + " " + mdp->action_name(action) +
                                                " left the abstract state " + mdp->state_name(key) +
                                                " unchanged");
      }
    }
  }

  Plan finish(std::chrono::steady_clock::time_point started) {
    plan_.solved = !plan_.failure;
    plan_.stats.plan_ms = milliseconds_since(started);
    return std::move(plan_);
  }

  bool fail(FailureKind kind, const std::string& why) {
    if (!plan_.failure) plan_.failure = Failure{kind, "amdp: " + why};
    return false;
  }

 private:
  // Solves `goal` at `level`; depth 0 is the command itself, deeper ones are subtasks.
  bool solve(Level level, const Goal& goal, int depth, std::unique_ptr<LevelMdp>* mdp,
             std::unique_ptr<MdpPolicy>* policy) {
    if (problem_.cancelled && problem_.cancelled())
      return fail(FailureKind::kPreempted, "cancelled");
    std::unique_ptr<LevelMdp> fresh_mdp =
        depth > 0 && planner_.end_subtasks_outside_
            ? hierarchy_.make_subtask_mdp(level, goal, state_, planner_.heuristic_)
            : hierarchy_.make_mdp(level, goal, state_, planner_.heuristic_);
    std::unique_ptr<MdpPolicy> fresh_policy =
        planner_.solver_->solve(*fresh_mdp, planner_.limits_.solve[static_cast<int>(level)]);
    plan_.stats.bellman_updates += fresh_policy->bellman_updates();
    plan_.stats.rollouts += fresh_policy->rollouts();
    ++plan_.stats.subtasks;
    // The old policy may point at the old MDP: replace the policy first.
    *policy = std::move(fresh_policy);
    *mdp = std::move(fresh_mdp);
    return true;
  }

  bool achieve_with_primitives(const Goal& goal, int depth) {
    std::unique_ptr<LevelMdp> mdp;
    std::unique_ptr<MdpPolicy> policy;
    if (!solve(Level::kL0, goal, depth, &mdp, &policy)) return false;
    StateKey key = mdp->initial_state();
    const std::size_t first_step = plan_.steps.size();
    while (!mdp->is_terminal(key)) {
      if (static_cast<int>(plan_.steps.size()) >= planner_.max_steps_) {
        return fail(FailureKind::kNoPlanInBudget,
                    "step limit " + std::to_string(planner_.max_steps_) +
                        " (max_steps) reached in L0 subtask " + to_string(goal));
      }
      if (policy->lower(key) <= 0.0) {
        return fail_without_path(Level::kL0, goal, *mdp, *policy, key);
      }
      const int action = policy->action(key);
      if (action < 0) {
        return fail(FailureKind::kGoalUnreachable,
                    "no applicable L0 action in " + mdp->state_name(key));
      }
      const PrimitiveAction primitive = mdp->primitive_of(action);
      // Copy-assigning from the stored step reuses state_'s block storage: one allocation a step.
      plan_.steps.push_back(PlanStep{primitive, hierarchy_.step(state_, primitive)});
      state_ = plan_.steps.back().expected;
      key = mdp->key_of(state_);
    }
    if (!hierarchy_.holds(goal, state_)) {
      return fail(FailureKind::kGoalUnreachable, "L0 subtask " + to_string(goal) +
                                                     " cannot be done without leaving its "
                                                     "abstract state; it ended at " +
                                                     mdp->state_name(key));
    }
    plan_.trace.push_back(std::string(2 * depth, ' ') + "L0 " + label_of(goal) + ": " +
                          std::to_string(plan_.steps.size() - first_step) + " primitives");
    return true;
  }

  // The solve left `key` without a known path: out of budget, or proven unreachable.
  bool fail_without_path(Level level, const Goal& goal, const LevelMdp& mdp,
                         const MdpPolicy& policy, StateKey key) {
    const std::int64_t limit = planner_.limits_.solve[static_cast<int>(level)].max_bellman_updates;
    const std::string used = std::to_string(policy.bellman_updates()) +
                             (limit > 0 ? " of " + std::to_string(limit) : std::string()) +
                             " backups";
    if (policy.stopped_on_limit()) {
      return fail(FailureKind::kNoPlanInBudget,
                  to_string(level) + " solve for " + to_string(goal) +
                      " ran out of budget before finding a path from " + mdp.state_name(key) +
                      " (" + used + ", max_bellman_updates" + level_suffix(static_cast<int>(level)) + ")");
    }
    return fail(FailureKind::kGoalUnreachable, to_string(goal) + " is unreachable at " +
                                                   to_string(level) + " from " +
                                                   mdp.state_name(key) + " (" + used + ")");
  }

  const AmdpPlanner& planner_;
  const PlanningProblem& problem_;
  const TaskHierarchy& hierarchy_;
  WorldState state_;
  Plan plan_;
};

Plan AmdpPlanner::plan(const PlanningProblem& problem) {
  const auto started = std::chrono::steady_clock::now();
  if (problem.hierarchy == nullptr || solver_ == nullptr) {
    Plan plan;
    plan.failure = problem.hierarchy == nullptr
                       ? Failure{FailureKind::kBadInput, "amdp: no task hierarchy"}
                       : Failure{FailureKind::kInternal, "amdp: plan() before configure()"};
    return plan;
  }
  Run run(*this, problem);
  try {
    run.achieve(problem.goal.level, problem.goal, 0);
  } catch (const std::invalid_argument& error) {
    run.fail(FailureKind::kBadInput, error.what());
  } catch (const std::exception& error) {
    run.fail(FailureKind::kInternal, error.what());
  }
  return run.finish(started);
}

}  // namespace strata::amdp

STRATA_PLUGIN(strata::amdp::AmdpPlanner, kPlanner, "amdp", "1.0.0",
              "top-down AMDP through the task hierarchy; subtasks solved by a flat planner "
              "(BRTDP by default) with or without the L0 Manhattan heuristic (AMDP / NH)")
