// Navigation and block pushing on the paper's map with hand-written primitive sequences
// (the planners' end-to-end runs are in test_session.cpp once the session exists).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "test_support.hpp"

namespace strata::turtlebot {
namespace {

using test::classic_map;
using test::load_turtlebot;
using test::primitives_of;
using test::run_primitives;

struct Route {
  std::string name;
  std::string primitives;
  AgentState end;
};

// From the paper's start, agent (6,6) facing south.
const std::vector<Route> kRoutes = {
    {"goSouth", "F", {6, 5, Facing::kSouth}},
    {"goNorth", "LLF", {6, 7, Facing::kNorth}},
    {"goEast", "LF", {7, 6, Facing::kEast}},
    {"goWest", "RF", {5, 6, Facing::kWest}},
    {"door0", "FF", {6, 4, Facing::kSouth}},
    {"red room", "FFF", {6, 3, Facing::kSouth}},
    {"green room via door1", "FFF R FFFF R FF", {2, 5, Facing::kNorth}},
    {"green room and back to blue", "FFF R FFFF R FF LL FF L FFFF L FFF", {6, 6, Facing::kNorth}},
};

TEST(Navigation, HandWrittenRoutesOnThePapersMapEndInTheirCells) {
  const WorldMap map = classic_map();
  test::LoadedBody loaded = load_turtlebot();
  for (const Route& route : kRoutes) {
    loaded.body->reset(map, initial_state(map));
    const std::string failure = run_primitives(*loaded.body, primitives_of(route.primitives));
    EXPECT_EQ(failure, "") << route.name;
    const WorldState seen = loaded.body->observe();
    EXPECT_EQ(seen.agent, route.end) << route.name << ": " << to_string(seen);
    EXPECT_EQ(seen.blocks.at(0), (BlockState{2, 2})) << route.name;
    const auto telemetry = loaded.body->telemetry();
    EXPECT_EQ(telemetry.at("primitive_failures"), 0.0) << route.name;
    EXPECT_EQ(telemetry.at("primitives_within_tolerance"), telemetry.at("primitives"))
        << route.name;
  }
}

TEST(Navigation, ChairIsPushedIntoTheBlueRoom) {
  const WorldMap map = classic_map();
  test::LoadedBody loaded = load_turtlebot();
  loaded.body->reset(map, initial_state(map));
  const std::string route = "FFFFF R FFFFF R F R FFFF R F L F L FFF";
  const std::vector<PrimitiveAction> actions = primitives_of(route);
  for (std::size_t index = 0; index < actions.size(); ++index) {
    const BodyStepResult result = loaded.body->execute(actions[index]);
    ASSERT_TRUE(result.ok()) << "step " << index << ": " << result.failure.detail << " at "
                             << to_string(result.observed);
  }
  const WorldState seen = loaded.body->observe();
  EXPECT_EQ(seen.blocks.at(0), (BlockState{6, 5})) << to_string(seen);  // inside room2 (blue)
  EXPECT_EQ(seen.agent, (AgentState{6, 4, Facing::kNorth})) << to_string(seen);
  const auto telemetry = loaded.body->telemetry();
  EXPECT_GT(telemetry.at("sim_s"), 10.0);
  EXPECT_LT(telemetry.at("pose_error_m"), 0.05);  // odometry drift after ~30 primitives, no fixes
  EXPECT_EQ(telemetry.at("primitives"), static_cast<double>(actions.size()));
  EXPECT_GE(loaded.body->trajectory().size(), static_cast<std::size_t>(telemetry.at("sim_s") * 25));
}

TEST(Navigation, BlockPushedIntoAWallJamsAndFails) {
  const WorldMap map = classic_map();
  test::LoadedBody loaded = load_turtlebot();
  WorldState start = initial_state(map);
  start.agent = AgentState{2, 2, Facing::kSouth};
  start.blocks = {BlockState{2, 1}};  // the wall row y = 0 is behind the block
  loaded.body->reset(map, start);
  const BodyStepResult result = loaded.body->execute(PrimitiveAction::kForward);
  EXPECT_EQ(result.failure.kind, FailureKind::kBodyStuck) << result.failure.detail;
  EXPECT_NE(result.failure.detail.find("block0 jammed at (2,1)"), std::string::npos)
      << result.failure.detail;
  EXPECT_EQ(result.observed.blocks.at(0), (BlockState{2, 1}));
  EXPECT_EQ(result.observed.agent.x, 2);
  EXPECT_EQ(result.observed.agent.y, 2);
  EXPECT_LT(loaded.body->telemetry().at("sim_s"), 20.0);
}

TEST(Navigation, RecordsAVideoAndAPicture) {
  const WorldMap map = classic_map();
  test::LoadedBody loaded = load_turtlebot();
  loaded.body->reset(map, initial_state(map));
  const std::filesystem::path video =
      std::filesystem::path(::testing::TempDir()) / "turtlebot_test.avi";
  const std::filesystem::path picture =
      std::filesystem::path(::testing::TempDir()) / "turtlebot_test.png";
  std::filesystem::remove(video);
  std::filesystem::remove(picture);
  std::string error;
  ASSERT_TRUE(loaded.body->start_recording(video, &error)) << error;
  ASSERT_EQ(run_primitives(*loaded.body, primitives_of("FFF")), "");
  loaded.body->stop_recording();
  ASSERT_TRUE(std::filesystem::exists(video));
  EXPECT_GT(std::filesystem::file_size(video), 10000u);
  ASSERT_TRUE(loaded.body->start_recording(picture, &error)) << error;
  ASSERT_EQ(run_primitives(*loaded.body, primitives_of("L")), "");
  loaded.body->stop_recording();
  ASSERT_TRUE(std::filesystem::exists(picture));
  EXPECT_GT(std::filesystem::file_size(picture), 1000u);
  EXPECT_FALSE(loaded.body->start_recording("/nonexistent/dir/video.avi", &error));
  EXPECT_NE(error.find("/nonexistent/dir/video.avi"), std::string::npos) << error;
}

TEST(Navigation, ObserverGetsSamplesAtAboutThirtyHertz) {
  const WorldMap map = classic_map();
  test::LoadedBody loaded = load_turtlebot();
  loaded.body->reset(map, initial_state(map));
  std::vector<BodySample> samples;
  loaded.body->set_observer([&samples](const BodySample& sample) { samples.push_back(sample); });
  ASSERT_EQ(run_primitives(*loaded.body, primitives_of("F")), "");
  ASSERT_GE(samples.size(), 2u);
  const double span = samples.back().sim_time_s - samples.front().sim_time_s;
  EXPECT_NEAR(samples.size() / span, 30.0, 5.0);
  double fastest = 0.0;
  for (const BodySample& sample : samples)
    fastest = std::max(fastest, std::abs(sample.linear_velocity_mps));
  EXPECT_GT(fastest, 0.1);
  EXPECT_LE(fastest, 0.22 + 1e-9);
}

TEST(Navigation, BadPlacementsAndSmallCellsAreRefused) {
  test::LoadedBody loaded = load_turtlebot();
  WorldMap map = classic_map();
  WorldState start = initial_state(map);
  start.agent.x = 4;  // (4,6) is the wall between green and blue
  try {
    loaded.body->reset(map, start);
    FAIL();
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("(4,6) is in a wall"), std::string::npos)
        << error.what();
  }
  map = classic_map(0.2);
  try {
    loaded.body->reset(map, initial_state(map));
    FAIL();
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("too small"), std::string::npos) << error.what();
  }
  EXPECT_THROW(loaded.body->execute(PrimitiveAction::kForward), std::logic_error);
}

TEST(Navigation, BadParametersAreRefusedByTheLoader) {
  EXPECT_THROW(load_turtlebot({{"urdf", std::string("/nonexistent/robot.urdf")}}), PluginLoadError);
  EXPECT_THROW(load_turtlebot({{"odometry_noise", -0.1}}), PluginLoadError);
  EXPECT_THROW(load_turtlebot({{"no_such_parameter", 1.0}}), PluginLoadError);
  try {
    load_turtlebot({{"urdf", std::string("/nonexistent/robot.urdf")}});
  } catch (const PluginLoadError& error) {
    EXPECT_NE(std::string(error.what()).find("/nonexistent/robot.urdf"), std::string::npos)
        << error.what();
  }
}

}  // namespace
}  // namespace strata::turtlebot
