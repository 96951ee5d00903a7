#include "strata_amdp/amdp_planner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <memory>
#include <stdexcept>
#include <unordered_set>

#include "strata/stopwatch.hpp"
#include "strata_amdp/exact_solver.hpp"

namespace strata::amdp {

ParameterSchema AmdpPlanner::parameter_schema() {
  return AmdpParams::schema();
}

void AmdpPlanner::configure(const PluginContext& context, const ParameterValues& parameters) {
  params_ = AmdpParams::read(parameters);
  if (!context.make_planner) {
    throw std::invalid_argument(
        "amdp: the plugin context cannot create planners, so the "
        "subtask planner '" +
        params_.subtask_planner + "' cannot be made");
  }
  // The subtask planner keeps its own defaults; what each solve needs goes in its SolveLimits.
  subtask_planner_ = context.make_planner(params_.subtask_planner, {});
  solver_ = subtask_planner_ ? subtask_planner_->mdp_solver() : nullptr;
  if (solver_ == nullptr) {
    throw std::invalid_argument("amdp: subtask_planner '" + params_.subtask_planner +
                                "' is not a flat MDP solver (its mdp_solver() is null)");
  }
}

// One plan() call: the simulated world state and the plan being built.
class AmdpPlanner::Run {
 public:
  Run(const AmdpPlanner& planner, const PlanningProblem& problem, const RunOptions& options)
      : planner_(planner),
        options_(options),
        problem_(problem),
        hierarchy_(*problem.hierarchy),
        state_(problem.start),
        max_steps_(options.max_steps > 0 ? options.max_steps
                                         : planner.params_.step_limit(hierarchy_.map())),
        max_abstract_actions_(planner.params_.abstract_action_limit(hierarchy_.map())) {}

  // Reaches `goal` (evaluated at goal.level) by planning at `level`; false = failure set.
  // Each goal test resolves the goal's names, so every state is tested once.
  bool achieve(Level level, const Goal& goal, int depth) {
    if (level == Level::kL0) {
      // A subtask's goal is its action's effect, which never holds yet; the L0 run checks it.
      return (depth == 0 && hierarchy_.holds(goal, state_)) || achieve_with_primitives(goal, depth);
    }
    if (hierarchy_.holds(goal, state_)) return true;

    // A command about several objects is searched jointly only up to max_joint_states.
    const std::int64_t joint_limit = planner_.params_.max_joint_states;
    const bool may_split = depth == 0 && joint_limit > 0 &&
                           planner_.params_.exact_abstract_levels && objects_of(goal).size() > 1;
    std::unique_ptr<LevelMdp> mdp;
    std::unique_ptr<MdpPolicy> policy;
    std::unordered_set<StateKey> visited;  // abstract states acted in since the last solve
    for (int taken = 0;; ++taken) {
      if (taken >= max_abstract_actions_) {
        return fail(FailureKind::kNoPlanInBudget, "planning " + to_string(goal) + " at " +
                                                      to_string(level) + ": no progress after " +
                                                      std::to_string(taken) +
                                                      " abstract actions (max_abstract_actions)");
      }
      StateKey key = mdp ? mdp->key_of(state_) : 0;
      // Plan (again) when the true state left the part of the abstract MDP already solved.
      if (!mdp && may_split && options_.skip_joint_search) {
        return achieve_object_by_object(level, goal);
      }
      if (!mdp || policy->lower(key) <= 0.0) {
        const std::int64_t limit = may_split ? joint_limit : planner_.params_.max_abstract_states;
        if (!solve(level, goal, depth, &mdp, &policy, true, limit)) return false;
        visited.clear();
        key = mdp->initial_state();
        if (mdp->is_terminal(key)) {
          // The abstraction says the goal holds but the world does not: L2 counts an object on
          // a door cell as in the room it faces. One level down doors are regions of their own.
          return achieve(static_cast<Level>(static_cast<int>(level) - 1), goal, depth);
        }
        if (policy->lower(key) <= 0.0) {
          if (may_split && policy->stopped_on_limit()) {
            facts_.joint_search_ran_out = true;
            return achieve_object_by_object(level, goal);
          }
          return fail_without_path(level, goal, *mdp, *policy, key);
        }
      }
      const int action = policy->action(key);
      const auto* exact = dynamic_cast<const ExactPolicy*>(policy.get());
      if (depth == 0 && exact != nullptr && exact->last_choice_was_a_tie()) facts_.met_a_tie = true;
      if (action < 0) {
        return fail(FailureKind::kGoalUnreachable,
                    "no applicable " + to_string(level) + " action in " + mdp->state_name(key));
      }
      const Goal subgoal = hierarchy_.subtask_goal(*mdp, key, action);
      note(depth, [&] { return to_string(level) + " " + mdp->action_name(action); });
      if (!achieve(static_cast<Level>(static_cast<int>(level) - 1), subgoal, depth + 1)) {
        return false;
      }
      if (hierarchy_.holds(goal, state_)) return true;
      const StateKey reached = mdp->key_of(state_);
      if (reached == key) {
        return fail(FailureKind::kInternal, to_string(level) + " " + mdp->action_name(action) +
                                                " left the abstract state " + mdp->state_name(key) +
                                                " unchanged");
      }
      visited.insert(key);
      if (visited.count(reached) > 0) {
        // Back where this level already acted: its model hides what goes wrong on the grid
        // (e.g. a block pushed into a room stops the next one in the door). The rest is
        // planned on the grid, over the whole level.
        note(depth, [&] {
          return to_string(level) + " back in " + mdp->state_name(reached) +
                 ": the rest planned at L0 over the level";
        });
        return achieve_with_primitives(goal, depth, false);
      }
    }
  }

