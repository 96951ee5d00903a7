// The controller YAML: the shipped file loads, and mistakes are reported with file:line.
#include <gtest/gtest.h>

#include <fstream>

#include "turtlebot_body/controller_config.hpp"

namespace strata::turtlebot {
namespace {

const std::string kControllerRobotDir = TURTLEBOT_TEST_ROBOT_DIR;

TEST(ControllerConfig, ShippedFileHasTheBurgersLimits) {
  const ControllerConfig config =
      load_controller_config(kControllerRobotDir + "/turtlebot3_burger_controller.yaml");
  EXPECT_EQ(config.left_wheel_joint, "wheel_left_joint");
  EXPECT_EQ(config.right_wheel_joint, "wheel_right_joint");
  EXPECT_DOUBLE_EQ(config.max_linear_velocity_mps, 0.22);
  EXPECT_DOUBLE_EQ(config.max_angular_velocity_radps, 2.84);
  EXPECT_DOUBLE_EQ(config.wheel_radius_m, 0.033);
  EXPECT_DOUBLE_EQ(config.wheel_separation_m, 0.160);
  EXPECT_DOUBLE_EQ(config.chassis_friction, 0.0);
}

std::string error_of_edit(const std::string& from, const std::string& to) {
  std::ifstream in(kControllerRobotDir + "/turtlebot3_burger_controller.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  const std::string path = ::testing::TempDir() + "/controller_edit.yaml";
  std::ofstream(path) << text;
  try {
    load_controller_config(path);
  } catch (const ControllerConfigError& error) {
    return error.what();
  }
  return "no error";
}

TEST(ControllerConfig, MistakesNameFileLineAndKey) {
  std::string message =
      error_of_edit("max_linear_velocity_mps: 0.22", "max_linear_velocity_mps: fast");
  EXPECT_NE(message.find("controller_edit.yaml:"), std::string::npos) << message;
  EXPECT_NE(message.find("limits.max_linear_velocity_mps"), std::string::npos) << message;
  EXPECT_NE(message.find("fast"), std::string::npos) << message;

  message = error_of_edit("max_linear_velocity_mps: 0.22", "max_linear_velocity_mps: -1");
  EXPECT_NE(message.find("expected > 0"), std::string::npos) << message;

  message = error_of_edit("jam_time_s: 0.4", "jam_time_s: 0.4\n  jam_tme_s: 1");
  EXPECT_NE(message.find("unknown key 'contact.jam_tme_s'"), std::string::npos) << message;

  message = error_of_edit("  wheel_radius_m: 0.033\n", "");
  EXPECT_NE(message.find("missing key 'drive.wheel_radius_m'"), std::string::npos) << message;

  try {
    load_controller_config("/nonexistent/controller.yaml");
    FAIL();
  } catch (const ControllerConfigError& error) {
    EXPECT_NE(std::string(error.what()).find("/nonexistent/controller.yaml"), std::string::npos);
  }
}

}  // namespace
}  // namespace strata::turtlebot
