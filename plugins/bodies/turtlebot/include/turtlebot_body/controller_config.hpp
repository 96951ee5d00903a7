#pragma once
/// @file
/// The controller YAML beside the URDF: wheel joints, speed/acceleration/torque limits, gains,
/// tolerances and contact friction. Every key is required; unknown keys are errors.

#include <filesystem>
#include <stdexcept>
#include <string>

namespace strata::turtlebot {

/// A bad controller file; the message names file:line, the key and what was expected.
class ControllerConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ControllerConfig {
  std::filesystem::path file;
  // drive
  std::string left_wheel_joint;
  std::string right_wheel_joint;
  double wheel_radius_m = 0.0;
  double wheel_separation_m = 0.0;
  // limits
  double max_linear_velocity_mps = 0.0;
  double max_angular_velocity_radps = 0.0;
  double max_linear_acceleration_mps2 = 0.0;
  double max_angular_acceleration_radps2 = 0.0;
  double max_wheel_torque_nm = 0.0;
  // gains
  double linear_gain_per_s = 0.0;
  double heading_gain_per_s = 0.0;
  double bearing_gain_per_s = 0.0;
  double max_drive_bearing_rad = 0.0;
  // tolerances
  double position_tolerance_m = 0.0;
  double heading_tolerance_rad = 0.0;
  double settled_linear_mps = 0.0;
  double settled_angular_radps = 0.0;
  double cardinal_tolerance_rad = 0.0;
  // contact
  double wheel_friction = 0.0;
  double chassis_friction = 0.0;
  double floor_friction = 0.0;
  double jam_time_s = 0.0;
};

/// Reads and validates a controller file. Throws ControllerConfigError.
ControllerConfig load_controller_config(const std::filesystem::path& file);

}  // namespace strata::turtlebot