  // The objects a goal's atoms are about, in the order they are named; the agent last.
  static std::vector<std::string> objects_of(const Goal& goal) {
    std::vector<std::string> objects;
    std::string agent;
    for (const GoalAtom& atom : goal.atoms) {
      const bool about_agent = atom.predicate == Predicate::kAgentInRoom ||
                               atom.predicate == Predicate::kAgentInRegion ||
                               atom.predicate == Predicate::kGoDirection;
      if (about_agent) {
        agent = atom.object.empty() ? "agent" : atom.object;
      } else if (std::find(objects.begin(), objects.end(), atom.object) == objects.end()) {
        objects.push_back(atom.object);
      }
    }
    if (!agent.empty()) objects.push_back(agent);
    return objects;
  }

  // A conjunction too large to search jointly: each object's atoms are planned top-down on
  // their own (so the abstract states hold that object and the agent only), the blocks in the
  // goal's order and the agent last. When a later object's plan undid an earlier one (e.g. the
  // agent, entering a room, pulled the last block back into the door), the rest is planned on
  // the grid, over the whole level, from where the objects now are.
  bool achieve_object_by_object(Level level, const Goal& goal) {
    for (const std::string& object : objects_of(goal)) {
      Goal part{goal.level, {}};
      for (const GoalAtom& atom : goal.atoms) {
        if (objects_of(Goal{goal.level, {atom}}).front() == object) part.atoms.push_back(atom);
      }
      if (hierarchy_.holds(part, state_)) continue;
      note(0, [&] { return to_string(level) + " one object at a time: " + label_of(part); });
      if (!achieve(level, part, 0)) return false;
    }
    if (hierarchy_.holds(goal, state_)) return true;
    note(0, [&] { return to_string(level) + " one object undid another: the rest planned at L0"; });
    return achieve_with_primitives(goal, 0, false);
  }

  // A trace line, built only when the caller wants the trace.
  template <typename MakeLine>
  void note(int depth, const MakeLine& make_line) {
    if (!problem_.with_trace) return;
    plan_.trace.push_back(std::string(2 * depth, ' ') + make_line());
  }

  Plan finish(std::chrono::steady_clock::time_point started) {
    plan_.solved = !plan_.failure;
    plan_.stats.plan_ms = milliseconds_since(started);
    return std::move(plan_);
  }

  const RunFacts& facts() const { return facts_; }

  bool fail(FailureKind kind, const std::string& why) {
    if (!plan_.failure) plan_.failure = Failure{kind, "amdp: " + why};
    return false;
  }

