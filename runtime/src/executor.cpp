// The closed loop between planner and body.
#include "strata/runtime/executor.hpp"

#include <chrono>

#include "strata/stopwatch.hpp"

namespace strata {

namespace {

void notify(const ExecutionOptions& options, CommandStatus status, const std::string& message) {
  if (options.on_status) options.on_status(status, message);
}

Failure preempted() {
  return {FailureKind::kPreempted, "preempted"};
}

}  // namespace

Failure failure_of(const Plan& plan) {
  // The planner's own kind (unreachable vs out of budget); a planner that gave no kind ran out.
  const FailureKind kind =
      plan.failure.kind == FailureKind::kNone ? FailureKind::kNoPlanInBudget : plan.failure.kind;
  return {kind, "planner found no plan: " + plan.failure.detail};
}

ExecutionReport execute_goal(const TaskHierarchy& hierarchy, Planner& planner, Body& body,
                             const Goal& grounded_goal, const ExecutionOptions& options) {
  ExecutionReport report;
  WorldState state = body.observe();
  report.states.push_back(state);
  const auto is_cancelled = [&] { return options.cancelled && options.cancelled(); };
  if (hierarchy.holds(grounded_goal, state)) {
    report.reached = true;
    return report;
  }
  int plans = 0;
  while (true) {
    if (is_cancelled()) {
      report.failure = preempted();
      return report;
    }
    notify(options, CommandStatus::kPlanning,
           plans == 0 ? "planning" : "replanning from " + to_string(state));
    PlanningProblem problem;
    problem.hierarchy = &hierarchy;
    problem.goal = grounded_goal;
    problem.start = state;
    problem.cancelled = options.cancelled;
    problem.with_trace = plans == 0;  // the report keeps the first plan's trace only
    const auto plan_start = std::chrono::steady_clock::now();
    Plan plan = planner.plan(problem);
    report.plan_ms += milliseconds_since(plan_start);
    ++plans;
    if (plans == 1) {
      report.trace = plan.trace;
    } else {
      report.trace.push_back("replan " + std::to_string(plans - 1) + ": " +
                             std::to_string(plan.steps.size()) + " steps from " + to_string(state));
    }
    if (is_cancelled()) {
      report.failure = preempted();
      return report;
    }
    if (!plan.solved) {
      report.failure = failure_of(plan);
      return report;
    }
    if (plan.steps.empty()) {
      report.failure = {
          FailureKind::kInternal,
          "planner returned an empty plan but the goal does not hold in " + to_string(state)};
      return report;
    }
    notify(options, CommandStatus::kExecuting, std::to_string(plan.steps.size()) + " steps");
    if (options.on_plan) options.on_plan(state, plan.steps);
    const auto execute_start = std::chrono::steady_clock::now();
    bool drifted = false;
    for (std::size_t index = 0; index < plan.steps.size(); ++index) {
      const PlanStep& step = plan.steps[index];
      if (is_cancelled()) {
        report.execute_ms += milliseconds_since(execute_start);
        report.failure = preempted();
        return report;
      }
      if (report.steps >= options.max_steps) {
        report.execute_ms += milliseconds_since(execute_start);
        report.failure = {
            FailureKind::kStepLimit,
            "step limit of " + std::to_string(options.max_steps) + " primitives reached"};
        return report;
      }
      if (options.on_primitive) options.on_primitive(index, step.action);
      const BodyStepResult result = body.execute(step.action);
      ++report.steps;
      state = result.observed;
      report.executed.push_back(PlanStep{step.action, state});
      report.states.push_back(state);
      if (options.on_step) options.on_step(state);
      if (!result.ok()) {
        report.execute_ms += milliseconds_since(execute_start);
        report.failure = {result.failure.kind, "body failed on " + to_string(step.action) + ": " +
                                                   result.failure.detail};
        return report;
      }
      if (hierarchy.holds(grounded_goal, state)) {
        report.execute_ms += milliseconds_since(execute_start);
        report.reached = true;
        return report;
      }
      if (!(state == step.expected)) {
        drifted = true;
        break;
      }
    }
    report.execute_ms += milliseconds_since(execute_start);
    // Either the state drifted from the plan's expectation or the plan ran out: replan.
    ++report.replans;
    if (report.replans > options.max_replans) {
      // Drifting on every plan means the body cannot follow them; plans that keep ending short
      // hit the executor's replan limit.
      report.failure = {drifted ? FailureKind::kBodyStuck : FailureKind::kStepLimit,
                        std::string(drifted ? "the body kept drifting from the plan"
                                            : "plans kept ending short of the goal") +
                            "; gave up after " + std::to_string(options.max_replans) + " replans"};
      return report;
    }
  }
}

}  // namespace strata
