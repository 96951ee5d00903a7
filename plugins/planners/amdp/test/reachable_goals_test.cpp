// Issue 11 item 1: AMDP must reach every reachable goal. Enumerates every region goal (single
// and conjunctive, L2 and L1) from every agent start cell and every chair cell of the paper's
// map, and from 200 seeded start states of the doubled map. Reachability and the optimum come
// from one breadth-first search per start; BASE (flat BRTDP) is compared on the paper's map.
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <random>

#include "cleanup_fixture.hpp"

namespace strata::planner_test {
namespace {

struct LengthRatios {
  double sum = 0.0;
  double worst = 0.0;
  int count = 0;
  void add(int numerator, int denominator) {
    if (denominator <= 0) return;  // starting in the goal: both plans are empty
    const double ratio = static_cast<double>(numerator) / denominator;
    sum += ratio;
    worst = std::max(worst, ratio);
    ++count;
  }
  std::string describe() const {
    return "mean " + std::to_string(count > 0 ? sum / count : 0.0) + ", worst " +
           std::to_string(worst) + " over " + std::to_string(count) + " plans";
  }
};

struct FloorCounts {
  int reachable = 0;
  int unreachable = 0;
  LengthRatios over_optimum;
  LengthRatios over_base;
};

// Plans every goal from `start` with AMDP (and BASE when given); fails the test where AMDP
// misses a goal the breadth-first search reaches or claims one it cannot.
void check_start(PlanningWorld& world, Planner& amdp, Planner* base, const std::vector<Goal>& goals,
                 const WorldState& start, FloorCounts* counts) {
  const std::vector<int> optimum = shortest_plan_lengths(world.hierarchy(), goals, start);
  for (std::size_t g = 0; g < goals.size(); ++g) {
    const PlanningProblem problem{&world.hierarchy(), goals[g], start, {}};
    const Plan plan = amdp.plan(problem);
    if (optimum[g] < 0) {
      ++counts->unreachable;
      EXPECT_FALSE(plan.solved) << to_string(goals[g]) << " from " << to_string(start)
                                << " is unreachable, yet AMDP returned a plan";
      continue;
    }
    ++counts->reachable;
    if (!plan.solved) {
      ADD_FAILURE() << "AMDP misses reachable " << to_string(goals[g]) << " from "
                    << to_string(start) << " (optimum " << optimum[g]
                    << " steps): " << plan.failure.detail;
      continue;
    }
    EXPECT_EQ(check_plan(world.hierarchy(), goals[g], start, plan), "")
        << to_string(goals[g]) << " from " << to_string(start);
    const int length = static_cast<int>(plan.steps.size());
    counts->over_optimum.add(length, optimum[g]);
    if (base == nullptr) continue;
    const Plan flat = base->plan(problem);
    if (flat.solved) counts->over_base.add(length, static_cast<int>(flat.steps.size()));
  }
}

void report(const std::string& what, const FloorCounts& counts) {
  std::cout << what << ": " << counts.reachable << " reachable goals all reached by AMDP, "
            << counts.unreachable << " unreachable refused; AMDP length / optimum "
            << counts.over_optimum.describe();
  if (counts.over_base.count > 0) {
    std::cout << "; AMDP length / BASE length " << counts.over_base.describe();
  }
  std::cout << "\n";
}

TEST(ReachableGoals, AmdpReachesEveryReachableGoalFromEveryStartOfThePapersMap) {
  PlanningWorld world("cleanup.yaml");
  const auto amdp = world.planner("amdp");
  const auto base = world.planner("base");
  const std::vector<Goal> goals = every_region_goal(world.config().map);
  ASSERT_EQ(goals.size(), 6u + 9u + 10u + 25u - 2u);
  const WorldState initial = world.start();
  FloorCounts agent_starts;
  FloorCounts chair_starts;
  for (const auto& [x, y] : free_cells(world.hierarchy())) {
    WorldState start = initial;
    if (std::make_pair(x, y) != std::make_pair(initial.blocks[0].x, initial.blocks[0].y)) {
      start.agent.x = x;
      start.agent.y = y;
      check_start(world, *amdp, base.get(), goals, start, &agent_starts);
    }
    start = initial;
    if (std::make_pair(x, y) != std::make_pair(initial.agent.x, initial.agent.y)) {
      start.blocks[0] = BlockState{x, y};
      check_start(world, *amdp, base.get(), goals, start, &chair_starts);
    }
  }
  report("paper's map, every agent cell", agent_starts);
  report("paper's map, every chair cell", chair_starts);
  EXPECT_GT(agent_starts.reachable, 1000);
  EXPECT_GT(chair_starts.reachable, 1000);
}

TEST(ReachableGoals, AmdpReachesEveryReachableGoalFrom200SeededStatesOfTheDoubledMap) {
  PlanningWorld world("cleanup_large.yaml");
  const auto amdp = world.planner("amdp");
  const std::vector<Goal> goals = every_region_goal(world.config().map);
  const std::vector<std::pair<int, int>> cells = free_cells(world.hierarchy());
  std::mt19937 random(2017);
  std::uniform_int_distribution<std::size_t> pick_cell(0, cells.size() - 1);
  std::uniform_int_distribution<int> pick_facing(0, 3);
  FloorCounts counts;
#if defined(__SANITIZE_ADDRESS__)
  const int samples = 20;  // sanitizer build: ~10x slower; the release build runs all 200
#else
  const int samples = 200;
#endif
  for (int sample = 0; sample < samples; ++sample) {
    WorldState start = world.start();
    const auto agent = cells[pick_cell(random)];
    std::pair<int, int> block = cells[pick_cell(random)];
    while (block == agent) block = cells[pick_cell(random)];
    start.agent = AgentState{agent.first, agent.second, static_cast<Facing>(pick_facing(random))};
    start.blocks[0] = BlockState{block.first, block.second};
    check_start(world, *amdp, nullptr, goals, start, &counts);
  }
  report("doubled map, " + std::to_string(samples) + " seeded starts", counts);
  // Nearly every region goal is reachable from a random start (48 of 48 in the release run).
  EXPECT_GT(counts.reachable, 40 * samples);
}

}  // namespace
}  // namespace strata::planner_test
