// The hierarchy validates the map it is built from (std::invalid_argument naming the problem),
// and any rectangle-room map works, not only the paper's.
#include <gtest/gtest.h>

#include "domain_test_support.hpp"

namespace strata {
namespace {

std::string construction_error(const WorldMap& map) {
  try {
    CleanupHierarchy hierarchy(map, ActionSet::kCardinal);
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "no error";
}

#define EXPECT_CONTAINS(text, part) EXPECT_NE((text).find(part), std::string::npos) << (text)

TEST(CleanupMapTest, RejectsInconsistentMaps) {
  const WorldMap classic = testing::load_map("cleanup");
  WorldMap map = classic;
  map.blocks[0].x = 4;
  map.blocks[0].y = 6;
  EXPECT_CONTAINS(construction_error(map), "blocks[0] (block0): cell (4,6) is a wall");
  map = classic;
  map.doors[0].bounds = Rect{3, 6, 3, 6};
  EXPECT_CONTAINS(construction_error(map), "doors[0] (door0): cell (6,3) is inside a room");
  map = classic;
  map.agent.x = 20;
  EXPECT_CONTAINS(construction_error(map), "agent: cell (20,6) is a wall or outside the grid");
  map = classic;
  map.blocks.push_back(BlockSpec{"block1", "basket", "blue", 2, 2});
  EXPECT_CONTAINS(construction_error(map), "already holds block 'block0'");
  map = classic;
  map.rooms[1].bounds.bottom = 2;
  EXPECT_CONTAINS(construction_error(map), "interior overlaps room");
  map = classic;
  map.rooms.clear();
  EXPECT_CONTAINS(construction_error(map), "at least one room");
}

TEST(CleanupMapTest, RejectsMapsWhoseStatesDoNotFitIn64Bits) {
  WorldMap map;
  map.name = "huge";
  map.width = 1024;
  map.height = 1024;
  map.rooms.push_back(RoomSpec{"room0", "red", Rect{1023, 0, 0, 1023}, {}});
  map.agent = AgentSpec{"agent0", 1, 1, Facing::kNorth};
  for (int b = 0; b < 3; ++b)
    map.blocks.push_back(BlockSpec{"block" + std::to_string(b), "box", "red", 5 + b, 5});
  EXPECT_CONTAINS(construction_error(map), "bits (a state key has 64)");
  map.blocks.pop_back();
  EXPECT_EQ(construction_error(map), "no error");
}

TEST(CleanupMapTest, OneRoomWithoutDoorsHasNoAbstractMoves) {
  WorldMap map;
  map.name = "box";
  map.width = 5;
  map.height = 4;
  map.rooms.push_back(RoomSpec{"room0", "grey", Rect{3, 0, 0, 4}, {}});
  map.agent = AgentSpec{"agent0", 1, 1, Facing::kEast};
  const CleanupHierarchy box(map, ActionSet::kCardinal);
  const Goal goal = parse_goal("L1 agentInRegion agent0 room0");
  const auto l1 = box.make_mdp(Level::kL1, goal, initial_state(map), Heuristic::kNone);
  EXPECT_TRUE(l1->is_terminal(l1->initial_state()));
  std::vector<int> actions;
  l1->applicable_actions(l1->initial_state(), &actions);
  EXPECT_TRUE(actions.empty());
  const WorldState moved = box.step(initial_state(map), PrimitiveAction::kEast);
  EXPECT_EQ(moved.agent.x, 2);
  EXPECT_EQ(box.step(box.step(moved, PrimitiveAction::kEast), PrimitiveAction::kEast).agent.x, 3);
}

TEST(CleanupMapTest, WideDoorsJoinTheRoomsOnBothSides) {
  // Two rooms side by side sharing the wall x = 4, joined by a two-cell door at (4,2)-(4,3).
  // (A door in the outer wall, a niche leading nowhere, is refused since issue 11 item 17.)
  WorldMap map;
  map.name = "wide";
  map.width = 9;
  map.height = 6;
  map.rooms.push_back(RoomSpec{"room0", "red", Rect{5, 0, 0, 4}, {}});
  map.rooms.push_back(RoomSpec{"room1", "blue", Rect{5, 4, 0, 8}, {}});
  map.doors.push_back(DoorSpec{"door0", Rect{3, 4, 2, 4}, false});
  map.blocks.push_back(BlockSpec{"block0", "box", "red", 2, 2});
  map.agent = AgentSpec{"agent0", 6, 3, Facing::kWest};
  const CleanupHierarchy wide(map, ActionSet::kCardinal);
  EXPECT_EQ(wide.rooms_of_door(0), (std::vector<int>{0, 1}));
  EXPECT_FALSE(wide.is_wall(4, 2));
  EXPECT_FALSE(wide.is_wall(4, 3));
  EXPECT_TRUE(wide.is_wall(4, 4));
  map.doors.push_back(DoorSpec{"door1", Rect{2, 0, 2, 0}, false});
  EXPECT_THROW(CleanupHierarchy(map, ActionSet::kCardinal), std::invalid_argument);
  map.doors.pop_back();
  // Through the wide door: west twice from (6,3) reaches the door column, then room0.
  WorldState state = initial_state(map);
  for (int i = 0; i < 3; ++i) state = wide.step(state, PrimitiveAction::kWest);
  EXPECT_EQ(state.agent, (AgentState{3, 3, Facing::kWest}));
  EXPECT_TRUE(wide.holds(parse_goal("L2 agentInRegion agent0 room0"), state));
}

}  // namespace
}  // namespace strata
