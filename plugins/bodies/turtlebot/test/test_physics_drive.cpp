// Open-loop physics against kinematics: straight drive and turning in place.
#include <gtest/gtest.h>

#include <cmath>

#include "test_support.hpp"
#include "turtlebot_body/drive_geometry.hpp"
#include "turtlebot_body/odometry.hpp"
#include "turtlebot_body/physics_world.hpp"
#include "turtlebot_body/robot_description.hpp"

namespace strata::turtlebot {
namespace {

const std::string kUrdf = std::string(TURTLEBOT_TEST_ROBOT_DIR) + "/turtlebot3_burger.urdf";

struct Rig {
  RobotDescription description = load_robot_description(kUrdf);
  DriveGeometry geometry =
      derive_drive_geometry(description, "wheel_left_joint", "wheel_right_joint");
  std::unique_ptr<PhysicsWorld> world;

  explicit Rig(const BodyPose& start) {
    world = std::make_unique<PhysicsWorld>(test::open_room(15), PhysicsWorldOptions{});
    std::vector<double> friction(description.bodies.size(), 0.0);
    friction[geometry.left_wheel_body] = friction[geometry.right_wheel_body] = 1.0;
    world->add_robot(description, friction, start);
    world->robot().add_velocity_motor(geometry.left_wheel_body);
    world->robot().add_velocity_motor(geometry.right_wheel_body);
  }
  void run(double left_radps, double right_radps, double seconds) {
    const int steps = static_cast<int>(std::lround(seconds / world->dt_s()));
    for (int step = 0; step < steps; ++step) {
      world->robot().set_motor(geometry.left_wheel_body, left_radps, 1.4, world->dt_s());
      world->robot().set_motor(geometry.right_wheel_body, right_radps, 1.4, world->dt_s());
      world->step();
    }
  }
};

TEST(PhysicsDrive, StraightDriveMatchesWheelRadiusTimesRateTimesTime) {
  const double cell = 0.3048;
  const BodyPose start{7.5 * cell, 2.5 * cell, M_PI / 2};  // heading north through the room
  Rig rig(start);
  rig.run(0.0, 0.0, 0.5);  // settle on the wheels
  const BodyPose settled = rig.world->robot_pose();
  const double rate = 5.0;  // rad/s: 0.165 m/s, below the Burger's 0.22 m/s
  const double seconds = 4.0;
  rig.run(rate, rate, seconds);
  const BodyPose end = rig.world->robot_pose();
  const double expected = rig.geometry.wheel_radius_m * rate * seconds;
  const double travelled = std::hypot(end.x_m - settled.x_m, end.y_m - settled.y_m);
  EXPECT_NEAR(travelled, expected, 0.02 * expected);
  // Straight: no lateral drift or yaw to speak of.
  EXPECT_NEAR(end.x_m, settled.x_m, 0.005);
  EXPECT_NEAR(wrap_angle(end.yaw_rad - settled.yaw_rad), 0.0, 0.01);
  // And the steady-state speed itself.
  const BodyPose before = rig.world->robot_pose();
  rig.run(rate, rate, 1.0);
  const double steady = rig.world->robot_pose().y_m - before.y_m;
  EXPECT_NEAR(steady, rig.geometry.wheel_radius_m * rate,
              0.01 * rig.geometry.wheel_radius_m * rate);
}

TEST(PhysicsDrive, TurningInPlaceMatchesKinematicsAndStaysPut) {
  const double cell = 0.3048;
  Rig rig(BodyPose{7.5 * cell, 7.5 * cell, 0.0});
  rig.run(0.0, 0.0, 0.5);
  const BodyPose settled = rig.world->robot_pose();
  const double rate = 3.0;
  const double seconds = 1.0;
  rig.run(-rate, rate, seconds);
  const BodyPose end = rig.world->robot_pose();
  const double expected =
      2.0 * rig.geometry.wheel_radius_m * rate / rig.geometry.wheel_separation_m * seconds;
  EXPECT_NEAR(wrap_angle(end.yaw_rad - settled.yaw_rad), expected, 0.03 * expected);
  EXPECT_LT(std::hypot(end.x_m - settled.x_m, end.y_m - settled.y_m), 0.005);
}

}  // namespace
}  // namespace strata::turtlebot
