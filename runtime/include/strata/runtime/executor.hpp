#pragma once
/// @file
/// Plan at the goal's level, execute primitives on the body, observe, replan on drift, stop at
/// the goal, on failure (with the reason) or at the step limit.

#include <functional>
#include <string>
#include <vector>

#include "strata/body.hpp"
#include "strata/command_status.hpp"
#include "strata/export.hpp"
#include "strata/failure.hpp"
#include "strata/goal.hpp"
#include "strata/hierarchy.hpp"
#include "strata/planner.hpp"

namespace strata {

struct ExecutionOptions {
  int max_steps = 255;
  int max_replans = 20;
  std::function<bool()> cancelled;  ///< polled before every primitive
  std::function<void(CommandStatus, const std::string&)> on_status;
  std::function<void(const WorldState&)> on_step;  ///< the observed state after every primitive
  /// Every plan about to be executed (the first and each replan), from `start`.
  std::function<void(const WorldState& start, const std::vector<PlanStep>& steps)> on_plan;
  /// The primitive about to be executed: its index in the current plan and the action.
  std::function<void(std::size_t index, PrimitiveAction action)> on_primitive;
};

/// What executing one goal did. When the goal was not reached, `failure` says why as a kind:
/// kPreempted (cancelled), kStepLimit (step or replan limit), the body's kind (kBodyStuck,
/// kPrimitiveTimeout, kCollision, ...) or the planner's (kNoPlanInBudget, kGoalUnreachable,
/// kInternal for a plan that breaks the contract).
struct ExecutionReport {
  bool reached = false;
  Failure failure;  ///< kNone when reached
  double plan_ms = 0.0;
  double execute_ms = 0.0;
  int steps = 0;
  int replans = 0;
  std::vector<PlanStep> executed;  ///< action and observed state
  std::vector<WorldState> states;  ///< start, then one per step
  std::vector<std::string> trace;  ///< the first plan's trace, then replan notes
  bool preempted() const { return failure.kind == FailureKind::kPreempted; }
};

/// The failure an unsolved plan stands for in an ExecutionReport.
STRATA_EXPORT Failure failure_of(const Plan& plan);

/// Runs a grounded goal to completion on the body from its current state.
STRATA_EXPORT ExecutionReport execute_goal(const TaskHierarchy& hierarchy, Planner& planner,
                                           Body& body, const Goal& grounded_goal,
                                           const ExecutionOptions& options);

}  // namespace strata
