// Names of the typed failure kinds.
#include "strata/failure.hpp"

#include <array>
#include <utility>

namespace strata {

namespace {

constexpr std::array<std::pair<FailureKind, std::string_view>, 11> kFailureNames = {{
    {FailureKind::kNone, "none"},
    {FailureKind::kGoalUnreachable, "goal_unreachable"},
    {FailureKind::kNoPlanInBudget, "no_plan_in_budget"},
    {FailureKind::kBodyStuck, "body_stuck"},
    {FailureKind::kPrimitiveTimeout, "primitive_timeout"},
    {FailureKind::kCollision, "collision"},
    {FailureKind::kPreempted, "preempted"},
    {FailureKind::kRejected, "rejected"},
    {FailureKind::kBadInput, "bad_input"},
    {FailureKind::kStepLimit, "step_limit"},
    {FailureKind::kInternal, "internal"},
}};

}  // namespace

std::string to_string(FailureKind kind) {
  for (const auto& [known, name] : kFailureNames) {
    if (known == kind) return std::string(name);
  }
  return "unknown";
}

std::optional<FailureKind> parse_failure_kind(std::string_view name) {
  for (const auto& [kind, known] : kFailureNames) {
    if (known == name) return kind;
  }
  return std::nullopt;
}

}  // namespace strata
