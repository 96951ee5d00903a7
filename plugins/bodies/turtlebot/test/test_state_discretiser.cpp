// Continuous -> discrete mapping, and the odometry integrator.
#include <gtest/gtest.h>

#include <cmath>

#include "turtlebot_body/odometry.hpp"
#include "turtlebot_body/state_discretiser.hpp"

namespace strata::turtlebot {
namespace {

TEST(StateDiscretiser, CardinalWithinEighteenDegrees) {
  const double tolerance = 18.0 * M_PI / 180.0;
  EXPECT_EQ(cardinal_of(0.0, tolerance), Facing::kEast);
  EXPECT_EQ(cardinal_of(M_PI / 2 + 0.3, tolerance), Facing::kNorth);
  EXPECT_EQ(cardinal_of(-M_PI + 0.1, tolerance), Facing::kWest);
  EXPECT_EQ(cardinal_of(-M_PI / 2, tolerance), Facing::kSouth);
  EXPECT_FALSE(cardinal_of(M_PI / 4, tolerance).has_value());
  EXPECT_FALSE(cardinal_of(0.33, tolerance).has_value());
}

TEST(StateDiscretiser, CellsAreFloorOfPositionOverCellSize) {
  EXPECT_EQ(cell_of(0.0, 0.3048), 0);
  EXPECT_EQ(cell_of(0.3047, 0.3048), 0);
  EXPECT_EQ(cell_of(0.3049, 0.3048), 1);
  EXPECT_EQ(cell_of(-0.01, 0.3048), -1);
  const BodyPose centre = cell_centre_pose(6, 6, Facing::kSouth, 0.3048);
  EXPECT_NEAR(centre.x_m, 6.5 * 0.3048, 1e-12);
  EXPECT_NEAR(centre.yaw_rad, -M_PI / 2, 1e-12);
}

TEST(StateDiscretiser, WholeStateAndProblems) {
  WorldMap map;
  map.width = 9;
  map.height = 9;
  map.cell_size_m = 0.5;
  map.blocks.push_back(BlockSpec{"block0", "chair", "red", 2, 2});
  Discretisation seen =
      discretise(BodyPose{3.2, 1.1, M_PI / 2 - 0.1}, {BodyPose{1.26, 1.49, 0.3}}, map, 0.314);
  EXPECT_TRUE(seen.problem.empty()) << seen.problem;
  EXPECT_EQ(seen.state.agent, (AgentState{6, 2, Facing::kNorth}));
  ASSERT_EQ(seen.state.blocks.size(), 1u);
  EXPECT_EQ(seen.state.blocks[0], (BlockState{2, 2}));
  seen = discretise(BodyPose{3.2, 1.1, M_PI / 4 + 0.1}, {BodyPose{-0.2, 1.0, 0.0}}, map, 0.314);
  EXPECT_NE(seen.problem.find("not cardinal"), std::string::npos) << seen.problem;
  EXPECT_NE(seen.problem.find("block0"), std::string::npos) << seen.problem;
}

TEST(WheelOdometry, ArcsAndTurnsInPlace) {
  WheelOdometry odometry(0.033, 0.160, 0.0, 1);
  odometry.reset(BodyPose{1.0, 2.0, 0.0}, 0.0, 0.0);
  // Both wheels one radian per step for 100 steps: 100 * r straight ahead.
  for (int step = 1; step <= 100; ++step) odometry.update(step * 0.01, step * 0.01, 0.01);
  EXPECT_NEAR(odometry.pose().x_m, 1.0 + 0.033, 1e-12);
  EXPECT_NEAR(odometry.pose().y_m, 2.0, 1e-12);
  EXPECT_NEAR(odometry.linear_velocity_mps(), 0.033, 1e-9);
  // Opposite wheels: a quarter turn in place needs r * theta = (pi/2) * separation / 2.
  const double wheel_rad = (M_PI / 2) * 0.08 / 0.033;
  for (int step = 1; step <= 50; ++step)
    odometry.update(1.0 - wheel_rad * step / 50, 1.0 + wheel_rad * step / 50, 0.01);
  EXPECT_NEAR(odometry.pose().yaw_rad, M_PI / 2, 1e-9);
  EXPECT_NEAR(odometry.pose().x_m, 1.033, 1e-9);
}

TEST(WheelOdometry, NoiseIsSeededAndDeterministic) {
  WheelOdometry a(0.033, 0.160, 0.05, 7);
  WheelOdometry b(0.033, 0.160, 0.05, 7);
  WheelOdometry c(0.033, 0.160, 0.05, 8);
  for (WheelOdometry* odometry : {&a, &b, &c}) {
    odometry->reset(BodyPose{}, 0.0, 0.0);
    for (int step = 1; step <= 200; ++step) odometry->update(step * 0.05, step * 0.05, 0.01);
  }
  EXPECT_EQ(a.pose().x_m, b.pose().x_m);
  EXPECT_EQ(a.pose().yaw_rad, b.pose().yaw_rad);
  EXPECT_NE(a.pose().yaw_rad, c.pose().yaw_rad);
  EXPECT_NEAR(a.pose().x_m, 0.033 * 10.0, 0.02);
}

}  // namespace
}  // namespace strata::turtlebot