 private:
  // Solves `goal` at `level`; depth 0 is the command itself, deeper ones are subtasks.
  // `max_states` bounds an exact abstract search (0: max_abstract_states).
  bool solve(Level level, const Goal& goal, int depth, std::unique_ptr<LevelMdp>* mdp,
             std::unique_ptr<MdpPolicy>* policy, bool bounded = true, std::int64_t max_states = 0) {
    if (problem_.cancelled && problem_.cancelled())
      return fail(FailureKind::kPreempted, "cancelled");
    const std::int64_t left = options_.max_updates - plan_.stats.bellman_updates;
    if (options_.max_updates > 0 && left <= 0) {
      return fail(FailureKind::kNoPlanInBudget,
                  "used the " + std::to_string(options_.max_updates) + " updates this run had");
    }
    std::unique_ptr<LevelMdp> fresh_mdp =
        bounded && depth > 0 && planner_.params_.end_subtasks_outside
            ? hierarchy_.make_subtask_mdp(level, goal, state_, planner_.params_.heuristic)
            : hierarchy_.make_mdp(level, goal, state_, planner_.params_.heuristic);
    std::unique_ptr<MdpPolicy> fresh_policy;
    if (level != Level::kL0 && planner_.params_.exact_abstract_levels) {
      std::int64_t states = max_states > 0 ? max_states : planner_.params_.max_abstract_states;
      if (options_.max_updates > 0) states = std::min(states, left);
      fresh_policy = solve_deterministic_exactly(*fresh_mdp, states, options_.last_among_equals);
    }
    if (!fresh_policy) {
      SolveLimits limits = planner_.params_.solve_limits(level);
      if (options_.max_updates > 0) {
        limits.max_bellman_updates = std::min(limits.max_bellman_updates, left);
      }
      fresh_policy = planner_.solver_->solve(*fresh_mdp, limits);
    }
    plan_.stats.bellman_updates += fresh_policy->bellman_updates();
    plan_.stats.rollouts += fresh_policy->rollouts();
    ++plan_.stats.subtasks;
    // The old policy may point at the old MDP: replace the policy first.
    *policy = std::move(fresh_policy);
    *mdp = std::move(fresh_mdp);
    return true;
  }

