// Closed-loop primitives through the real plugin loader: turns reach +-90 degrees, and every
// primitive ends within tolerance of its cell centre and heading from perturbed starts.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include "test_support.hpp"
#include "turtlebot_body/odometry.hpp"

namespace strata::turtlebot {
namespace {

using test::load_turtlebot;
using test::open_room;

constexpr double kPositionToleranceM = 0.020;  // robots/turtlebot/..._controller.yaml
constexpr double kHeadingToleranceRad = 0.050;

double heading_of(Facing facing) {
  switch (facing) {
    case Facing::kEast: return 0.0;
    case Facing::kNorth: return M_PI / 2;
    case Facing::kWest: return M_PI;
    case Facing::kSouth: return -M_PI / 2;
  }
  return 0.0;
}

std::optional<Facing> cardinal_of_yaw(double yaw) {
  for (const Facing facing : {Facing::kNorth, Facing::kSouth, Facing::kEast, Facing::kWest}) {
    if (std::abs(wrap_angle(yaw - heading_of(facing))) < 0.1) return facing;
  }
  return std::nullopt;
}

TEST(Primitives, BodyDeclaresTheDifferentialDriveSet) {
  test::LoadedBody loaded = load_turtlebot();
  EXPECT_EQ(loaded.body->action_set(), ActionSet::kDifferentialDrive);
  const WorldMap map = open_room(7);
  loaded.body->reset(map, initial_state(map));
  const BodyStepResult refused = loaded.body->execute(PrimitiveAction::kNorth);
  EXPECT_EQ(refused.failure.kind, FailureKind::kBadInput);
  EXPECT_NE(refused.failure.detail.find("forward"), std::string::npos) << refused.failure.detail;
}

TEST(Primitives, TurningInPlaceReachesPlusAndMinusNinetyDegrees) {
  test::LoadedBody loaded = load_turtlebot();
  const WorldMap map = open_room(7);  // agent (3,3) facing east
  loaded.body->reset(map, initial_state(map));
  const BodyPose start = loaded.body->pose();
  BodyStepResult result = loaded.body->execute(PrimitiveAction::kTurnLeft);
  ASSERT_TRUE(result.ok()) << result.failure.detail;
  EXPECT_EQ(result.observed.agent.facing, Facing::kNorth);
  EXPECT_NEAR(wrap_angle(loaded.body->pose().yaw_rad - start.yaw_rad), M_PI / 2,
              kHeadingToleranceRad);
  result = loaded.body->execute(PrimitiveAction::kTurnRight);
  ASSERT_TRUE(result.ok()) << result.failure.detail;
  result = loaded.body->execute(PrimitiveAction::kTurnRight);
  ASSERT_TRUE(result.ok()) << result.failure.detail;
  EXPECT_EQ(result.observed.agent.facing, Facing::kSouth);
  EXPECT_NEAR(wrap_angle(loaded.body->pose().yaw_rad - start.yaw_rad), -M_PI / 2,
              kHeadingToleranceRad);
  const BodyPose end = loaded.body->pose();
  EXPECT_LT(std::hypot(end.x_m - start.x_m, end.y_m - start.y_m), kPositionToleranceM);
}

TEST(Primitives, EveryPrimitiveEndsWithinToleranceFromPerturbedStarts) {
  const WorldMap map = open_room(7);
  const double cell = map.cell_size_m;
  int runs = 0;
  int within = 0;
  int reached_cell = 0;
  std::string worst;
  for (int seed = 0; seed < 12; ++seed) {
    test::LoadedBody loaded = load_turtlebot({{"seed", std::int64_t{seed}},
                                              {"start_position_noise_m", 0.01},
                                              {"start_heading_noise_rad", 0.05}});
    for (const Facing facing : {Facing::kNorth, Facing::kSouth, Facing::kEast, Facing::kWest}) {
      for (const PrimitiveAction action :
           {PrimitiveAction::kForward, PrimitiveAction::kBackward, PrimitiveAction::kTurnLeft,
            PrimitiveAction::kTurnRight}) {
        WorldState start = initial_state(map);
        start.agent.facing = facing;
        loaded.body->reset(map, start);
        const BodyStepResult result = loaded.body->execute(action);
        ++runs;
        int dx = 0, dy = 0;
        facing_delta(facing, &dx, &dy);
        AgentState expected = start.agent;
        if (action == PrimitiveAction::kForward) expected.x += dx, expected.y += dy;
        if (action == PrimitiveAction::kBackward) expected.x -= dx, expected.y -= dy;
        double yaw = heading_of(facing);
        if (action == PrimitiveAction::kTurnLeft) yaw += M_PI / 2;
        if (action == PrimitiveAction::kTurnRight) yaw -= M_PI / 2;
        const BodyPose pose = loaded.body->pose();
        const double position_error =
            std::hypot(pose.x_m - (expected.x + 0.5) * cell, pose.y_m - (expected.y + 0.5) * cell);
        const double heading_error = std::abs(wrap_angle(pose.yaw_rad - yaw));
        const bool cell_ok =
            result.ok() &&
            result.observed.agent == (AgentState{expected.x, expected.y, *cardinal_of_yaw(yaw)});
        reached_cell += cell_ok ? 1 : 0;
        const bool ok = cell_ok && position_error <= kPositionToleranceM &&
                        heading_error <= kHeadingToleranceRad;
        if (ok) {
          ++within;
        } else {
          worst += "seed " + std::to_string(seed) + " " + to_string(facing) + " " +
                   to_string(action) + ": " + (result.ok() ? "" : result.failure.detail + " ") +
                   "error " + std::to_string(position_error) + " m, " +
                   std::to_string(heading_error) + " rad\n";
        }
      }
    }
  }
  // Every primitive reaches its cell and facing; >= 99 % end within the tolerances (the floor
  // of `strata bench sim`), from starts up to ~3 cm and ~8 degrees off.
  EXPECT_EQ(reached_cell, runs) << worst;
  EXPECT_GE(within, 0.99 * runs) << worst;
}

TEST(Primitives, ForwardIntoAWallIsAReportedFailureNotAHang) {
  test::LoadedBody loaded = load_turtlebot();
  WorldMap map = open_room(5);
  WorldState start = initial_state(map);
  start.agent = AgentState{3, 2, Facing::kEast};  // the wall is the next cell east
  loaded.body->reset(map, start);
  const BodyStepResult result = loaded.body->execute(PrimitiveAction::kForward);
  EXPECT_EQ(result.failure.kind, FailureKind::kCollision) << result.failure.detail;
  EXPECT_NE(result.failure.detail.find("wall at (4,2)"), std::string::npos)
      << result.failure.detail;
  EXPECT_EQ(result.observed.agent.x, 3);
  EXPECT_LT(loaded.body->telemetry().at("sim_s"), 10.0);
}

// Issue 9 item 5: a primitive that runs out of time says so as a kind, not only in prose.
TEST(Primitives, APrimitiveOverItsTimeLimitIsPrimitiveTimeout) {
  // One cell forward at the Burger's top speed takes well over a simulated second.
  test::LoadedBody loaded = load_turtlebot({{"primitive_timeout_s", 1.0}});
  const WorldMap map = open_room(7);
  loaded.body->reset(map, initial_state(map));
  const BodyStepResult result = loaded.body->execute(PrimitiveAction::kForward);
  EXPECT_EQ(result.failure.kind, FailureKind::kPrimitiveTimeout) << result.failure.detail;
  EXPECT_NE(result.failure.detail.find("timed out after 1 s"), std::string::npos)
      << result.failure.detail;
}

}  // namespace
}  // namespace strata::turtlebot
