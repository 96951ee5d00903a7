#include "strata_brtdp/brtdp_planner.hpp"

#include <chrono>
#include <exception>
#include <sstream>
#include <stdexcept>
#include <unordered_set>

#include "strata/stopwatch.hpp"

namespace strata::brtdp {

namespace {

std::string describe(StopReason reason) {
  switch (reason) {
    case StopReason::kConverged: return "converged";
    case StopReason::kRolloutLimit: return "rollout limit reached";
    case StopReason::kBellmanLimit: return "Bellman-update budget exhausted";
    case StopReason::kCancelled: return "cancelled";
  }
  return "?";
}

}  // namespace

ParameterSchema BrtdpPlanner::parameter_schema() {
  return BrtdpParams::schema();
}

void BrtdpPlanner::configure(const PluginContext&, const ParameterValues& parameters) {
  const BrtdpParams params = BrtdpParams::read(parameters);
  heuristic_ = params.solver.use_mdp_upper_bound ? Heuristic::kManhattan : Heuristic::kNone;
  max_plan_steps_ = params.max_plan_steps;
  solver_ = std::make_unique<BoundedRtdp>(params.solver);
}

std::unique_ptr<MdpPolicy> BrtdpPlanner::solve(const Mdp& mdp, const SolveLimits& limits) {
  if (!solver_) throw std::logic_error("brtdp: solve() before configure()");
  return solver_->solve(mdp, limits);
}

Plan BrtdpPlanner::plan(const PlanningProblem& problem) {
  const auto started = std::chrono::steady_clock::now();
  Plan plan;
  try {
    if (!solver_) throw std::logic_error("brtdp: plan() before configure()");
    if (problem.hierarchy == nullptr) throw std::invalid_argument("brtdp: no task hierarchy");
    const TaskHierarchy& hierarchy = *problem.hierarchy;
    if (hierarchy.holds(problem.goal, problem.start)) {
      plan.solved = true;
      plan.stats.plan_ms = milliseconds_since(started);
      return plan;
    }
    const std::unique_ptr<LevelMdp> mdp =
        hierarchy.make_mdp(Level::kL0, problem.goal, problem.start, heuristic_);
    const std::unique_ptr<BrtdpPolicy> policy =
        solver_->solve(*mdp, SolveLimits{}, problem.cancelled);
    plan.stats.bellman_updates = policy->bellman_updates();
    plan.stats.rollouts = policy->rollouts();
    plan.stats.subtasks = 1;
    if (problem.with_trace) {
      std::ostringstream summary;
      summary << "L0 brtdp " << to_string(problem.goal) << ": " << describe(policy->stop_reason())
              << ", " << policy->rollouts() << " rollouts, " << policy->bellman_updates()
              << " backups, " << policy->states_seen() << " states, V0 in ["
              << policy->lower(mdp->initial_state()) << ", " << policy->upper(mdp->initial_state())
              << "]";
      plan.trace.push_back(summary.str());
    }

    // Follow the greedy lower-bound policy through the model, taking the most likely outcome.
    StateKey state = mdp->initial_state();
    std::vector<Outcome> outcomes;
    std::unordered_set<StateKey> visited{state};
    const auto fail = [&](FailureKind kind, const std::string& why) {
      plan.failure = Failure{kind, "brtdp: " + why};
    };
    const std::string budget = describe(policy->stop_reason()) + " after " +
                               std::to_string(policy->bellman_updates()) + " of " +
                               std::to_string(solver_->settings().max_bellman_updates) +
                               " backups, " + std::to_string(policy->rollouts()) + " rollouts";
    while (!mdp->is_terminal(state)) {
      if (policy->lower(state) <= 0.0) {
        if (policy->stop_reason() == StopReason::kCancelled) {
          fail(FailureKind::kPreempted, "cancelled after " + budget);
        } else if (policy->stopped_on_limit()) {
          fail(FailureKind::kNoPlanInBudget, "no path to " + to_string(problem.goal) +
                                                 " found from " + mdp->state_name(state) + " (" +
                                                 budget + ")");
        } else {
          fail(FailureKind::kGoalUnreachable, to_string(problem.goal) + " is unreachable from " +
                                                  mdp->state_name(state) + " (" + budget + ")");
        }
        break;
      }
      if (static_cast<int>(plan.steps.size()) >= max_plan_steps_) {
        fail(FailureKind::kNoPlanInBudget,
             "plan exceeds max_plan_steps " + std::to_string(max_plan_steps_));
        break;
      }
      const int action = policy->action(state);
      if (action < 0) {
        fail(FailureKind::kGoalUnreachable, "no applicable action in " + mdp->state_name(state));
        break;
      }
      mdp->outcomes(state, action, &outcomes);
      const Outcome* likeliest = &outcomes.front();
      for (const Outcome& outcome : outcomes) {
        if (outcome.probability > likeliest->probability) likeliest = &outcome;
      }
      state = likeliest->next;
      plan.steps.push_back(PlanStep{mdp->primitive_of(action), mdp->world_state_of(state)});
      if (!visited.insert(state).second) {
        // Unconverged bounds can make the greedy policy cycle.
        fail(FailureKind::kNoPlanInBudget,
             "the greedy policy loops at " + mdp->state_name(state) + " (" + budget + ")");
        break;
      }
    }
    plan.solved = !plan.failure;
  } catch (const std::invalid_argument& error) {
    plan.solved = false;
    plan.failure = Failure{FailureKind::kBadInput, error.what()};
  } catch (const std::exception& error) {
    plan.solved = false;
    plan.failure = Failure{FailureKind::kInternal, error.what()};
  }
  plan.stats.plan_ms = milliseconds_since(started);
  return plan;
}

}  // namespace strata::brtdp

STRATA_PLUGIN(strata::brtdp::BrtdpPlanner, kPlanner, "brtdp", "1.0.0",
              "Bounded RTDP (McMahan et al. 2005) over the flat L0 MDP; the paper's BASE planner")
