// A run's report: its totals over the goals, its typed failures, and its bridge result.
#include <string_view>

#include "strata/level.hpp"
#include "strata/runtime/session.hpp"

namespace strata {

namespace {

bool contains(const std::string& text, std::string_view part) {
  return text.find(part) != std::string::npos;
}

}  // namespace

Failure failure_of(const GoalRun& goal) {
  const ExecutionReport& execution = goal.execution;
  if (execution.reached) return {};
  if (execution.preempted) return {FailureKind::kPreempted, execution.failure};
  // The executor reports prose today; these are the sentences it writes (executor.cpp).
  const std::string& detail = execution.failure;
  if (contains(detail, "step limit") || contains(detail, "replans")) {
    return {FailureKind::kStepLimit, detail};
  }
  if (contains(detail, "body failed")) return {FailureKind::kBodyStuck, detail};
  if (contains(detail, "budget")) return {FailureKind::kNoPlanInBudget, detail};
  if (contains(detail, "no plan") || contains(detail, "empty plan")) {
    return {FailureKind::kGoalUnreachable, detail};
  }
  return {FailureKind::kInternal, detail};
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
