#pragma once
/// @file
/// The turtlebot body's parameters (the world file's `body.parameters`), declared once: the
/// schema the loader validates against and the typed values the body reads once in configure().
/// The robot's own figures (wheels, limits, gains, tolerances, friction) are in the controller
/// file beside the URDF (see controller_config.hpp).

#include <cstdint>
#include <string>

#include "strata/parameters.hpp"

namespace strata::turtlebot {

struct TurtlebotBodyParams {
  /// The robot's URDF. Relative paths resolve against the world file's folder, its parent, the
  /// source tree and the installed share folder. Default: the TurtleBot3 Burger.
  std::string urdf = "robots/turtlebot/turtlebot3_burger.urdf";
  /// The controller YAML. Default empty: `<urdf stem>_controller.yaml` beside the URDF.
  std::string controller;
  /// Std. dev. of each wheel-encoder increment as a fraction of it, in [0, 0.5]. Default 0.
  double odometry_noise = 0.0;
  /// Seed of the odometry noise and of the start-pose noise, >= 0. Default 0.
  std::int64_t seed = 0;
  /// Pace the simulation to the wall clock. Default false: as fast as it runs.
  bool realtime = false;
  /// Fixed physics step rate in Hz, in [60, 2000]. Default 240.
  double physics_hz = 240.0;
  /// Mass of each block in kg, in [0.01, 20]. Default 0.3.
  double block_mass_kg = 0.3;
  /// Coulomb friction of the blocks on the floor, in [0, 2]. Default 0.4.
  double block_friction = 0.4;
  /// Block edge as a fraction of the cell, in [0.3, 0.95]. Default 0.6.
  double block_size_fraction = 0.6;
  /// Std. dev. of the start position around the agent's cell centre in m, in [0, 0.05]
  /// (robustness tests; the odometry starts at the true pose). Default 0.
  double start_position_noise_m = 0.0;
  /// Std. dev. of the start heading around the agent's facing in rad, in [0, 0.3]. Default 0.
  double start_heading_noise_rad = 0.0;
  /// Simulated seconds after which a primitive fails (kPrimitiveTimeout), in [1, 600].
  /// Default 20.
  double primitive_timeout_s = 20.0;

  /// The schema, with the defaults above.
  static ParameterSchema schema();
  /// Reads values validated against schema().
  static TurtlebotBodyParams from(const ParameterValues& values);
};

}  // namespace strata::turtlebot
