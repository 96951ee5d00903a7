#pragma once
/// @file
/// The phases a command goes through, as published to clients (bridges) and reported by the
/// executor while it plans and executes.

#include <string>

#include "strata/export.hpp"

namespace strata {

enum class CommandStatus : int {
  kReceived = 0,
  kGrounded = 1,
  kRejected = 2,
  kPlanning = 3,
  kExecuting = 4,
  kSucceeded = 5,
  kFailed = 6,
  kPreempted = 7,
};

STRATA_EXPORT std::string to_string(CommandStatus status);

}  // namespace strata
