// The grid body, loaded as a plugin: exact dynamics, poses, and deterministic seeded slip.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "strata/body.hpp"
#include "strata/runtime/plugin_loader.hpp"
#include "strata/runtime/world_config.hpp"

namespace strata {
namespace {

std::filesystem::path world_file(const std::string& name) {
  const char* from_env = std::getenv("STRATA_SOURCE_DIR");
  const std::filesystem::path source = from_env ? from_env : STRATA_TEST_SOURCE_DIR;
  return source / "worlds" / (name + ".yaml");
}

class GridBodyTest : public ::testing::Test {
 protected:
  PluginPtr<Body> make_body(double slip, std::int64_t seed) {
    std::map<std::string, ParameterValue> parameters{{"slip", slip}, {"seed", seed}};
    PluginContext context;
    context.instance_id = "grid";
    context.map = &map;
    return loader.instantiate_as<Body>(PluginKind::kBody, "grid", parameters, context);
  }

  std::vector<WorldState> run(Body& body, int steps) {
    body.reset(map, initial_state(map));
    std::vector<WorldState> states;
    const PrimitiveAction pattern[] = {PrimitiveAction::kSouth, PrimitiveAction::kWest,
                                       PrimitiveAction::kNorth, PrimitiveAction::kEast};
    for (int i = 0; i < steps; ++i) states.push_back(body.execute(pattern[i % 4]).observed);
    return states;
  }

  PluginLoader loader;
  WorldMap map = load_world_config(world_file("cleanup"), nullptr).map;
};

TEST_F(GridBodyTest, ExecutesTheExactDynamics) {
  PluginPtr<Body> body = make_body(0.0, 1);
  EXPECT_EQ(body->action_set(), ActionSet::kCardinal);
  body->reset(map, initial_state(map));
  BodyStepResult result = body->execute(PrimitiveAction::kSouth);
  ASSERT_TRUE(result.ok()) << result.failure.detail;
  EXPECT_EQ(result.observed.agent, (AgentState{6, 5, Facing::kSouth}));
  body->execute(PrimitiveAction::kSouth);
  result = body->execute(PrimitiveAction::kSouth);
  EXPECT_EQ(result.observed.agent, (AgentState{6, 3, Facing::kSouth}));
  EXPECT_EQ(body->observe(), result.observed);
  result = body->execute(PrimitiveAction::kEast);
  EXPECT_TRUE(result.ok()) << result.failure.detail;
  EXPECT_EQ(result.observed.agent, (AgentState{7, 3, Facing::kEast}));
  result = body->execute(PrimitiveAction::kEast);  // the east wall
  EXPECT_EQ(result.observed.agent, (AgentState{7, 3, Facing::kEast}));
  EXPECT_EQ(body->trajectory().size(), 6u);
  EXPECT_EQ(body->telemetry().at("slips"), 0.0);
}

// Issue 9 item 5: a blocked move is a typed failure the executor can branch on.
TEST_F(GridBodyTest, ABlockedMoveReportsBodyStuck) {
  PluginPtr<Body> body = make_body(0.0, 1);
  body->reset(map, initial_state(map));
  for (int step = 0; step < 3; ++step) ASSERT_TRUE(body->execute(PrimitiveAction::kSouth).ok());
  ASSERT_TRUE(body->execute(PrimitiveAction::kEast).ok());
  const BodyStepResult blocked = body->execute(PrimitiveAction::kEast);  // the east wall
  EXPECT_EQ(blocked.failure.kind, FailureKind::kBodyStuck) << blocked.failure.detail;
  EXPECT_NE(blocked.failure.detail.find("(7,3)"), std::string::npos) << blocked.failure.detail;
  EXPECT_EQ(blocked.observed.agent, (AgentState{7, 3, Facing::kEast}));
}

// Issue 11 item 10: a session that runs commands for days keeps a bounded trajectory.
TEST_F(GridBodyTest, Item10TrajectoryStaysBoundedOverALongSession) {
  PluginPtr<Body> body = make_body(0.0, 1);
  body->reset(map, initial_state(map));
  const std::size_t steps = 3 * kMaxTrajectoryPoses;
  for (std::size_t step = 0; step < steps; ++step) {
    body->execute(step % 2 == 0 ? PrimitiveAction::kNorth : PrimitiveAction::kSouth);
  }
  const std::vector<BodyPose> trajectory = body->trajectory();
  EXPECT_LE(trajectory.size(), 2 * kMaxTrajectoryPoses);
  EXPECT_GE(trajectory.size(), kMaxTrajectoryPoses);
  EXPECT_EQ(trajectory.back().x_m, body->pose().x_m);
  EXPECT_EQ(trajectory.back().y_m, body->pose().y_m);
  EXPECT_EQ(body->telemetry().at("steps"), static_cast<double>(steps));
}

TEST_F(GridBodyTest, PoseIsTheCellCentreInMetres) {
  PluginPtr<Body> body = make_body(0.0, 1);
  body->reset(map, initial_state(map));
  const BodyPose pose = body->pose();
  EXPECT_NEAR(pose.x_m, 6.5 * 0.3048, 1e-9);
  EXPECT_NEAR(pose.y_m, 6.5 * 0.3048, 1e-9);
  EXPECT_NEAR(pose.yaw_rad, -M_PI / 2.0, 1e-9);
}

TEST_F(GridBodyTest, RejectsNonCardinalPrimitives) {
  PluginPtr<Body> body = make_body(0.0, 1);
  body->reset(map, initial_state(map));
  const BodyStepResult result = body->execute(PrimitiveAction::kForward);
  EXPECT_EQ(result.failure.kind, FailureKind::kBadInput);
  EXPECT_NE(result.failure.detail.find("forward"), std::string::npos);
  EXPECT_EQ(result.observed, initial_state(map));
}

TEST_F(GridBodyTest, RejectsUnplaceableStarts) {
  PluginPtr<Body> body = make_body(0.0, 1);
  WorldState in_wall = initial_state(map);
  in_wall.agent.x = 4;
  EXPECT_THROW(body->reset(map, in_wall), std::invalid_argument);
  WorldState on_block = initial_state(map);
  on_block.agent.x = 2;
  on_block.agent.y = 2;
  EXPECT_THROW(body->reset(map, on_block), std::invalid_argument);
}

TEST_F(GridBodyTest, SlipIsDeterministicForASeedAndDiffersAcrossSeeds) {
  PluginPtr<Body> first = make_body(0.3, 7);
  PluginPtr<Body> second = make_body(0.3, 7);
  PluginPtr<Body> other_seed = make_body(0.3, 8);
  const std::vector<WorldState> a = run(*first, 200);
  const std::vector<WorldState> b = run(*second, 200);
  const std::vector<WorldState> c = run(*other_seed, 200);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  const double slips = first->telemetry().at("slips");
  // ~60 of 200 moves slip at p = 0.3; a wide band so the test checks the rate, not luck.
  EXPECT_GT(slips, 30.0);
  EXPECT_LT(slips, 95.0);
  // Reset re-seeds: the same run again.
  EXPECT_EQ(run(*first, 200), a);
}

TEST_F(GridBodyTest, SlipParameterIsValidated) {
  EXPECT_THROW(make_body(1.0, 1), PluginLoadError);
  EXPECT_THROW(make_body(-0.1, 1), PluginLoadError);
}

}  // namespace
}  // namespace strata
