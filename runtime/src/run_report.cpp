// A run's report: its totals over the goals, its typed failures, and its bridge result.
#include "strata/level.hpp"
#include "strata/runtime/session.hpp"

namespace strata {

Failure failure_of(const GoalRun& goal) {
  if (goal.execution.reached) return {};
  return goal.execution.failure;
}

Failure failure_of(const RunReport& report) {
  if (report.rejected) return {report.rejection, report.reason};
  for (const GoalRun& goal : report.goals) {
    if (!goal.execution.reached) return failure_of(goal);
  }
  return {};
}

void fill_command_result(const RunReport& report, CommandResult* result) {
  result->plan_ms = report.plan_ms();
  result->execute_ms = report.execute_ms();
  result->steps = report.steps();
  result->goals.clear();
  for (const GoalRun& goal : report.goals) {
    const Failure failure = failure_of(goal);
    result->goals.push_back({to_string(goal.lifted.level), label_of(goal.lifted),
                             label_of(goal.grounded), goal.execution.reached,
                             to_string(failure.kind), failure.detail, goal.execution.steps,
                             goal.execution.plan_ms});
  }
  if (report.rejected) {
    result->status = CommandStatus::kRejected;
    result->message = report.reason;
  } else if (report.reached()) {
    result->status = CommandStatus::kSucceeded;
    std::string reached;
    for (const GoalRun& goal : report.goals) {
      reached += (reached.empty() ? "" : ", then ") + to_string(goal.grounded);
    }
    result->message = "reached " + reached;
  } else if (report.preempted()) {
    result->status = CommandStatus::kPreempted;
    result->message = "preempted";
  } else {
    result->status = CommandStatus::kFailed;
    const std::string failure = report.failure();
    result->message = failure.empty() ? "goal not reached" : failure;
  }
}

}  // namespace strata
