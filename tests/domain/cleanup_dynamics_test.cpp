// L0 dynamics of the Cleanup World on the paper's map (spec §2) and the differential-drive set.
#include <gtest/gtest.h>

#include <unordered_set>

#include "domain_test_support.hpp"

namespace strata {
namespace {

using testing::state_of;

class CleanupDynamicsTest : public ::testing::Test {
 protected:
  CleanupHierarchy cardinal{testing::load_map("cleanup"), ActionSet::kCardinal};
  CleanupHierarchy drive{testing::load_map("cleanup"), ActionSet::kDifferentialDrive};
};

TEST_F(CleanupDynamicsTest, MovesOneCellAndFacesTheMove) {
  const WorldState start = initial_state(cardinal.map());
  EXPECT_EQ(cardinal.step(start, PrimitiveAction::kWest), state_of(5, 6, Facing::kWest, 2, 2));
  EXPECT_EQ(cardinal.step(start, PrimitiveAction::kNorth), state_of(6, 7, Facing::kNorth, 2, 2));
  EXPECT_EQ(cardinal.step(start, PrimitiveAction::kEast), state_of(7, 6, Facing::kEast, 2, 2));
  EXPECT_EQ(cardinal.step(start, PrimitiveAction::kSouth), state_of(6, 5, Facing::kSouth, 2, 2));
}

TEST_F(CleanupDynamicsTest, WallBlocksTheMoveButSetsTheFacing) {
  // (7,7) is the blue room's north-east interior corner: north and east are walls.
  const WorldState corner = state_of(7, 7, Facing::kSouth, 2, 2);
  EXPECT_EQ(cardinal.step(corner, PrimitiveAction::kNorth), state_of(7, 7, Facing::kNorth, 2, 2));
  EXPECT_EQ(cardinal.step(corner, PrimitiveAction::kEast), state_of(7, 7, Facing::kEast, 2, 2));
  // The wall between green and blue (x = 4).
  EXPECT_EQ(cardinal.step(state_of(5, 6, Facing::kNorth, 2, 2), PrimitiveAction::kWest),
            state_of(5, 6, Facing::kWest, 2, 2));
  // The wall row y = 4 outside the doors.
  EXPECT_EQ(cardinal.step(state_of(5, 5, Facing::kNorth, 2, 2), PrimitiveAction::kSouth),
            state_of(5, 5, Facing::kSouth, 2, 2));
}

TEST_F(CleanupDynamicsTest, DoorsAreNotWalls) {
  EXPECT_FALSE(cardinal.is_wall(6, 4));
  EXPECT_FALSE(cardinal.is_wall(2, 4));
  EXPECT_TRUE(cardinal.is_wall(5, 4));
  EXPECT_TRUE(cardinal.is_wall(4, 6));
  EXPECT_TRUE(cardinal.is_wall(0, 0));
  EXPECT_TRUE(cardinal.is_wall(-1, 3));
  EXPECT_TRUE(cardinal.is_wall(9, 3));
  WorldState state = state_of(6, 5, Facing::kSouth, 2, 2);
  state = cardinal.step(state, PrimitiveAction::kSouth);
  EXPECT_EQ(state, state_of(6, 4, Facing::kSouth, 2, 2));
  state = cardinal.step(state, PrimitiveAction::kSouth);
  EXPECT_EQ(state, state_of(6, 3, Facing::kSouth, 2, 2));
  // Inside a door, the sides are walls.
  EXPECT_EQ(cardinal.step(state_of(2, 4, Facing::kNorth, 6, 2), PrimitiveAction::kEast),
            state_of(2, 4, Facing::kEast, 6, 2));
}

TEST_F(CleanupDynamicsTest, PushMovesBlockAndAgent) {
  EXPECT_EQ(cardinal.step(state_of(1, 2, Facing::kNorth, 2, 2), PrimitiveAction::kEast),
            state_of(2, 2, Facing::kEast, 3, 2));
  // Pushing a block through a door into the blue room.
  EXPECT_EQ(cardinal.step(state_of(6, 3, Facing::kNorth, 6, 4), PrimitiveAction::kNorth),
            state_of(6, 4, Facing::kNorth, 6, 5));
}

TEST_F(CleanupDynamicsTest, BlockedPushMovesNothingButTurns) {
  // Block against the west wall.
  EXPECT_EQ(cardinal.step(state_of(2, 2, Facing::kNorth, 1, 2), PrimitiveAction::kWest),
            state_of(2, 2, Facing::kWest, 1, 2));
  // A block cannot be pushed into the wall beside a door.
  EXPECT_EQ(cardinal.step(state_of(6, 3, Facing::kNorth, 7, 3), PrimitiveAction::kEast),
            state_of(6, 3, Facing::kEast, 7, 3));
  EXPECT_EQ(cardinal.step(state_of(5, 2, Facing::kNorth, 5, 3), PrimitiveAction::kNorth),
            state_of(5, 2, Facing::kNorth, 5, 3));
}

TEST_F(CleanupDynamicsTest, NoChainPushing) {
  WorldMap map = testing::load_map("cleanup");
  map.blocks.push_back(BlockSpec{"block1", "basket", "blue", 4, 2});
  const CleanupHierarchy two_blocks(map, ActionSet::kCardinal);
  WorldState state = state_of(2, 2, Facing::kNorth, 3, 2);
  state.blocks.push_back(BlockState{4, 2});
  WorldState expected = state;
  expected.agent.facing = Facing::kEast;
  EXPECT_EQ(two_blocks.step(state, PrimitiveAction::kEast), expected);
}

TEST_F(CleanupDynamicsTest, PullSwapsAgentAndBlockAndFacesTheBlock) {
  EXPECT_EQ(cardinal.step(state_of(3, 2, Facing::kWest, 2, 2), PrimitiveAction::kPull),
            state_of(2, 2, Facing::kEast, 3, 2));
  // Pulling a block out of a door.
  EXPECT_EQ(cardinal.step(state_of(6, 3, Facing::kNorth, 6, 4), PrimitiveAction::kPull),
            state_of(6, 4, Facing::kSouth, 6, 3));
}

TEST_F(CleanupDynamicsTest, PullWithoutBlockInFrontDoesNothing) {
  const WorldState beside = state_of(3, 2, Facing::kNorth, 2, 2);
  EXPECT_EQ(cardinal.step(beside, PrimitiveAction::kPull), beside);
  const WorldState start = initial_state(cardinal.map());
  EXPECT_EQ(cardinal.step(start, PrimitiveAction::kPull), start);
}

TEST_F(CleanupDynamicsTest, PullIsOnlyApplicableWithABlockInFront) {
  const Goal goal = parse_goal("L0 agentInRoom agent0 room1");
  std::vector<int> actions;
  const auto mdp =
      cardinal.make_mdp(Level::kL0, goal, state_of(3, 2, Facing::kWest, 2, 2), Heuristic::kNone);
  mdp->applicable_actions(mdp->initial_state(), &actions);
  ASSERT_EQ(actions.size(), 5u);
  EXPECT_EQ(mdp->primitive_of(actions.back()), PrimitiveAction::kPull);
  const StateKey turned = mdp->key_of(state_of(3, 2, Facing::kNorth, 2, 2));
  mdp->applicable_actions(turned, &actions);
  EXPECT_EQ(actions.size(), 4u);
}

TEST_F(CleanupDynamicsTest, DifferentialDriveForwardBackwardTurns) {
  const WorldState start = initial_state(drive.map());  // (6,6) facing south
  EXPECT_EQ(drive.step(start, PrimitiveAction::kForward), state_of(6, 5, Facing::kSouth, 2, 2));
  EXPECT_EQ(drive.step(start, PrimitiveAction::kBackward), state_of(6, 7, Facing::kSouth, 2, 2));
  EXPECT_EQ(drive.step(start, PrimitiveAction::kTurnLeft), state_of(6, 6, Facing::kEast, 2, 2));
  EXPECT_EQ(drive.step(start, PrimitiveAction::kTurnRight), state_of(6, 6, Facing::kWest, 2, 2));
  WorldState spun = start;
  for (int i = 0; i < 4; ++i) spun = drive.step(spun, PrimitiveAction::kTurnLeft);
  EXPECT_EQ(spun, start);
  // Forward into a wall: nothing; backward into a wall: nothing.
  const WorldState corner = state_of(7, 7, Facing::kNorth, 2, 2);
  EXPECT_EQ(drive.step(corner, PrimitiveAction::kForward), corner);
  EXPECT_EQ(drive.step(state_of(7, 7, Facing::kSouth, 2, 2), PrimitiveAction::kBackward),
            state_of(7, 7, Facing::kSouth, 2, 2));
}

TEST_F(CleanupDynamicsTest, DifferentialDrivePushesButNeverPulls) {
  EXPECT_EQ(drive.step(state_of(1, 2, Facing::kEast, 2, 2), PrimitiveAction::kForward),
            state_of(2, 2, Facing::kEast, 3, 2));
  EXPECT_EQ(drive.step(state_of(2, 2, Facing::kWest, 1, 2), PrimitiveAction::kForward),
            state_of(2, 2, Facing::kWest, 1, 2));
  // Backing into a block is blocked (no pulling, no pushing backwards).
  EXPECT_EQ(drive.step(state_of(3, 2, Facing::kEast, 2, 2), PrimitiveAction::kBackward),
            state_of(3, 2, Facing::kEast, 2, 2));
  const auto mdp = drive.make_mdp(Level::kL0, parse_goal("L0 agentInRoom agent0 room1"),
                                  initial_state(drive.map()), Heuristic::kNone);
  ASSERT_EQ(mdp->num_actions(), 4);
  EXPECT_EQ(mdp->primitive_of(0), PrimitiveAction::kForward);
  EXPECT_EQ(mdp->primitive_of(3), PrimitiveAction::kTurnRight);
}

TEST_F(CleanupDynamicsTest, StepRejectsStatesThatDoNotFitTheMap) {
  EXPECT_THROW(cardinal.step(state_of(4, 4, Facing::kNorth, 2, 2), PrimitiveAction::kNorth),
               std::invalid_argument);
  WorldState no_blocks = initial_state(cardinal.map());
  no_blocks.blocks.clear();
  EXPECT_THROW(cardinal.step(no_blocks, PrimitiveAction::kNorth), std::invalid_argument);
}

// Breadth-first over L0 keys from the start of a world.
std::size_t count_reachable(const CleanupHierarchy& domain) {
  const auto mdp = domain.make_mdp(Level::kL0, parse_goal("L0 agentInRoom agent0 room1"),
                                   initial_state(domain.map()), Heuristic::kNone);
  std::vector<StateKey> frontier{mdp->initial_state()};
  std::unordered_set<StateKey> seen{mdp->initial_state()};
  std::vector<int> actions;
  std::vector<Outcome> outcomes;
  while (!frontier.empty()) {
    const StateKey state = frontier.back();
    frontier.pop_back();
    mdp->applicable_actions(state, &actions);
    for (const int action : actions) {
      mdp->outcomes(state, action, &outcomes);
      for (const Outcome& outcome : outcomes) {
        if (seen.insert(outcome.next).second) frontier.push_back(outcome.next);
      }
    }
  }
  return seen.size();
}

TEST_F(CleanupDynamicsTest, ReachableStateCountsMatchThePaper) {
  // Spec §1: 4,920 on the paper's map, 147,168 on the doubled one.
  EXPECT_EQ(count_reachable(cardinal), 4920u);
  const CleanupHierarchy large(testing::load_map("cleanup_large"), ActionSet::kCardinal);
  EXPECT_EQ(count_reachable(large), 147168u);
}

}  // namespace
}  // namespace strata
