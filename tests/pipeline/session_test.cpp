// The session runs goals end to end on the grid body; slip forces replanning and still arrives.
#include "strata/runtime/session.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "strata/domain/cleanup_domain.hpp"
#include "strata/runtime/session.hpp"

namespace strata {
namespace {

namespace fs = std::filesystem;

fs::path source_dir() {
  return std::getenv("STRATA_SOURCE_DIR");
}
fs::path world(const std::string& name) {
  return source_dir() / "worlds" / name;
}

// A copy of the paper's world whose grid body slips.
fs::path slippery_world(double slip, int seed) {
  std::ifstream in(world("cleanup.yaml"));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string needle = "grid: {plugin: grid";
  const std::size_t at = text.find(needle);
  EXPECT_NE(at, std::string::npos)
      << "worlds/cleanup.yaml no longer declares `grid: {plugin: grid...}`";
  text.insert(at + needle.size(),
              ", slip: " + std::to_string(slip) + ", seed: " + std::to_string(seed));
  const fs::path file =
      fs::temp_directory_path() /
      ("strata_slippery_" + std::to_string(::getpid()) + "_" + std::to_string(seed) + ".yaml");
  std::ofstream(file) << text;
  return file;
}

TEST(Session, RunsTheL2BlockGoalOnTheGrid) {
  const auto session = Session::open(world("cleanup.yaml"));
  RunRequest request;
  request.goal = "L2 blockInRegion block0 roomIsBlue";
  std::vector<CommandStatus> statuses;
  request.on_progress = [&](CommandStatus status, const std::string&) {
    statuses.push_back(status);
  };
  const RunReport report = session->run(request);
  ASSERT_TRUE(report.reached()) << report.failure();
  EXPECT_EQ(to_string(report.goals.front().grounded), "L2 blockInRegion block0 room2");
  EXPECT_EQ(report.planner_id, "amdp");
  EXPECT_EQ(report.replans(), 0);
  EXPECT_EQ(report.states().size(), static_cast<std::size_t>(report.steps()) + 1);
  // The block really is in the blue room at the end.
  const WorldState last = report.states().back();
  EXPECT_TRUE(session->hierarchy().holds(report.goals.front().grounded, last));
  EXPECT_EQ(session->hierarchy().room_of(last.blocks[0].x, last.blocks[0].y),
            std::optional<int>(2));
  // The session reports progress only; the outcome is the report (its caller publishes it).
  ASSERT_FALSE(statuses.empty());
  EXPECT_EQ(statuses.front(), CommandStatus::kPlanning);
  EXPECT_EQ(statuses.back(), CommandStatus::kExecuting);
}

TEST(Session, StateCarriesOverBetweenRunsAndResetRestoresIt) {
  const auto session = Session::open(world("cleanup.yaml"));
  RunRequest north;
  north.goal = "L0 goNorth";
  const RunReport first = session->run(north);
  ASSERT_TRUE(first.reached()) << first.failure();
  EXPECT_EQ(first.steps(), 1);
  EXPECT_EQ(session->body().observe().agent.y, 7);
  const RunReport second = session->run(north);  // from (6,7): north is the wall, so "face north"
  EXPECT_TRUE(second.reached()) << second.failure();
  session->reset();
  EXPECT_EQ(session->body().observe().agent.y, 6);
}

TEST(Session, BadGoalsAreRejectedWithTheReason) {
  const auto session = Session::open(world("cleanup.yaml"));
  RunRequest request;
  request.goal = "L2 agentInRegion agent0 roomIsPurple";
  RunReport report = session->run(request);
  EXPECT_FALSE(report.reached());
  EXPECT_NE(report.failure().find("roomIsPurple"), std::string::npos) << report.failure();
  EXPECT_NE(report.failure().find("room2 blue"), std::string::npos) << report.failure();
  request.goal = "L9 agentInRegion agent0 roomIsRed";
  report = session->run(request);
  EXPECT_FALSE(report.reached());
  EXPECT_NE(report.failure().find("level"), std::string::npos) << report.failure();
}

TEST(Session, SlipForcesReplanningAndStillReachesTheGoal) {
  int replanned_runs = 0;
  for (int seed = 1; seed <= 5; ++seed) {
    const fs::path file = slippery_world(0.25, seed);
    const auto session = Session::open(file);
    RunRequest request;
    request.goal = "L1 agentInRegion agent0 room1 blockInRegion block0 room2";
    const RunReport report = session->run(request);
    EXPECT_TRUE(report.reached()) << "seed " << seed << ": " << report.failure();
    if (report.replans() > 0) ++replanned_runs;
    fs::remove(file);
  }
  EXPECT_GE(replanned_runs, 3) << "slip 0.25 should make most runs drift from their plan";
}

TEST(Session, EveryPlannerIdOfTheWorldReachesTheGoal) {
  for (const std::string id : {"amdp", "nh", "base"}) {
    const auto session = Session::open(world("cleanup.yaml"));
    RunRequest request;
    request.goal = "L1 blockInRegion block0 room1";
    request.planner_id = id;
    const RunReport report = session->run(request);
    EXPECT_TRUE(report.reached()) << id << ": " << report.failure();
    EXPECT_EQ(report.steps(), 12) << id;
  }
}

TEST(Session, CancellationPreempts) {
  const auto session = Session::open(world("cleanup.yaml"));
  RunRequest request;
  request.goal = "L2 blockInRegion block0 roomIsBlue";
  int polls = 0;
  request.cancelled = [&] { return ++polls > 4; };
  const RunReport report = session->run(request);
  EXPECT_FALSE(report.reached());
  EXPECT_TRUE(report.preempted());
  EXPECT_LT(report.steps(), 5);
}

TEST(Session, SequenceRunsEachGoalInOrderAtItsOwnLevel) {
  // four_rooms: agent0 starts in the yellow room; the red room is through door3 to the west.
  const auto session = Session::open(world("four_rooms.yaml"));
  RunRequest request;
  request.goal = "L2 agentInRegion agent0 roomIsRed ; L0 goNorth ; L0 goNorth";
  const RunReport report = session->run(request);
  ASSERT_TRUE(report.reached()) << report.failure();
  ASSERT_EQ(report.goals.size(), 3u);
  EXPECT_EQ(report.goals[0].grounded.level, Level::kL2);
  EXPECT_EQ(report.goals[1].grounded.level, Level::kL0);
  const WorldState in_red = report.goals[0].execution.states.back();
  EXPECT_EQ(session->hierarchy().room_of(in_red.agent.x, in_red.agent.y), std::optional<int>(0));
  const WorldState last = report.states().back();
  EXPECT_EQ(last.agent.x, in_red.agent.x);
  EXPECT_EQ(last.agent.y, in_red.agent.y + 2);
  EXPECT_EQ(report.steps(), report.goals[0].execution.steps + report.goals[1].execution.steps +
                                report.goals[2].execution.steps);
}

TEST(Session, SequenceNamingAnAbsentRoomRunsNothing) {
  const auto session = Session::open(world("four_rooms.yaml"));
  const WorldState start = session->body().observe();
  RunRequest request;
  request.goal = "L2 agentInRegion agent0 roomIsRed ; L2 agentInRegion agent0 roomIsPurple";
  const RunReport report = session->run(request);
  EXPECT_TRUE(report.rejected);
  EXPECT_NE(report.reason.find("roomIsPurple"), std::string::npos) << report.reason;
  EXPECT_TRUE(report.goals.empty());
  EXPECT_EQ(session->body().observe(), start);
}

}  // namespace
}  // namespace strata
