// End to end through the runtime: worlds/cleanup_turtlebot.yaml, the AMDP planner, this body.
// Every goal attested in the paper's corpus, at its level, from the paper's start state.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "strata/runtime/session.hpp"

namespace strata::turtlebot {
namespace {

std::filesystem::path world_file() {
  const char* source = std::getenv("STRATA_SOURCE_DIR");
  return std::filesystem::path(source != nullptr ? source : ".") / "worlds" /
         "cleanup_turtlebot.yaml";
}

const std::vector<std::string> kNavigationGoals = {"L0 goNorth",
                                                   "L0 goSouth",
                                                   "L0 goEast",
                                                   "L0 goWest",
                                                   "L0 agentInRoom agent0 roomIsRed",
                                                   "L0 agentInRoom agent0 roomIsGreen",
                                                   "L1 agentInRegion agent0 roomIsRed",
                                                   "L1 agentInRegion agent0 roomIsGreen",
                                                   "L2 agentInRegion agent0 roomIsRed",
                                                   "L2 agentInRegion agent0 roomIsGreen"};

const std::vector<std::string> kBlockGoals = {
    "L0 blockInRoom block0 roomIsBlue",
    "L0 blockInRoom block0 roomIsGreen",
    "L0 agentInRoom agent0 roomIsGreen blockInRoom block0 roomIsBlue",
    "L0 agentInRoom agent0 roomIsBlue blockInRoom block0 roomIsGreen",
    "L1 blockInRegion block0 roomIsBlue",
    "L1 blockInRegion block0 roomIsGreen",
    "L1 agentInRegion agent0 roomIsGreen blockInRegion block0 roomIsBlue",
    "L1 agentInRegion agent0 roomIsBlue blockInRegion block0 roomIsGreen",
    "L2 blockInRegion block0 roomIsBlue",
    "L2 blockInRegion block0 roomIsGreen",
    "L2 agentInRegion agent0 roomIsGreen blockInRegion block0 roomIsBlue",
    "L2 agentInRegion agent0 roomIsBlue blockInRegion block0 roomIsGreen"};

class TurtlebotSession : public ::testing::Test {
 protected:
  void SetUp() override {
    SessionOptions options;
    options.train_missing_model = false;
    session_ = Session::open(world_file(), options);
  }
  RunReport run_goal(const std::string& goal) {
    session_->reset();
    RunRequest request;
    request.goal = goal;
    return session_->run(request);
  }
  std::unique_ptr<Session> session_;
};

TEST_F(TurtlebotSession, WorldUsesTheTurtlebotWithFootCells) {
  EXPECT_EQ(session_->config().default_body, "turtlebot");
  EXPECT_DOUBLE_EQ(session_->config().map.cell_size_m, 0.3048);
  EXPECT_EQ(session_->body().action_set(), ActionSet::kDifferentialDrive);
}

TEST_F(TurtlebotSession, EveryAttestedNavigationGoalIsReached) {
  for (const std::string& goal : kNavigationGoals) {
    const RunReport report = run_goal(goal);
    EXPECT_TRUE(report.reached()) << goal << ": " << report.failure();
    EXPECT_GT(report.telemetry.at("sim_s"), 0.0) << goal;
    EXPECT_EQ(report.telemetry.at("primitive_failures"), 0.0) << goal;
  }
}

TEST_F(TurtlebotSession, EveryAttestedBlockGoalIsReached) {
  for (const std::string& goal : kBlockGoals) {
    const RunReport report = run_goal(goal);
    EXPECT_TRUE(report.reached()) << goal << ": " << report.failure();
    EXPECT_EQ(report.telemetry.at("primitive_failures"), 0.0) << goal;
  }
}

TEST_F(TurtlebotSession, ChairToTheBlueRoomEndsWithTheBlockThere) {
  const RunReport report = run_goal("L2 blockInRegion block0 roomIsBlue");
  ASSERT_TRUE(report.reached()) << report.failure();
  const WorldState end = session_->body().observe();
  ASSERT_EQ(end.blocks.size(), 1u);
  // room2 (blue) interior: x 5..7, y 5..7.
  EXPECT_GE(end.blocks[0].x, 5);
  EXPECT_LE(end.blocks[0].x, 7);
  EXPECT_GE(end.blocks[0].y, 5);
  EXPECT_LE(end.blocks[0].y, 7);
  // The final ground-truth pose is the observed cell's centre, near enough.
  const double cell = 0.3048;
  EXPECT_NEAR(report.final_pose.x_m, (end.agent.x + 0.5) * cell, 0.06);
  EXPECT_NEAR(report.final_pose.y_m, (end.agent.y + 0.5) * cell, 0.06);
}

}  // namespace
}  // namespace strata::turtlebot
