// The turtlebot body's parameter schema and its typed values (see turtlebot_body_params.hpp).
#include "turtlebot_body/turtlebot_body_params.hpp"

namespace strata::turtlebot {

ParameterSchema TurtlebotBodyParams::schema() {
  const TurtlebotBodyParams defaults;
  return {
      [&] {
        ParameterSpec urdf = ParameterSpec::text(
            "urdf",
            "robot URDF; relative paths resolve against the world file's folder, "
            "the source tree and the installed share folder",
            defaults.urdf);
        urdf.minimum = 1.0;  // a path of at least one character: "" would resolve to a folder
        return urdf;
      }(),
      ParameterSpec::text("controller",
                          "controller YAML; empty = <urdf stem>_controller.yaml beside the URDF",
                          defaults.controller),
      ParameterSpec::real("odometry_noise",
                          "std. dev. of each wheel-encoder increment, as a fraction of it",
                          defaults.odometry_noise, 0.0, 0.5),
      ParameterSpec::integer("seed", "seed of the odometry noise", defaults.seed, 0.0),
      ParameterSpec::boolean("realtime", "pace the simulation to the wall clock",
                             defaults.realtime),
      ParameterSpec::real("physics_hz", "fixed physics step rate", defaults.physics_hz, 60.0,
                          2000.0),
      ParameterSpec::real("block_mass_kg", "mass of each block", defaults.block_mass_kg, 0.01,
                          20.0),
      ParameterSpec::real("block_friction", "Coulomb friction of the blocks on the floor",
                          defaults.block_friction, 0.0, 2.0),
      ParameterSpec::real("block_size_fraction", "block edge as a fraction of the cell",
                          defaults.block_size_fraction, 0.3, 0.95),
      ParameterSpec::real("start_position_noise_m",
                          "std. dev. of the start position around the agent's cell centre "
                          "(robustness tests); the odometry starts at the true pose",
                          defaults.start_position_noise_m, 0.0, 0.05),
      ParameterSpec::real("start_heading_noise_rad",
                          "std. dev. of the start heading around the agent's facing",
                          defaults.start_heading_noise_rad, 0.0, 0.3),
      ParameterSpec::real("primitive_timeout_s", "simulated seconds after which a primitive fails",
                          defaults.primitive_timeout_s, 1.0, 600.0),
  };
}

TurtlebotBodyParams TurtlebotBodyParams::from(const ParameterValues& values) {
  TurtlebotBodyParams params;
  params.urdf = values.get_string("urdf");
  params.controller = values.get_string("controller");
  params.odometry_noise = values.get_double("odometry_noise");
  params.seed = values.get_int("seed");
  params.realtime = values.get_bool("realtime");
  params.physics_hz = values.get_double("physics_hz");
  params.block_mass_kg = values.get_double("block_mass_kg");
  params.block_friction = values.get_double("block_friction");
  params.block_size_fraction = values.get_double("block_size_fraction");
  params.start_position_noise_m = values.get_double("start_position_noise_m");
  params.start_heading_noise_rad = values.get_double("start_heading_noise_rad");
  params.primitive_timeout_s = values.get_double("primitive_timeout_s");
  return params;
}

}  // namespace strata::turtlebot
