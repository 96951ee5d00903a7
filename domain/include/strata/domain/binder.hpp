#pragma once
/// @file
/// Binds lifted goals (roomIsBlue) to a world's objects (room2) by their attributes.

#include <stdexcept>

#include "strata/export.hpp"
#include "strata/goal.hpp"
#include "strata/world.hpp"

namespace strata {

/// Unknown or ambiguous attribute/object; the message names what was looked for and what
/// the world has.
class STRATA_EXPORT BindError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Lifted -> grounded: `roomIsBlue` -> the one room whose colour is blue; room/door/block
/// names already grounded pass through if the world has them; `block0`/`agent0` must exist.
/// goNorth etc. get their target cell from `start`. Throws BindError.
STRATA_EXPORT Goal bind_goal(const Goal& lifted, const WorldMap& map, const WorldState& start);

/// Grounded -> lifted (room2 -> roomIsBlue), for display and for training labels.
STRATA_EXPORT Goal lift_goal(const Goal& grounded, const WorldMap& map);

}  // namespace strata
