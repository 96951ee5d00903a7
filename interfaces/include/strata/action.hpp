#pragma once
/// @file
/// Primitive actions. A body declares which set it executes; the L0 MDP is built from it.

#include <optional>
#include <string>
#include <vector>

#include "strata/export.hpp"

namespace strata {

enum class PrimitiveAction : int {
  kNorth = 0,
  kSouth = 1,
  kEast = 2,
  kWest = 3,
  kPull = 4,
  kForward = 5,
  kBackward = 6,
  kTurnLeft = 7,
  kTurnRight = 8,
};

/// Which primitives a body executes.
enum class ActionSet : int {
  kCardinal = 0,          ///< north, south, east, west, pull (the grid)
  kDifferentialDrive = 1  ///< forward, backward, turn left, turn right (a Turtlebot)
};

STRATA_EXPORT std::string to_string(PrimitiveAction action);
STRATA_EXPORT std::optional<PrimitiveAction> parse_primitive_action(const std::string& text);
STRATA_EXPORT std::string to_string(ActionSet set);
/// The primitives of a set, in a fixed order.
STRATA_EXPORT std::vector<PrimitiveAction> primitive_actions(ActionSet set);

}  // namespace strata
