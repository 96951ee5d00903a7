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

/// The robot's own figures, read once from the controller file beside the URDF. Every key is
/// required (no defaults: they belong to the robot, not to Strata); each field names its key.
struct ControllerConfig {
  std::filesystem::path file;  ///< where it was read from
  // drive
  std::string left_wheel_joint;     ///< drive.left_wheel_joint: URDF joint of the left wheel
  std::string right_wheel_joint;    ///< drive.right_wheel_joint
  double wheel_radius_m = 0.0;      ///< drive.wheel_radius_m, > 0; must match the URDF
  double wheel_separation_m = 0.0;  ///< drive.wheel_separation_m, > 0; must match the URDF
  // limits
  double max_linear_velocity_mps = 0.0;          ///< limits.max_linear_velocity_mps, > 0
  double max_angular_velocity_radps = 0.0;       ///< limits.max_angular_velocity_radps, > 0
  double max_linear_acceleration_mps2 = 0.0;     ///< limits.max_linear_acceleration_mps2, > 0
  double max_angular_acceleration_radps2 = 0.0;  ///< limits.max_angular_acceleration_radps2, > 0
  double max_wheel_torque_nm = 0.0;              ///< limits.max_wheel_torque_nm, > 0
  // gains
  double linear_gain_per_s = 0.0;      ///< gains.linear_per_s: speed per metre of distance, > 0
  double heading_gain_per_s = 0.0;     ///< gains.heading_per_s: turn rate per rad of heading error
  double bearing_gain_per_s = 0.0;     ///< gains.bearing_per_s: turn rate per rad of bearing error
  double max_drive_bearing_rad = 0.0;  ///< gains.max_drive_bearing_rad: turn in place beyond it
  // tolerances
  double position_tolerance_m = 0.0;    ///< tolerances.position_m: a primitive's end position
  double heading_tolerance_rad = 0.0;   ///< tolerances.heading_rad: a primitive's end heading
  double settled_linear_mps = 0.0;      ///< tolerances.settled_linear_mps: "stopped" below it
  double settled_angular_radps = 0.0;   ///< tolerances.settled_angular_radps
  double cardinal_tolerance_rad = 0.0;  ///< tolerances.cardinal_rad: facing read from the heading
  // contact
  double wheel_friction = 0.0;    ///< contact.wheel_friction, > 0
  double chassis_friction = 0.0;  ///< contact.chassis_friction, >= 0
  double floor_friction = 0.0;    ///< contact.floor_friction, > 0
  double jam_time_s = 0.0;        ///< contact.jam_time_s: a pushed block stuck this long = jammed
};

/// Reads and validates a controller file. Throws ControllerConfigError.
ControllerConfig load_controller_config(const std::filesystem::path& file);

}  // namespace strata::turtlebot
