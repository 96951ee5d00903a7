// The capability classes' key functions, so their type information lives once, in the SDK, and
// a dynamic_cast across plugin libraries finds it.
#include "strata/velocity_commands.hpp"

namespace strata {

CommandsBaseVelocity::~CommandsBaseVelocity() = default;
ForwardsBaseVelocity::~ForwardsBaseVelocity() = default;

bool commands_base_velocity(const Body& body) {
  return dynamic_cast<const CommandsBaseVelocity*>(&body) != nullptr;
}

}  // namespace strata
