#pragma once
/// @file
/// The differential-drive geometry a URDF implies: which bodies are the wheels, their radius,
/// separation and spin sense, and the robot's footprint around its root link frame.

#include <string>

#include "turtlebot_body/robot_description.hpp"

namespace strata::turtlebot {

struct DriveGeometry {
  int left_wheel_body = -1;  ///< index into RobotDescription::bodies
  int right_wheel_body = -1;
  double wheel_radius_m = 0.0;
  double wheel_separation_m = 0.0;
  /// +1 when a positive joint rate rolls the robot forwards (+x of the root link), else -1.
  double left_forward_sign = 1.0;
  double right_forward_sign = 1.0;
  // Footprint in the root link frame at zero joint positions (from the collision solids).
  double front_extent_m = 0.0;      ///< largest x
  double rear_extent_m = 0.0;       ///< largest -x
  double half_width_m = 0.0;        ///< largest |y|
  double footprint_radius_m = 0.0;  ///< largest distance from the z axis
};

/// Throws UrdfError when a joint is missing, its body has no cylinder, its axis is not across
/// the robot, or the left wheel is not on the robot's left.
DriveGeometry derive_drive_geometry(const RobotDescription& description,
                                    const std::string& left_wheel_joint,
                                    const std::string& right_wheel_joint);

}  // namespace strata::turtlebot
