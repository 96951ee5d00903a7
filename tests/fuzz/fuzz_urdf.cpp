// libFuzzer target: any text given as a robot description either parses into bodies the
// simulator can build (positive masses, finite inertias, a drive geometry or a clear refusal
// of one) or fails with UrdfError; nothing else (crash, stack overflow, other exception, UB).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "turtlebot_body/drive_geometry.hpp"
#include "turtlebot_body/robot_description.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  strata::turtlebot::RobotDescription robot;
  try {
    robot = strata::turtlebot::parse_robot_description(text, "fuzz.urdf");
  } catch (const strata::turtlebot::UrdfError&) {
    return 0;
  }
  for (const strata::turtlebot::RigidBodyDescription& body : robot.bodies) {
    if (!(body.mass_kg > 0.0) || !std::isfinite(body.mass_kg)) std::abort();
    if (!body.principal_inertia.allFinite() || !(body.principal_inertia.minCoeff() > 0.0))
      std::abort();
  }
  try {
    (void)strata::turtlebot::derive_drive_geometry(robot, "wheel_left_joint", "wheel_right_joint");
  } catch (const strata::turtlebot::UrdfError&) {
  }
  return 0;
}
