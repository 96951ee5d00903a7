// Issue 9 item 5: why a goal was not reached is a kind a caller branches on, not prose.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "strata/runtime/session.hpp"

namespace strata {
namespace {

namespace fs = std::filesystem;

/// The paper's world with `edit` replacing `needle` (which must be there).
fs::path edited_world(const std::string& name, const std::string& needle, const std::string& edit) {
  std::ifstream in(fs::path(std::getenv("STRATA_SOURCE_DIR")) / "worlds" / "cleanup.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t at = text.find(needle);
  EXPECT_NE(at, std::string::npos) << "worlds/cleanup.yaml no longer has '" << needle << "'";
  if (at != std::string::npos) text.replace(at, needle.size(), edit);
  const fs::path file = fs::temp_directory_path() /
                        ("strata_failure_" + name + "_" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(file) << text;
  return file;
}

RunReport run_goal(const fs::path& world, const std::string& goal, const std::string& planner) {
  const auto session = Session::open(world);
  RunRequest request;
  request.goal = goal;
  request.planner_id = planner;
  return session->run(request);
}

TEST(ExecutorFailure, AReachedGoalHasNoFailure) {
  const RunReport report =
      run_goal(fs::path(std::getenv("STRATA_SOURCE_DIR")) / "worlds" / "cleanup.yaml",
               "L2 agentInRegion agent0 roomIsGreen", "amdp");
  EXPECT_TRUE(report.reached()) << report.failure();
  EXPECT_EQ(failure_of(report).kind, FailureKind::kNone);
}

TEST(ExecutorFailure, AStarvedPlannerIsNoPlanInBudget) {
  const fs::path world = edited_world(
      "budget", "planners:\n",
      "planners:\n  starved: {plugin: brtdp, max_bellman_updates: 1, max_rollouts: 1}\n");
  const RunReport report = run_goal(world, "L2 blockInRegion block0 roomIsBlue", "starved");
  fs::remove(world);
  EXPECT_FALSE(report.reached());
  EXPECT_EQ(failure_of(report).kind, FailureKind::kNoPlanInBudget) << report.failure();
  EXPECT_EQ(report.steps(), 0);
}

TEST(ExecutorFailure, TheStepLimitIsStepLimit) {
  const fs::path world = edited_world("steps", "run: {max_steps: 255", "run: {max_steps: 3");
  const RunReport report = run_goal(world, "L2 blockInRegion block0 roomIsBlue", "amdp");
  fs::remove(world);
  EXPECT_FALSE(report.reached());
  EXPECT_EQ(failure_of(report).kind, FailureKind::kStepLimit) << report.failure();
  EXPECT_EQ(report.steps(), 3);
}

TEST(ExecutorFailure, CancellingIsPreempted) {
  const auto session =
      Session::open(fs::path(std::getenv("STRATA_SOURCE_DIR")) / "worlds" / "cleanup.yaml");
  RunRequest request;
  request.goal = "L2 blockInRegion block0 roomIsBlue";
  int polls = 0;
  request.cancelled = [&] { return ++polls > 4; };
  const RunReport report = session->run(request);
  EXPECT_TRUE(report.preempted());
  EXPECT_EQ(failure_of(report).kind, FailureKind::kPreempted) << report.failure();
}

}  // namespace
}  // namespace strata
