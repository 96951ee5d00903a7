// worlds/four_rooms.yaml end to end with the world-aware grounder (issue 10): a room colour the
// paper never had, a second block by shape and colour, an absent room refused, a sequence, and
// two blocks in one command.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "strata/domain/cleanup_domain.hpp"
#include "strata/runtime/plugin_loader.hpp"
#include "strata/runtime/session.hpp"
#include "strata_testing/plugin_built.hpp"

namespace strata {
namespace {

namespace fs = std::filesystem;

fs::path four_rooms() {
  return fs::path(std::getenv("STRATA_SOURCE_DIR")) / "worlds" / "four_rooms.yaml";
}

class FourRooms : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!testing::plugin_is_built(PluginKind::kGrounder, "lifted"))
      GTEST_SKIP() << "the `lifted` grounder plugin is not built";
    SessionOptions options;
    options.grounder_id = "lifted";
    session_ = Session::open(four_rooms(), options);
  }
  RunReport run(const std::string& command) {
    session_->reset();
    RunRequest request;
    request.command = command;
    return session_->run(request);
  }
  std::optional<int> agent_room(const WorldState& state) const {
    return session_->hierarchy().room_of(state.agent.x, state.agent.y);
  }
  std::unique_ptr<Session> session_;
};

TEST_F(FourRooms, GoToTheYellowRoomEndsInTheYellowRoom) {
  const RunReport report = run("go to the yellow room");
  ASSERT_TRUE(report.reached()) << report.failure();
  ASSERT_EQ(report.goals.size(), 1u);
  EXPECT_EQ(label_of(report.goals[0].grounded), "agentInRegion agent0 room3");
  EXPECT_EQ(agent_room(report.states().back()), std::optional<int>(3));
}

TEST_F(FourRooms, TakeTheYellowBasketMovesTheBasketNotTheChair) {
  const WorldState start = session_->body().observe();
  const RunReport report = run("take the yellow basket to the green room");
  ASSERT_TRUE(report.reached()) << report.failure();
  const WorldState end = report.states().back();
  EXPECT_EQ(session_->hierarchy().room_of(end.blocks[1].x, end.blocks[1].y), std::optional<int>(1));
  EXPECT_EQ(end.blocks[0], start.blocks[0]) << "the red chair moved";
}

// A natural-language sequence: three goals, each at its own level, executed in order.
TEST_F(FourRooms, GoToTheRedRoomThenNorthTwiceIsASequence) {
  const RunReport report = run("go to the red room and then go north twice");
  ASSERT_TRUE(report.reached()) << report.failure();
  ASSERT_EQ(report.goals.size(), 3u);
  EXPECT_EQ(label_of(report.goals[0].lifted), "agentInRegion agent0 roomIsRed");
  EXPECT_EQ(to_string(report.goals[1].lifted), "L0 goNorth");
  EXPECT_EQ(to_string(report.goals[2].lifted), "L0 goNorth");
  const WorldState in_red = report.goals[0].execution.states.back();
  const WorldState end = report.states().back();
  EXPECT_EQ(agent_room(in_red), std::optional<int>(0));
  EXPECT_EQ(end.agent.x, in_red.agent.x);
  EXPECT_EQ(end.agent.y, in_red.agent.y + 2);
}

// Two blocks in one command: both end in their rooms (the later goal keeps the earlier block).
TEST_F(FourRooms, TheChairAndTheBasketEachEndInTheirRoom) {
  const RunReport report = run("bring the chair to the green room and the basket to the red room");
  ASSERT_TRUE(report.reached()) << report.failure();
  ASSERT_EQ(report.goals.size(), 2u);
  const WorldState end = report.states().back();
  EXPECT_EQ(session_->hierarchy().room_of(end.blocks[0].x, end.blocks[0].y), std::optional<int>(1));
  EXPECT_EQ(session_->hierarchy().room_of(end.blocks[1].x, end.blocks[1].y), std::optional<int>(0));
}

// The issue's own example: the chair delivered first, then the robot to the green room, as two
// goals run in order; the chair stays where it was put.
TEST_F(FourRooms, BringTheChairThenComeBackIsTwoGoalsInOrder) {
  const char* paper = std::getenv("STRATA_CORPUS");
  if (paper == nullptr || *paper == '\0')
    GTEST_SKIP() << "needs the paper's corpus (STRATA_CORPUS) to read \"come back\"";
  const RunReport report =
      run("first bring the chair to the blue room and then come back to the green room");
  ASSERT_TRUE(report.reached()) << report.failure();
  ASSERT_EQ(report.goals.size(), 2u);
  const WorldState delivered = report.goals[0].execution.states.back();
  const WorldState end = report.states().back();
  EXPECT_EQ(session_->hierarchy().room_of(delivered.blocks[0].x, delivered.blocks[0].y),
            std::optional<int>(2));
  EXPECT_EQ(session_->hierarchy().room_of(end.blocks[0].x, end.blocks[0].y), std::optional<int>(2));
  EXPECT_EQ(agent_room(end), std::optional<int>(1));
}

TEST_F(FourRooms, PurpleRoomIsRefusedWithExitThreeNamingTheRooms) {
  const std::string command =
      std::string(std::getenv("STRATA_CLI")) + " run '" + four_rooms().string() +
      "' --grounder lifted --command 'go to the purple room' --json 2>/dev/null";
  FILE* pipe = ::popen(command.c_str(), "r");
  std::string out;
  char buffer[4096];
  std::size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) out.append(buffer, n);
  const int status = ::pclose(pipe);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 3) << out;
  const nlohmann::json json = nlohmann::json::parse(out);
  EXPECT_TRUE(json["rejected"].get<bool>());
  EXPECT_EQ(json["steps"], 0);
  const std::string reason = json["reason"];
  EXPECT_NE(reason.find("purple"), std::string::npos) << reason;
  for (const char* colour : {"red", "green", "blue", "yellow"}) {
    EXPECT_NE(reason.find(colour), std::string::npos) << colour << " missing from: " << reason;
  }
}

}  // namespace
}  // namespace strata
