// Issue 14: planning in generated buildings of 36 and 100 rooms. AMDP reaches every agent and
// every single-block goal to every room, no longer than BASE where BASE (flat BRTDP on its
// default budget) finishes on the sampled goals; conjunctions of the agent and two or three
// blocks; goals that leave other blocks out of the abstract states still move around them.
#include <gtest/gtest.h>

#include <iostream>

#include "cleanup_fixture.hpp"
#include "strata/runtime/building_world.hpp"

namespace strata::planner_test {
namespace {

Goal region_goal(const std::vector<std::pair<std::string, std::string>>& objects_and_rooms,
                 const WorldMap& map) {
  Goal goal{Level::kL2, {}};
  for (const auto& [object, room] : objects_and_rooms) {
    GoalAtom atom;
    atom.predicate =
        object == map.agent.name ? Predicate::kAgentInRegion : Predicate::kBlockInRegion;
    atom.object = object;
    atom.region = room;
    goal.atoms.push_back(atom);
  }
  return goal;
}

// AMDP plans the agent and the chair to every room of a rows x cols building; each plan
// replays. BASE (flat BRTDP on its default 10.24M backups) plans the agent to the rooms
// `agent_base` picks and the chair to those `chair_base` picks (it takes about a second a goal
// from 36 rooms on, and runs out of budget on the far rooms of 64 and more); where it finishes,
// AMDP's plan is no longer than BASE's. With `optimum`, every AMDP plan must be as short as the
// breadth-first optimum (agent x block x facing), which no BASE plan can beat.
template <typename PicksAgent, typename PicksChair>
void expect_every_room_reached(int rows, int cols, const PicksAgent& agent_base,
                               const PicksChair& chair_base, bool optimum = false) {
  BuildingOptions options;
  options.rows = rows;
  options.cols = cols;
  PlanningWorld world(building_world_yaml(options), "building");
  const WorldMap& map = world.config().map;
  const auto amdp = world.planner("amdp");
  const auto base = world.planner("base");
  std::vector<Goal> goals;
  for (const RoomSpec& room : map.rooms) {
    for (const std::string& object : {map.agent.name, map.blocks[0].name}) {
      goals.push_back(region_goal({{object, room.name}}, map));
    }
  }
  const std::vector<int> shortest =
      optimum ? shortest_plan_lengths(world.hierarchy(), goals, world.start()) : std::vector<int>{};
  int compared = 0;
  double worst_ms = 0.0;
  for (std::size_t g = 0; g < goals.size(); ++g) {
    const Goal& goal = goals[g];
    const int room = static_cast<int>(g / 2);
    const bool agent = g % 2 == 0;
    SCOPED_TRACE(to_string(goal));
    const PlanningProblem problem{&world.hierarchy(), goal, world.start(), {}};
    const Plan plan = amdp->plan(problem);
    ASSERT_TRUE(plan.solved) << to_string(plan.failure.kind) << ": " << plan.failure.detail;
    EXPECT_EQ(check_plan(world.hierarchy(), goal, world.start(), plan), "");
    worst_ms = std::max(worst_ms, plan.stats.plan_ms);
    if (optimum) {
      EXPECT_EQ(static_cast<int>(plan.steps.size()), shortest[g]) << "breadth-first optimum";
    }
    if (!(agent ? agent_base(room) : chair_base(room))) continue;
    const Plan flat = base->plan(problem);
    if (!flat.solved) continue;
    ++compared;
    EXPECT_LE(plan.steps.size(), flat.steps.size());
  }
  std::cout << rows * cols << " rooms: " << goals.size() << " goals reached by AMDP (slowest "
            << worst_ms << " ms), " << compared << " compared with BASE"
            << (optimum ? ", each as short as the breadth-first optimum" : "") << "\n";
}

// Where BASE is quick (4 to 16 rooms; 4 and 9 in the sanitizer build), it plans every goal
// too, and every plan is optimal: the tie-breaking of the abstract levels once made
// the chair's plan to the far room 16 steps against BASE's 12 in 4 rooms, 36 against 32 in 16.
TEST(BuildingPlanning, AmdpIsNoLongerThanBaseToEveryRoomOfTheSmallBuildings) {
#if defined(__SANITIZE_ADDRESS__)
  const std::vector<int> sides{2, 3};
#else
  const std::vector<int> sides{2, 3, 4};
#endif
  const auto every = [](int) { return true; };
  for (const int side : sides) expect_every_room_reached(side, side, every, every, true);
}

// The chair to the far room of 4 rooms: both abstract routes (east then north, north then
// east) are two rooms long, but the chair starts in line with the north door only. Planned once
// (the paper's AMDP, abstract_ties: first) the plan goes east and takes 16 steps; with the ties
// broken both ways (the default) it takes the optimal 12 and the trace says which run won.
TEST(BuildingPlanning, TiesBrokenBothWaysFindTheShorterRouteForTheChair) {
  BuildingOptions options;
  options.rows = 2;
  options.cols = 2;
  PlanningWorld world(building_world_yaml(options), "building");
  const WorldMap& map = world.config().map;
  const Goal goal = region_goal({{map.blocks[0].name, map.rooms.back().name}}, map);
  PlanningProblem problem{&world.hierarchy(), goal, world.start(), {}};
  problem.with_trace = true;
  const Plan once =
      world.planner_plugin("amdp", {{"abstract_ties", std::string("first")}})->plan(problem);
  const Plan both = world.planner("amdp")->plan(problem);
  ASSERT_TRUE(once.solved) << once.failure.detail;
  ASSERT_TRUE(both.solved) << both.failure.detail;
  EXPECT_EQ(check_plan(world.hierarchy(), goal, world.start(), once), "");
  EXPECT_EQ(check_plan(world.hierarchy(), goal, world.start(), both), "");
  const int optimum = shortest_plan_length(world.hierarchy(), goal, world.start());
  EXPECT_EQ(optimum, 12);
  EXPECT_GT(once.steps.size(), both.steps.size());
  EXPECT_EQ(static_cast<int>(both.steps.size()), optimum);
  ASSERT_FALSE(both.trace.empty());
  EXPECT_EQ(both.trace.back(),
            "ties broken both ways: kept the second plan (highest action index)");
  EXPECT_GT(both.stats.subtasks, once.stats.subtasks);  // the work of both runs is counted
}

// BASE only on a sample here (about a second a goal): the agent to every 14th room, the chair
// to every 14th from the 7th and to the far room (where the tie-breaking mattered: 56 steps
// against BASE's 54). Instead every plan must be optimal (a breadth-first search over 1.6 M
// states, ~5 s; left out of the sanitizer build), so no BASE plan is shorter.
TEST(BuildingPlanning, AmdpReachesEveryRoomWithTheAgentAndTheChairIn36Rooms) {
#if defined(__SANITIZE_ADDRESS__)
  const bool optimum = false;
#else
  const bool optimum = true;
#endif
  expect_every_room_reached(
      6, 6, [](int room) { return room % 14 == 0; },
      [](int room) { return room % 14 == 7 || room == 35; }, optimum);
}

// BASE runs out of its budget on the far rooms here, so it plans the agent and the chair to
// rooms 33 and 66 only.
TEST(BuildingPlanning, AmdpReachesEveryRoomWithTheAgentAndTheChairIn100Rooms) {
  const auto sample = [](int room) { return room == 33 || room == 66; };
  expect_every_room_reached(10, 10, sample, sample);
}

// The agent and every block (the other blocks untracked at L1/L2) to every `every`-th room.
TEST(BuildingPlanning, InAThreeBlockBuildingEachObjectAloneReachesTheSampledRooms) {
  BuildingOptions options;
  options.rows = 6;
  options.cols = 6;
  options.blocks = 3;
#if defined(__SANITIZE_ADDRESS__)
  const int every = 7;  // sanitizer build: ~10x slower; the release build plans every room
#else
  const int every = 1;
#endif
  PlanningWorld world(building_world_yaml(options), "building");
  const WorldMap& map = world.config().map;
  const auto amdp = world.planner("amdp");
  int reached = 0;
  for (std::size_t room = 0; room < map.rooms.size(); room += every) {
    std::vector<std::string> objects{map.agent.name};
    for (const BlockSpec& block : map.blocks) objects.push_back(block.name);
    for (const std::string& object : objects) {
      const Goal goal = region_goal({{object, map.rooms[room].name}}, map);
      SCOPED_TRACE(to_string(goal));
      const Plan plan = amdp->plan(PlanningProblem{&world.hierarchy(), goal, world.start(), {}});
      ASSERT_TRUE(plan.solved) << to_string(plan.failure.kind) << ": " << plan.failure.detail;
      EXPECT_EQ(check_plan(world.hierarchy(), goal, world.start(), plan), "");
      ++reached;
    }
  }
  std::cout << "36 rooms, 3 blocks: " << reached << " single-object goals reached\n";
}

// A block the goal does not name stands in the door the shortest way would take: the plan
// goes round it or pushes it, replays exactly, and stays close to the breadth-first optimum.
TEST(BuildingPlanning, ABlockTheGoalDoesNotNameIsStillAnObstacleOnTheGrid) {
  BuildingOptions options;
  options.rows = 3;
  options.cols = 3;
  options.blocks = 2;
  PlanningWorld world(building_world_yaml(options), "building");
  const WorldMap& map = world.config().map;
  WorldState start = world.start();
  // door0 is in room0's east wall, at (5, 2); block1 starts in room1, just beyond it.
  ASSERT_EQ(map.doors[0].bounds.left, kBuildingRoomCells + 1);
  start.blocks[1] = BlockState{map.doors[0].bounds.left, map.doors[0].bounds.top};
  ASSERT_EQ(world.hierarchy().region_of(start.blocks[1].x, start.blocks[1].y),
            (Region{Region::Kind::kDoor, 0}));
  const auto amdp = world.planner("amdp");
  for (const std::string& object : {map.agent.name, map.blocks[0].name}) {
    const Goal goal = region_goal({{object, map.rooms[1].name}}, map);
    SCOPED_TRACE(to_string(goal));
    const Plan plan = amdp->plan(PlanningProblem{&world.hierarchy(), goal, start, {}});
    ASSERT_TRUE(plan.solved) << to_string(plan.failure.kind) << ": " << plan.failure.detail;
    EXPECT_EQ(check_plan(world.hierarchy(), goal, start, plan), "");
    const int optimal = shortest_plan_length(world.hierarchy(), goal, start);
    ASSERT_GT(optimal, 0);
    EXPECT_LE(static_cast<double>(plan.steps.size()), 1.5 * optimal) << "optimum " << optimal;
  }
}

// The bench's conjunctions: the agent and block0 to the far room, block b to the b-th room
// before it; and all blocks with the agent into one room.
std::vector<Goal> conjunctions(const WorldMap& map) {
  const std::size_t rooms = map.rooms.size();
  std::vector<std::pair<std::string, std::string>> spread{{map.agent.name, map.rooms.back().name}};
  std::vector<std::pair<std::string, std::string>> together{
      {map.agent.name, map.rooms[rooms / 2].name}};
  for (std::size_t b = 0; b < map.blocks.size(); ++b) {
    spread.emplace_back(map.blocks[b].name, map.rooms[rooms - 1 - b].name);
    together.emplace_back(map.blocks[b].name, map.rooms[rooms / 2].name);
  }
  return {region_goal(spread, map), region_goal(together, map)};
}

void expect_conjunctions_reached(int side, int blocks) {
  BuildingOptions options;
  options.rows = side;
  options.cols = side;
  options.blocks = blocks;
  PlanningWorld world(building_world_yaml(options), "building");
  const auto amdp = world.planner("amdp");
  for (const Goal& goal : conjunctions(world.config().map)) {
    SCOPED_TRACE(to_string(goal));
    const Plan plan = amdp->plan(PlanningProblem{&world.hierarchy(), goal, world.start(), {}});
    ASSERT_TRUE(plan.solved) << to_string(plan.failure.kind) << ": " << plan.failure.detail;
    EXPECT_EQ(check_plan(world.hierarchy(), goal, world.start(), plan), "");
    std::cout << side * side << " rooms, " << blocks << " blocks: " << plan.steps.size()
              << " steps in " << plan.stats.plan_ms << " ms\n";
  }
}

TEST(BuildingPlanning, ThreeBlockConjunctionsAreReachedIn36Rooms) {
  expect_conjunctions_reached(6, 3);
}

TEST(BuildingPlanning, ThreeBlockConjunctionsAreReachedIn100Rooms) {
  expect_conjunctions_reached(10, 3);
}

TEST(BuildingPlanning, TwoBlockConjunctionsAreReachedIn100Rooms) {
  expect_conjunctions_reached(10, 2);
}

TEST(BuildingPlanning, ATwoBlockConjunctionIsReachedIn36Rooms) {
  BuildingOptions options;
  options.rows = 6;
  options.cols = 6;
  options.blocks = 2;
  PlanningWorld world(building_world_yaml(options), "building");
  const WorldMap& map = world.config().map;
  const std::string far_room = map.rooms.back().name;
  const Goal goal = region_goal({{map.agent.name, far_room},
                                 {map.blocks[0].name, far_room},
                                 {map.blocks[1].name, map.rooms[map.rooms.size() - 2].name}},
                                map);
  const Plan plan =
      world.planner("amdp")->plan(PlanningProblem{&world.hierarchy(), goal, world.start(), {}});
  ASSERT_TRUE(plan.solved) << to_string(plan.failure.kind) << ": " << plan.failure.detail;
  EXPECT_EQ(check_plan(world.hierarchy(), goal, world.start(), plan), "");
  std::cout << "36 rooms, 2 blocks: " << plan.steps.size() << " steps in " << plan.stats.plan_ms
            << " ms\n";
}

}  // namespace
}  // namespace strata::planner_test
