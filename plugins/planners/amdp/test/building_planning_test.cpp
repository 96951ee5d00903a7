// Issue 14: planning in generated buildings of 36 and 100 rooms. AMDP reaches every agent and
// every single-block goal to every room, no longer than BASE where BASE (flat BRTDP on its
// default budget) finishes on the sampled goals, and a two-block conjunction in 36 rooms.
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

void expect_every_room_reached(int rows, int cols, int base_every) {
  BuildingOptions options;
  options.rows = rows;
  options.cols = cols;
  PlanningWorld world(building_world_yaml(options), "building");
  const WorldMap& map = world.config().map;
  const auto amdp = world.planner("amdp");
  const auto base = world.planner("base");
  int reached = 0;
  int compared = 0;
  double worst_ms = 0.0;
  for (std::size_t room = 0; room < map.rooms.size(); ++room) {
    for (const std::string& object : {map.agent.name, map.blocks[0].name}) {
      const Goal goal = region_goal({{object, map.rooms[room].name}}, map);
      SCOPED_TRACE(to_string(goal));
      const PlanningProblem problem{&world.hierarchy(), goal, world.start(), {}};
      const Plan plan = amdp->plan(problem);
      ASSERT_TRUE(plan.solved) << to_string(plan.failure.kind) << ": " << plan.failure.detail;
      EXPECT_EQ(check_plan(world.hierarchy(), goal, world.start(), plan), "");
      ++reached;
      worst_ms = std::max(worst_ms, plan.stats.plan_ms);
      if (room % base_every != 0 || object != map.agent.name) continue;
      const Plan flat = base->plan(problem);
      if (!flat.solved) continue;
      ++compared;
      EXPECT_LE(plan.steps.size(), flat.steps.size());
    }
  }
  std::cout << rows * cols << " rooms: " << reached << " goals reached by AMDP (slowest "
            << worst_ms << " ms), " << compared << " compared with BASE\n";
}

TEST(BuildingPlanning, AmdpReachesEveryRoomWithTheAgentAndTheChairIn36Rooms) {
  expect_every_room_reached(6, 6, 7);
}

TEST(BuildingPlanning, AmdpReachesEveryRoomWithTheAgentAndTheChairIn100Rooms) {
  expect_every_room_reached(10, 10, 33);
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
