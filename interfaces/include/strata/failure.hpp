#pragma once
/// @file
/// Typed failures: what went wrong, as a kind a caller (or a DDS client) can branch on, plus the
/// human-readable detail. Carried by plans, body steps, execution reports, JSON and DDS results.

#include <optional>
#include <string>
#include <string_view>

#include "strata/export.hpp"

namespace strata {

/// The kinds of failure. Stable names (see to_string) appear in JSON (`failure.kind`) and DDS.
enum class FailureKind : int {
  kNone = 0,              ///< no failure
  kGoalUnreachable = 1,   ///< no state satisfying the goal is reachable from the start
  kNoPlanInBudget = 2,    ///< the planner ran out of its budget (backups, depth, time) first
  kBodyStuck = 3,         ///< the body could not make progress (blocked, jammed, drifted)
  kPrimitiveTimeout = 4,  ///< a primitive did not complete in its time limit
  kCollision = 5,         ///< the body hit something it should not have
  kPreempted = 6,         ///< cancelled by a newer command or the user
  kRejected = 7,          ///< refused before acting (unknown referent, low confidence, duplicate)
  kBadInput = 8,          ///< malformed text, goal, file or message
  kStepLimit = 9,         ///< the executor's step or replan limit was reached
  kInternal = 10,         ///< a plugin threw or broke its contract
};

/// "goal_unreachable", "no_plan_in_budget", ... ("none" for kNone).
STRATA_EXPORT std::string to_string(FailureKind kind);
/// The inverse of to_string; nullopt for an unknown name.
STRATA_EXPORT std::optional<FailureKind> parse_failure_kind(std::string_view name);

/// A failure: its kind and a sentence saying what happened, with the numbers.
struct Failure {
  FailureKind kind = FailureKind::kNone;
  std::string detail;
  explicit operator bool() const { return kind != FailureKind::kNone; }
  bool operator==(const Failure&) const = default;
};

}  // namespace strata
