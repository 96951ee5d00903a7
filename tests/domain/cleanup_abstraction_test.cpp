// Abstraction maps L0 -> L1 -> L2, adjacency, L1/L2 action applicability and subtask goals.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <unordered_map>

#include "domain_test_support.hpp"
#include "strata/runtime/building_world.hpp"

namespace strata {
namespace {

using testing::state_of;

std::set<std::string> applicable_names(const LevelMdp& mdp, StateKey state) {
  std::vector<int> actions;
  mdp.applicable_actions(state, &actions);
  std::set<std::string> names;
  for (const int action : actions) names.insert(mdp.action_name(action));
  return names;
}

class CleanupAbstractionTest : public ::testing::Test {
 protected:
  CleanupHierarchy domain{testing::load_map("cleanup"), ActionSet::kCardinal};
  const Goal any_l2 = parse_goal("L2 blockInRegion block0 room2");
  const Goal any_l1 = parse_goal("L1 agentInRegion agent0 door1");
};

TEST_F(CleanupAbstractionTest, RegionsOfCells) {
  EXPECT_EQ(domain.region_of(6, 4), (Region{Region::Kind::kDoor, 0}));
  EXPECT_EQ(domain.region_of(2, 4), (Region{Region::Kind::kDoor, 1}));
  EXPECT_EQ(domain.region_of(6, 3), (Region{Region::Kind::kRoom, 0}));
  EXPECT_EQ(domain.region_of(2, 6), (Region{Region::Kind::kRoom, 1}));
  EXPECT_EQ(domain.region_of(6, 6), (Region{Region::Kind::kRoom, 2}));
  EXPECT_FALSE(domain.region_of(4, 4).has_value());
  EXPECT_FALSE(domain.region_of(0, 2).has_value());
  EXPECT_EQ(domain.room_of(6, 3), 0);
  EXPECT_FALSE(domain.room_of(6, 4).has_value());
  EXPECT_EQ(domain.region_name(Region{Region::Kind::kDoor, 0}), "door0");
  EXPECT_EQ(domain.region_name(Region{Region::Kind::kRoom, 2}), "room2");
}

TEST_F(CleanupAbstractionTest, AdjacencyOfThePapersMap) {
  // red - door0 - blue, red - door1 - green.
  EXPECT_EQ(domain.rooms_of_door(0), (std::vector<int>{0, 2}));
  EXPECT_EQ(domain.rooms_of_door(1), (std::vector<int>{0, 1}));
  EXPECT_EQ(domain.doors_of_room(0), (std::vector<int>{0, 1}));
  EXPECT_EQ(domain.doors_of_room(1), (std::vector<int>{1}));
  EXPECT_EQ(domain.doors_of_room(2), (std::vector<int>{0}));
}

TEST_F(CleanupAbstractionTest, L1StatesAreRegions) {
  const auto l1 =
      domain.make_mdp(Level::kL1, any_l2, initial_state(domain.map()), Heuristic::kNone);
  EXPECT_EQ(l1->state_name(l1->initial_state()), "agent0 in room2; block0 in room0");
  const StateKey in_door = l1->key_of(state_of(6, 4, Facing::kNorth, 2, 2));
  EXPECT_EQ(l1->state_name(in_door), "agent0 in door0; block0 in room0");
  const StateKey below_door = l1->key_of(state_of(6, 3, Facing::kNorth, 2, 4));
  EXPECT_EQ(l1->state_name(below_door), "agent0 in room0; block0 in door1");
  EXPECT_THROW(l1->world_state_of(in_door), std::logic_error);
  EXPECT_THROW(l1->primitive_of(0), std::logic_error);
}

TEST_F(CleanupAbstractionTest, L2StatesAreRoomsAndDoorsMapDeterministically) {
  const auto l2 =
      domain.make_mdp(Level::kL2, any_l2, initial_state(domain.map()), Heuristic::kNone);
  EXPECT_EQ(l2->state_name(l2->initial_state()), "agent0 in room2; block0 in room0");
  // In a door: the connected room the agent faces, else the first connected room.
  EXPECT_EQ(l2->state_name(l2->key_of(state_of(6, 4, Facing::kNorth, 2, 2))),
            "agent0 in room2; block0 in room0");
  EXPECT_EQ(l2->state_name(l2->key_of(state_of(6, 4, Facing::kSouth, 2, 2))),
            "agent0 in room0; block0 in room0");
  EXPECT_EQ(l2->state_name(l2->key_of(state_of(6, 4, Facing::kEast, 2, 2))),
            "agent0 in room0; block0 in room0");
  // A block in a door counts as in the agent's room when that room connects to the door.
  EXPECT_EQ(l2->state_name(l2->key_of(state_of(6, 6, Facing::kSouth, 6, 4))),
            "agent0 in room2; block0 in room2");
  EXPECT_EQ(l2->state_name(l2->key_of(state_of(2, 6, Facing::kSouth, 6, 4))),
            "agent0 in room1; block0 in room0");
}

TEST_F(CleanupAbstractionTest, L1ApplicabilityFollowsAdjacency) {
  const auto l1 =
      domain.make_mdp(Level::kL1, any_l2, initial_state(domain.map()), Heuristic::kNone);
  // Agent in blue, block in red: only the blue room's door.
  EXPECT_EQ(applicable_names(*l1, l1->initial_state()),
            (std::set<std::string>{"agentToDoor(door0)"}));
  // Agent in door0: either connected room.
  EXPECT_EQ(applicable_names(*l1, l1->key_of(state_of(6, 4, Facing::kSouth, 2, 2))),
            (std::set<std::string>{"agentToRoom(room0)", "agentToRoom(room2)"}));
  // Agent with the block in red: both red doors, for itself and for the block.
  EXPECT_EQ(applicable_names(*l1, l1->key_of(state_of(6, 3, Facing::kSouth, 2, 2))),
            (std::set<std::string>{"agentToDoor(door0)", "agentToDoor(door1)",
                                   "blockToDoor(block0, door0)", "blockToDoor(block0, door1)"}));
  // Block in door1, agent in the red room (connected to door1): the block can enter either room.
  EXPECT_EQ(applicable_names(*l1, l1->key_of(state_of(6, 3, Facing::kSouth, 2, 4))),
            (std::set<std::string>{"agentToDoor(door0)", "agentToDoor(door1)",
                                   "blockToRoom(block0, room0)", "blockToRoom(block0, room1)"}));
  // Block in door1, agent in blue (not connected to door1): no block action.
  EXPECT_EQ(applicable_names(*l1, l1->key_of(state_of(6, 6, Facing::kSouth, 2, 4))),
            (std::set<std::string>{"agentToDoor(door0)"}));
}

TEST_F(CleanupAbstractionTest, L1TransitionsAreTheAbstractModel) {
  const auto l1 =
      domain.make_mdp(Level::kL1, any_l2, initial_state(domain.map()), Heuristic::kNone);
  std::vector<int> actions;
  std::vector<Outcome> outcomes;
  const auto take = [&](StateKey state, const std::string& name) {
    l1->applicable_actions(state, &actions);
    for (const int action : actions) {
      if (l1->action_name(action) == name) {
        l1->outcomes(state, action, &outcomes);
        EXPECT_EQ(outcomes.size(), 1u);
        EXPECT_DOUBLE_EQ(outcomes[0].probability, 1.0);
        return outcomes[0];
      }
    }
    ADD_FAILURE() << name << " is not applicable in " << l1->state_name(state);
    return Outcome{};
  };
  const StateKey with_block = l1->key_of(state_of(6, 3, Facing::kSouth, 2, 2));
  const Outcome to_door = take(with_block, "blockToDoor(block0, door0)");
  // After blockToDoor the agent is in the room the block came from.
  EXPECT_EQ(l1->state_name(to_door.next), "agent0 in room0; block0 in door0");
  EXPECT_EQ(to_door.reward, 0.0);
  const Outcome to_room = take(to_door.next, "blockToRoom(block0, room2)");
  // After blockToRoom the agent is in the door the block came from; the L2 goal holds.
  EXPECT_EQ(l1->state_name(to_room.next), "agent0 in door0; block0 in room2");
  EXPECT_EQ(to_room.reward, 1.0);
  EXPECT_TRUE(l1->is_terminal(to_room.next));
  EXPECT_FALSE(l1->is_terminal(l1->initial_state()));
  EXPECT_DOUBLE_EQ(l1->upper_bound(l1->initial_state()), 1.0);
  EXPECT_DOUBLE_EQ(l1->lower_bound(l1->initial_state()), 0.0);
}

TEST_F(CleanupAbstractionTest, L2BlockToRoomNeedsAdjacencyAndTheAgent) {
  // The original's bug (L2 blockToRoom always applicable) is not copied.
  const auto l2 =
      domain.make_mdp(Level::kL2, any_l2, initial_state(domain.map()), Heuristic::kNone);
  EXPECT_EQ(applicable_names(*l2, l2->initial_state()),
            (std::set<std::string>{"agentToRoom(room0)"}));
  // Agent and block in red: the block can go to green or blue; the agent too.
  EXPECT_EQ(applicable_names(*l2, l2->key_of(state_of(6, 3, Facing::kSouth, 2, 2))),
            (std::set<std::string>{"agentToRoom(room1)", "agentToRoom(room2)",
                                   "blockToRoom(block0, room1)", "blockToRoom(block0, room2)"}));
  // Agent and block in green: green connects only to red.
  EXPECT_EQ(applicable_names(*l2, l2->key_of(state_of(1, 6, Facing::kSouth, 2, 6))),
            (std::set<std::string>{"agentToRoom(room0)", "blockToRoom(block0, room0)"}));
  std::vector<Outcome> outcomes;
  const StateKey together = l2->key_of(state_of(6, 3, Facing::kSouth, 2, 2));
  std::vector<int> actions;
  l2->applicable_actions(together, &actions);
  for (const int action : actions) {
    if (l2->action_name(action) != "blockToRoom(block0, room2)") continue;
    l2->outcomes(together, action, &outcomes);
    EXPECT_EQ(l2->state_name(outcomes.at(0).next), "agent0 in room2; block0 in room2");
    EXPECT_EQ(outcomes.at(0).reward, 1.0);
  }
}

TEST_F(CleanupAbstractionTest, SubtaskGoalsAreTheAbstractEffects) {
  const auto l2 =
      domain.make_mdp(Level::kL2, any_l2, initial_state(domain.map()), Heuristic::kNone);
  const auto l1 =
      domain.make_mdp(Level::kL1, any_l1, initial_state(domain.map()), Heuristic::kNone);
  const auto goal_of = [&](const LevelMdp& mdp, const std::string& name) {
    for (int action = 0; action < mdp.num_actions(); ++action) {
      if (mdp.action_name(action) == name)
        return to_string(domain.subtask_goal(mdp, mdp.initial_state(), action));
    }
    return std::string("no action ") + name;
  };
  EXPECT_EQ(goal_of(*l2, "blockToRoom(block0, room1)"), "L2 blockInRegion block0 room1");
  EXPECT_EQ(goal_of(*l2, "agentToRoom(room0)"), "L2 agentInRegion agent0 room0");
  EXPECT_EQ(goal_of(*l1, "agentToDoor(door0)"), "L1 agentInRegion agent0 door0");
  EXPECT_EQ(goal_of(*l1, "blockToRoom(block0, room2)"), "L1 blockInRegion block0 room2");
  EXPECT_EQ(goal_of(*l1, "blockToDoor(block0, door1)"), "L1 blockInRegion block0 door1");
  const auto l0 =
      domain.make_mdp(Level::kL0, any_l1, initial_state(domain.map()), Heuristic::kNone);
  EXPECT_THROW(domain.subtask_goal(*l0, l0->initial_state(), 0), std::invalid_argument);
  EXPECT_THROW(domain.subtask_goal(*l1, l1->initial_state(), l1->num_actions()), std::out_of_range);
}

TEST_F(CleanupAbstractionTest, SubtaskGoalsChainIntoAnOptimalPlan) {
  // The paper's "take the chair to the blue room" decomposed by hand the way AMDP does it:
  // L2 agentToRoom(room0), blockToRoom(block0, room2); each solved below by breadth-first search.
  // The concatenated L0 plan must be as short as the flat optimum.
  const auto shortest = [&](const LevelMdp& mdp, StateKey from, std::vector<StateKey>* path) {
    std::vector<StateKey> frontier{from};
    std::unordered_map<StateKey, StateKey> parent{{from, from}};
    std::vector<int> actions;
    std::vector<Outcome> outcomes;
    for (std::size_t i = 0; i < frontier.size(); ++i) {
      const StateKey state = frontier[i];
      if (mdp.is_terminal(state)) {
        path->clear();
        for (StateKey s = state; s != from; s = parent.at(s)) path->push_back(s);
        std::reverse(path->begin(), path->end());
        return true;
      }
      mdp.applicable_actions(state, &actions);
      for (const int action : actions) {
        mdp.outcomes(state, action, &outcomes);
        if (parent.emplace(outcomes[0].next, state).second) frontier.push_back(outcomes[0].next);
      }
    }
    return false;
  };
  const WorldState start = initial_state(domain.map());
  const auto flat = domain.make_mdp(Level::kL0, any_l2, start, Heuristic::kNone);
  std::vector<StateKey> flat_path;
  ASSERT_TRUE(shortest(*flat, flat->initial_state(), &flat_path));

  // Top-down: L2 plan, each L2 action solved at L1, each L1 action at L0.
  const auto l2 = domain.make_mdp(Level::kL2, any_l2, start, Heuristic::kNone);
  std::vector<StateKey> l2_path;
  ASSERT_TRUE(shortest(*l2, l2->initial_state(), &l2_path));
  WorldState world = start;
  std::size_t primitive_steps = 0;
  std::vector<int> actions;
  std::vector<Outcome> outcomes;
  const auto action_between = [&](const LevelMdp& mdp, StateKey from, StateKey to) {
    mdp.applicable_actions(from, &actions);
    for (const int action : actions) {
      mdp.outcomes(from, action, &outcomes);
      if (outcomes[0].next == to) return action;
    }
    return -1;
  };
  StateKey l2_state = l2->initial_state();
  for (const StateKey l2_next : l2_path) {
    const Goal l2_subgoal =
        domain.subtask_goal(*l2, l2_state, action_between(*l2, l2_state, l2_next));
    const auto l1 = domain.make_mdp(Level::kL1, l2_subgoal, world, Heuristic::kNone);
    std::vector<StateKey> l1_path;
    ASSERT_TRUE(shortest(*l1, l1->initial_state(), &l1_path));
    StateKey l1_state = l1->initial_state();
    for (const StateKey l1_next : l1_path) {
      const Goal l1_subgoal =
          domain.subtask_goal(*l1, l1_state, action_between(*l1, l1_state, l1_next));
      const auto l0 = domain.make_mdp(Level::kL0, l1_subgoal, world, Heuristic::kNone);
      std::vector<StateKey> l0_path;
      ASSERT_TRUE(shortest(*l0, l0->initial_state(), &l0_path)) << to_string(l1_subgoal);
      primitive_steps += l0_path.size();
      if (!l0_path.empty()) world = l0->world_state_of(l0_path.back());
      l1_state = l1->key_of(world);
      EXPECT_EQ(l1_state, l1_next)
          << "L0 result disagrees with the L1 model after " << to_string(l1_subgoal);
    }
    l2_state = l2->key_of(world);
    EXPECT_EQ(l2_state, l2_next);
  }
  EXPECT_TRUE(domain.holds(any_l2, world));
  EXPECT_EQ(primitive_steps, flat_path.size());
}

TEST_F(CleanupAbstractionTest, AnL0SubtaskEndsWhereTheAgentLeavesItsRegion) {
  // Doubled map: door0 (12,8) and door1 (4,8) both open onto the red room's top wall. From just
  // below door0, "agent in door1" is 9 steps inside the red room; stepping back into door0 leaves
  // the L1 state the subtask was called in, which ends it with value 0.
  const CleanupHierarchy large(testing::load_map("cleanup_large"), ActionSet::kCardinal);
  const Goal to_door1 = parse_goal("L1 agentInRegion agent0 door1");
  const WorldState below_door0 = state_of(12, 7, Facing::kSouth, 4, 4);
  const auto subtask =
      large.make_subtask_mdp(Level::kL0, to_door1, below_door0, Heuristic::kManhattan);
  const auto whole = large.make_mdp(Level::kL0, to_door1, below_door0, Heuristic::kManhattan);
  const StateKey in_door0 = subtask->key_of(state_of(12, 8, Facing::kNorth, 4, 4));
  const StateKey in_door1 = subtask->key_of(state_of(4, 8, Facing::kNorth, 4, 4));
  const StateKey in_room = subtask->key_of(state_of(8, 7, Facing::kWest, 4, 4));
  EXPECT_TRUE(subtask->is_terminal(in_door0));
  EXPECT_DOUBLE_EQ(subtask->upper_bound(in_door0), 0.0);
  EXPECT_FALSE(whole->is_terminal(in_door0));
  EXPECT_GT(whole->upper_bound(in_door0), 0.9);
  EXPECT_TRUE(subtask->is_terminal(in_door1));
  EXPECT_FALSE(subtask->is_terminal(in_room));
  // Entering door0 pays nothing; entering door1 pays the goal's reward.
  std::vector<Outcome> outcomes;
  const int north = 0;
  ASSERT_EQ(subtask->action_name(north), "north");
  subtask->outcomes(subtask->initial_state(), north, &outcomes);
  ASSERT_EQ(outcomes.size(), 1u);
  EXPECT_EQ(outcomes[0].next, in_door0);
  EXPECT_DOUBLE_EQ(outcomes[0].reward, 0.0);
  subtask->outcomes(subtask->key_of(state_of(4, 7, Facing::kWest, 4, 4)), north, &outcomes);
  EXPECT_EQ(outcomes[0].next, in_door1);
  EXPECT_DOUBLE_EQ(outcomes[0].reward, 1.0);
  // Above L0 a subtask MDP is the level's ordinary MDP.
  const WorldState start = initial_state(large.map());
  const auto l1_subtask = large.make_subtask_mdp(
      Level::kL1, parse_goal("L1 agentInRegion agent0 room1"), start, Heuristic::kNone);
  const auto l1_whole = large.make_mdp(Level::kL1, parse_goal("L1 agentInRegion agent0 room1"),
                                       start, Heuristic::kNone);
  EXPECT_EQ(applicable_names(*l1_subtask, l1_subtask->initial_state()),
            applicable_names(*l1_whole, l1_whole->initial_state()));
  EXPECT_FALSE(l1_subtask->is_terminal(l1_subtask->key_of(below_door0)));
}

TEST_F(CleanupAbstractionTest, FourRoomsAdjacencyAndL2Moves) {
  const CleanupHierarchy four(testing::load_map("four_rooms"), ActionSet::kCardinal);
  EXPECT_EQ(four.rooms_of_door(0), (std::vector<int>{0, 1}));
  EXPECT_EQ(four.rooms_of_door(1), (std::vector<int>{1, 2}));
  EXPECT_EQ(four.rooms_of_door(2), (std::vector<int>{2, 3}));
  EXPECT_EQ(four.rooms_of_door(3), (std::vector<int>{0, 3}));
  const WorldState start = initial_state(four.map());
  const auto l2 = four.make_mdp(Level::kL2, parse_goal("L2 blockInRegion block1 room0"), start,
                                Heuristic::kNone);
  // The agent starts in yellow (room3), which touches red and blue but not green.
  EXPECT_EQ(applicable_names(*l2, l2->initial_state()),
            (std::set<std::string>{"agentToRoom(room0)", "agentToRoom(room2)"}));
  EXPECT_EQ(l2->num_actions(), 4 + 2 * 4);
}

// States reachable from the initial state (terminal states counted, not expanded).
std::size_t reachable_states(const LevelMdp& mdp) {
  std::vector<StateKey> frontier{mdp.initial_state()};
  std::set<StateKey> seen{mdp.initial_state()};
  std::vector<int> actions;
  std::vector<Outcome> outcomes;
  for (std::size_t i = 0; i < frontier.size(); ++i) {
    if (mdp.is_terminal(frontier[i])) continue;
    mdp.applicable_actions(frontier[i], &actions);
    for (const int action : actions) {
      mdp.outcomes(frontier[i], action, &outcomes);
      for (const Outcome& outcome : outcomes) {
        if (seen.insert(outcome.next).second) frontier.push_back(outcome.next);
      }
    }
  }
  return seen.size();
}

// Issue 14 item 2: in a 16-room building with three blocks, an abstract MDP holds the agent
// and the blocks its goal names (plus, at L1, any block standing in a door), not all of them.
TEST(CleanupAbstractionScale, AbstractStatesHoldOnlyTheBlocksTheGoalNames) {
  BuildingOptions options;
  options.rows = 4;
  options.cols = 4;
  options.blocks = 3;
  const WorldMap map = parse_world_config(building_world_yaml(options), "building", nullptr).map;
  const CleanupHierarchy building(map, ActionSet::kCardinal);
  const WorldState start = initial_state(map);
  const auto agent_l2 = building.make_mdp(Level::kL2, parse_goal("L2 agentInRegion agent0 room15"),
                                          start, Heuristic::kNone);
  EXPECT_EQ(agent_l2->state_name(agent_l2->initial_state()), "agent0 in room0");
  EXPECT_EQ(reachable_states(*agent_l2), 16u);  // the agent's room is the whole state
  const auto agent_l1 = building.make_mdp(Level::kL1, parse_goal("L2 agentInRegion agent0 room15"),
                                          start, Heuristic::kNone);
  EXPECT_EQ(reachable_states(*agent_l1), map.rooms.size() + map.doors.size());
  const auto block_l2 = building.make_mdp(Level::kL2, parse_goal("L2 blockInRegion block1 room15"),
                                          start, Heuristic::kNone);
  EXPECT_EQ(block_l2->state_name(block_l2->initial_state()), "agent0 in room0; block1 in room1");
  EXPECT_GT(reachable_states(*block_l2), 16u);
  EXPECT_LE(reachable_states(*block_l2), 16u * 16u);
  const auto both_l2 = building.make_mdp(
      Level::kL2, parse_goal("L2 blockInRegion block1 room15 blockInRegion block2 room14"), start,
      Heuristic::kNone);
  EXPECT_EQ(both_l2->state_name(both_l2->initial_state()),
            "agent0 in room0; block1 in room1; block2 in room2");

  // block0 moved into door0 (room0's east wall): at L1 it is in the way, so it is tracked.
  WorldState blocked = start;
  blocked.blocks[0] = BlockState{map.doors[0].bounds.left, map.doors[0].bounds.top};
  const auto around_l1 = building.make_mdp(Level::kL1, parse_goal("L2 agentInRegion agent0 room1"),
                                           blocked, Heuristic::kNone);
  EXPECT_EQ(around_l1->state_name(around_l1->initial_state()), "agent0 in room0; block0 in door0");
  const auto around_l2 = building.make_mdp(Level::kL2, parse_goal("L2 agentInRegion agent0 room1"),
                                           blocked, Heuristic::kNone);
  EXPECT_EQ(around_l2->state_name(around_l2->initial_state()), "agent0 in room0");
}

}  // namespace
}  // namespace strata