  // `bounded`: the subtask ends where it leaves its abstract state (when so configured). A
  // bounded subtask that cannot even start (another block stands in its way beyond the door)
  // is tried once more unbounded, free to clear the way through the rest of the level.
  bool achieve_with_primitives(const Goal& goal, int depth, bool bounded = true) {
    std::unique_ptr<LevelMdp> mdp;
    std::unique_ptr<MdpPolicy> policy;
    if (!solve(Level::kL0, goal, depth, &mdp, &policy, bounded)) return false;
    StateKey key = mdp->initial_state();
    const std::size_t first_step = plan_.steps.size();
    while (!mdp->is_terminal(key)) {
      if (static_cast<int>(plan_.steps.size()) >= max_steps_) {
        return fail(FailureKind::kNoPlanInBudget, "step limit " + std::to_string(max_steps_) +
                                                      " (max_steps) reached in L0 subtask " +
                                                      to_string(goal));
      }
      if (policy->lower(key) <= 0.0) {
        const bool may_retry = bounded && depth > 0 && planner_.params_.end_subtasks_outside &&
                               plan_.steps.size() == first_step;
        if (may_retry && !policy->stopped_on_limit()) {
          note(depth, [&] {
            return "L0 " + label_of(goal) +
                   ": blocked inside its abstract state, planned over "
                   "the level";
          });
          return achieve_with_primitives(goal, depth, false);
        }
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
    note(depth, [&] {
      return "L0 " + label_of(goal) + ": " + std::to_string(plan_.steps.size() - first_step) +
             " primitives";
    });
    return true;
  }

  // The solve left `key` without a known path: out of budget, or proven unreachable.
  bool fail_without_path(Level level, const Goal& goal, const LevelMdp& mdp,
                         const MdpPolicy& policy, StateKey key) {
    const bool exact = dynamic_cast<const ExactPolicy*>(&policy) != nullptr;
    const std::int64_t limit =
        exact ? planner_.params_.max_abstract_states
              : planner_.params_.level_limits[static_cast<int>(level)].max_bellman_updates;
    const std::string used = std::to_string(policy.bellman_updates()) +
                             (limit > 0 ? " of " + std::to_string(limit) : std::string()) +
                             (exact ? " states searched" : " backups");
    if (policy.stopped_on_limit()) {
      const std::string budget_name =
          exact ? "max_abstract_states"
                : "max_bellman_updates" + level_suffix(static_cast<int>(level));
      return fail(FailureKind::kNoPlanInBudget,
                  to_string(level) + " solve for " + to_string(goal) +
                      " ran out of budget before finding a path from " + mdp.state_name(key) +
                      " (" + used + ", " + budget_name + ")");
    }
    return fail(FailureKind::kGoalUnreachable, to_string(goal) + " is unreachable at " +
                                                   to_string(level) + " from " +
                                                   mdp.state_name(key) + " (" + used + ")");
  }

  const AmdpPlanner& planner_;
  const RunOptions options_;
  const PlanningProblem& problem_;
  const TaskHierarchy& hierarchy_;
  WorldState state_;
  const int max_steps_;
  const int max_abstract_actions_;
  RunFacts facts_;
  Plan plan_;
};

Plan AmdpPlanner::plan_once(const PlanningProblem& problem, const RunOptions& options,
                            RunFacts* facts) const {
  const auto started = std::chrono::steady_clock::now();
  Run run(*this, problem, options);
  try {
    run.achieve(problem.goal.level, problem.goal, 0);
  } catch (const std::invalid_argument& error) {
    run.fail(FailureKind::kBadInput, error.what());
  } catch (const std::exception& error) {
    run.fail(FailureKind::kInternal, error.what());
  }
  if (facts != nullptr) *facts = run.facts();
  return run.finish(started);
}

namespace {

// The fewest steps any plan needs, from the L0 MDP's admissible upper bound on the value:
// V* = discount^(steps - 1) with the goal's reward 1 on arrival, so steps >= 1 + log(U) / log(d).
int steps_lower_bound(const TaskHierarchy& hierarchy, const Goal& goal, const WorldState& start,
                      Heuristic heuristic) {
  std::unique_ptr<LevelMdp> mdp;
  try {
    mdp = hierarchy.make_mdp(Level::kL0, goal, start, heuristic);
  } catch (const std::exception&) {
    return 0;  // no bound: the goal was planned above, so this does not happen on a valid one
  }
  const StateKey key = mdp->initial_state();
  if (mdp->is_terminal(key)) return 0;
  const double upper = mdp->upper_bound(key);
  if (upper >= 1.0 || upper <= 0.0) return 1;
  return 1 + static_cast<int>(std::ceil(std::log(upper) / std::log(mdp->discount()) - 1e-9));
}

bool names_a_block(const Goal& goal) {
  return std::any_of(goal.atoms.begin(), goal.atoms.end(), [](const GoalAtom& atom) {
    return atom.predicate == Predicate::kBlockInRoom || atom.predicate == Predicate::kBlockInRegion;
  });
}

}  // namespace

Plan AmdpPlanner::plan(const PlanningProblem& problem) {
  const auto started = std::chrono::steady_clock::now();
  if (problem.hierarchy == nullptr || solver_ == nullptr) {
    Plan plan;
    plan.failure = problem.hierarchy == nullptr
                       ? Failure{FailureKind::kBadInput, "amdp: no task hierarchy"}
                       : Failure{FailureKind::kInternal, "amdp: plan() before configure()"};
    return plan;
  }
  RunFacts facts;
  Plan plan = plan_once(problem, RunOptions{}, &facts);
  // Equally short abstract paths differ on the grid where a block is pushed: each turn of the
  // block costs the agent a walk round it, and a block not in line with a door must be
  // shifted first. The abstraction cannot see that, so block goals are planned with the ties
  // broken both ways and the shorter plan is kept (the first on equal length). Without a tie
  // on the way, the second run would make the same plan. The second run stops where it would
  // not be shorter, or would cost twice the first (its L0 fall-backs may search far more).
  // Nor can it beat a plan as short as the L0 bound.
  if (plan.solved && facts.met_a_tie && params_.both_tie_breaks && params_.exact_abstract_levels &&
      names_a_block(problem.goal) && plan.steps.size() > 1 &&
      static_cast<int>(plan.steps.size()) >
          steps_lower_bound(*problem.hierarchy, problem.goal, problem.start, params_.heuristic)) {
    RunOptions options;
    options.last_among_equals = true;
    options.max_steps = static_cast<int>(plan.steps.size()) - 1;
    options.max_updates = 2 * plan.stats.bellman_updates + 1000;
    options.skip_joint_search = facts.joint_search_ran_out;  // it would run out again
    Plan other = plan_once(problem, options, nullptr);
    PlanStats total = plan.stats;
    total.bellman_updates += other.stats.bellman_updates;
    total.rollouts += other.stats.rollouts;
    total.subtasks += other.stats.subtasks;
    const bool second = other.solved && other.steps.size() < plan.steps.size();
    if (second) plan = std::move(other);
    plan.stats = total;
    if (problem.with_trace) {
      plan.trace.push_back(std::string("ties broken both ways: kept the ") +
                           (second ? "second plan (highest action index)" : "first plan"));
    }
  }
  plan.stats.plan_ms = milliseconds_since(started);
  return plan;
}

}  // namespace strata::amdp

STRATA_PLUGIN(strata::amdp::AmdpPlanner, kPlanner, "amdp", "1.0.0",
              "top-down AMDP through the task hierarchy; subtasks solved by a flat planner "
              "(BRTDP by default) with or without the L0 Manhattan heuristic (AMDP / NH)")
