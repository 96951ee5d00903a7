// The binder: lifted attributes to the rooms of a world, and back.
#include "strata/domain/binder.hpp"

#include <gtest/gtest.h>

#include "domain_test_support.hpp"

namespace strata {
namespace {

std::string bind_text(const std::string& goal, const WorldMap& map) {
  return to_string(bind_goal(parse_goal(goal), map, initial_state(map)));
}

std::string bind_error(const std::string& goal, const WorldMap& map) {
  try {
    bind_goal(parse_goal(goal), map, initial_state(map));
  } catch (const BindError& error) {
    return error.what();
  }
  return "no error";
}

TEST(BinderTest, ClassicColoursBindToTheCorpusRoomIds) {
  const WorldMap map = testing::load_map("cleanup");
  EXPECT_EQ(bind_text("L2 agentInRegion agent0 roomIsRed", map), "L2 agentInRegion agent0 room0");
  EXPECT_EQ(bind_text("L2 agentInRegion agent0 roomIsGreen", map), "L2 agentInRegion agent0 room1");
  EXPECT_EQ(bind_text("L1 blockInRegion block0 roomIsBlue", map), "L1 blockInRegion block0 room2");
  EXPECT_EQ(bind_text("L0 agentInRoom agent0 roomIsGreen blockInRoom block0 roomIsBlue", map),
            "L0 agentInRoom agent0 room1 blockInRoom block0 room2");
  // Attribute case does not matter.
  EXPECT_EQ(bind_text("L2 agentInRegion agent0 roomIsBLUE", map), "L2 agentInRegion agent0 room2");
}

TEST(BinderTest, RecolouredWorldBindsToTheOtherRoom) {
  const WorldMap map = testing::load_map("cleanup_recoloured");
  EXPECT_EQ(bind_text("L2 blockInRegion block0 roomIsBlue", map), "L2 blockInRegion block0 room0");
  EXPECT_EQ(bind_text("L2 agentInRegion agent0 roomIsRed", map), "L2 agentInRegion agent0 room1");
  EXPECT_EQ(bind_text("L2 agentInRegion agent0 roomIsGreen", map), "L2 agentInRegion agent0 room2");
}

TEST(BinderTest, GroundedNamesPassThroughIfTheWorldHasThem) {
  const WorldMap map = testing::load_map("cleanup");
  EXPECT_EQ(bind_text("L1 agentInRegion agent0 door1", map), "L1 agentInRegion agent0 door1");
  EXPECT_EQ(bind_text("L2 agentInRegion agent0 room2", map), "L2 agentInRegion agent0 room2");
  const std::string unknown = bind_error("L2 agentInRegion agent0 room9", map);
  EXPECT_NE(unknown.find("room9"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("room0, room1, room2, door0, door1"), std::string::npos) << unknown;
  // Doors are L1 regions only.
  const std::string door = bind_error("L2 agentInRegion agent0 door0", map);
  EXPECT_NE(door.find("door0' is a door"), std::string::npos) << door;
}

TEST(BinderTest, UnknownColourListsTheWorldsColours) {
  const WorldMap map = testing::load_map("cleanup");
  const std::string message = bind_error("L2 agentInRegion agent0 roomIsPink", map);
  EXPECT_NE(message.find("roomIsPink"), std::string::npos) << message;
  EXPECT_NE(message.find("room0 red, room1 green, room2 blue"), std::string::npos) << message;
}

TEST(BinderTest, AmbiguousColourNamesTheCandidates) {
  WorldMap map = testing::load_map("four_rooms");
  map.rooms[3].colour = "red";
  const std::string message = bind_error("L2 agentInRegion agent0 roomIsRed", map);
  EXPECT_EQ(message.rfind("ambiguous: roomIsRed matches room0 and room3", 0), 0u) << message;
}

TEST(BinderTest, ObjectsMustExist) {
  const WorldMap map = testing::load_map("cleanup");
  const std::string block = bind_error("L2 blockInRegion block1 roomIsRed", map);
  EXPECT_NE(block.find("block1"), std::string::npos) << block;
  EXPECT_NE(block.find("block0 (red chair)"), std::string::npos) << block;
  const std::string agent = bind_error("L2 agentInRegion agent7 roomIsRed", map);
  EXPECT_NE(agent.find("agent0"), std::string::npos) << agent;
}

TEST(BinderTest, NewVocabularyWorksInBiggerWorlds) {
  const WorldMap map = testing::load_map("four_rooms");
  EXPECT_EQ(bind_text("L2 blockInRegion block1 roomIsYellow", map),
            "L2 blockInRegion block1 room3");
  EXPECT_EQ(bind_text("L1 blockInRegion block1 door2", map), "L1 blockInRegion block1 door2");
}

TEST(BinderTest, GoDirectionTargetsTheNextCellOrTurnsOnTheSpot) {
  const WorldMap map = testing::load_map("cleanup");
  WorldState start = initial_state(map);  // (6,6)
  Goal goal = bind_goal(parse_goal("L0 goWest"), map, start);
  ASSERT_TRUE(goal.atoms[0].target_cell.has_value());
  EXPECT_EQ(*goal.atoms[0].target_cell, std::make_pair(5, 6));
  start.agent.x = 5;  // west of (5,6) is the wall x = 4
  goal = bind_goal(parse_goal("L0 goWest"), map, start);
  EXPECT_EQ(*goal.atoms[0].target_cell, std::make_pair(5, 6));
  start.agent = AgentState{6, 5, Facing::kNorth};  // south of (6,5) is door0
  goal = bind_goal(parse_goal("L0 goSouth"), map, start);
  EXPECT_EQ(*goal.atoms[0].target_cell, std::make_pair(6, 4));
}

TEST(BinderTest, LiftIsTheReverseWhereTheColourIsUnique) {
  const WorldMap map = testing::load_map("cleanup");
  const Goal grounded = parse_goal("L0 agentInRoom agent0 room1 blockInRoom block0 room2");
  EXPECT_EQ(to_string(lift_goal(grounded, map)),
            "L0 agentInRoom agent0 roomIsGreen blockInRoom block0 roomIsBlue");
  EXPECT_EQ(to_string(lift_goal(parse_goal("L1 agentInRegion agent0 door0"), map)),
            "L1 agentInRegion agent0 door0");
  const WorldMap recoloured = testing::load_map("cleanup_recoloured");
  EXPECT_EQ(to_string(lift_goal(parse_goal("L2 agentInRegion agent0 room0"), recoloured)),
            "L2 agentInRegion agent0 roomIsBlue");
  WorldMap two_reds = testing::load_map("four_rooms");
  two_reds.rooms[3].colour = "red";
  EXPECT_EQ(to_string(lift_goal(parse_goal("L2 agentInRegion agent0 room3"), two_reds)),
            "L2 agentInRegion agent0 room3");
  // Bind after lift is the identity.
  const Goal round_trip = bind_goal(lift_goal(grounded, map), map, initial_state(map));
  EXPECT_EQ(round_trip, grounded);
}

}  // namespace
}  // namespace strata
