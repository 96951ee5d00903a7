#pragma once
/// @file
/// Opt-in capabilities around commanded base velocities, so `strata serve` can pair a body that
/// drives a mobile base with a bridge that forwards velocity commands, without naming either.

#include "strata/body.hpp"
#include "strata/export.hpp"

namespace strata {

/// Declared by a Body that drives a mobile base by velocity: the BodySample it reports carry the
/// velocities it commands (BodySample::linear_velocity_mps, angular_velocity_radps), which a
/// bridge may forward to a real robot. Inherit it beside Body.
class STRATA_EXPORT CommandsBaseVelocity {
 public:
  virtual ~CommandsBaseVelocity();
};

/// Declared by a Bridge that can forward commanded base velocities (the DDS bridge: rt/cmd_vel).
class STRATA_EXPORT ForwardsBaseVelocity {
 public:
  virtual ~ForwardsBaseVelocity();
  /// Called after configure, before serving, when the served body declares CommandsBaseVelocity:
  /// forward the velocities of every published sample from now on, unless the bridge's own
  /// configuration says not to.
  virtual void forward_base_velocity() = 0;
};

/// True if `body` declares CommandsBaseVelocity.
STRATA_EXPORT bool commands_base_velocity(const Body& body);

}  // namespace strata
