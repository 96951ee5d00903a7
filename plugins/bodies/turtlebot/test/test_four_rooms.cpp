// worlds/four_rooms.yaml on the TurtleBot with the world-aware grounder: the commands issue 10
// names (yellow room, yellow basket, absent purple room refused, a sequence) end to end.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "strata/domain/cleanup_domain.hpp"
#include "strata/runtime/plugin_loader.hpp"
#include "strata/runtime/session.hpp"
#include "strata_testing/plugin_built.hpp"

namespace strata::turtlebot {
namespace {

std::filesystem::path four_rooms() {
  const char* source = std::getenv("STRATA_SOURCE_DIR");
  return std::filesystem::path(source != nullptr ? source : ".") / "worlds" / "four_rooms.yaml";
}

std::unique_ptr<Session> open_four_rooms() {
  SessionOptions options;
  options.grounder_id = "lifted";
  options.body_id = "turtlebot";
  return Session::open(four_rooms(), options);
}

RunReport run_command(Session& session, const std::string& command) {
  session.reset();
  RunRequest request;
  request.command = command;
  return session.run(request);
}

TEST(TurtlebotFourRooms, YellowRoomBasketAndAbsentPurpleRoom) {
  if (!testing::plugin_is_built(PluginKind::kGrounder, "lifted"))
    GTEST_SKIP() << "the `lifted` grounder plugin is not built";
  const std::unique_ptr<Session> session = open_four_rooms();
  const CleanupHierarchy& hierarchy = session->hierarchy();

  const RunReport yellow = run_command(*session, "go to the yellow room");
  ASSERT_TRUE(yellow.reached()) << yellow.failure();
  const WorldState after_yellow = session->body().observe();
  EXPECT_EQ(hierarchy.room_of(after_yellow.agent.x, after_yellow.agent.y), std::optional<int>(3));

  const RunReport purple = run_command(*session, "go to the purple room");
  EXPECT_TRUE(purple.rejected);
  EXPECT_NE(purple.reason.find("purple"), std::string::npos) << purple.reason;
  EXPECT_EQ(purple.steps(), 0);

  const RunReport basket = run_command(*session, "take the yellow basket to the green room");
  ASSERT_TRUE(basket.reached()) << basket.failure();
  EXPECT_GT(basket.telemetry.at("sim_s"), 0.0);
  const WorldState after_basket = session->body().observe();
  EXPECT_EQ(hierarchy.room_of(after_basket.blocks[1].x, after_basket.blocks[1].y),
            std::optional<int>(1));
}

// The sequence on the TurtleBot: the red room, then two cells north of where it got there.
TEST(TurtlebotFourRooms, RedRoomThenNorthTwice) {
  if (!testing::plugin_is_built(PluginKind::kGrounder, "lifted"))
    GTEST_SKIP() << "the `lifted` grounder plugin is not built";
  const std::unique_ptr<Session> session = open_four_rooms();
  const CleanupHierarchy& hierarchy = session->hierarchy();
  const RunReport sequence = run_command(*session, "go to the red room and then go north twice");
  ASSERT_TRUE(sequence.reached()) << sequence.failure();
  ASSERT_EQ(sequence.goals.size(), 3u);
  const WorldState in_red = sequence.goals[0].execution.states.back();
  const WorldState end = session->body().observe();
  EXPECT_EQ(hierarchy.room_of(in_red.agent.x, in_red.agent.y), std::optional<int>(0));
  EXPECT_EQ(end.agent.y, in_red.agent.y + 2);
}

}  // namespace
}  // namespace strata::turtlebot
