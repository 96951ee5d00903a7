// Every planner of the shipped worlds (amdp, nh, base) reaches every attested goal with a plan
// as short as breadth-first search finds, on the paper's map and on the doubled one.
#include <gtest/gtest.h>

#include <algorithm>

#include "cleanup_fixture.hpp"

namespace strata::planner_test {
namespace {

void expect_optimal_plans(const std::string& world_name) {
  PlanningWorld world(world_name);
  const std::vector<std::string> ids = {"amdp", "nh", "base"};
  std::vector<PluginPtr<Planner>> planners;
  for (const std::string& id : ids) planners.push_back(world.planner(id));
  for (const auto& [level, label] : attested_goals()) {
    const Goal goal = world.bind(level, label);
    const int optimal = shortest_plan_length(world.hierarchy(), goal, world.start());
    ASSERT_GT(optimal, 0) << to_string(goal);
    for (std::size_t i = 0; i < ids.size(); ++i) {
      SCOPED_TRACE(world_name + " " + ids[i] + " " + to_string(goal));
      const Plan plan =
          planners[i]->plan(PlanningProblem{&world.hierarchy(), goal, world.start(), {}});
      if (!plan.solved) {
        ADD_FAILURE() << plan.failure;
        continue;
      }
      EXPECT_EQ(check_plan(world.hierarchy(), goal, world.start(), plan), "");
      EXPECT_EQ(static_cast<int>(plan.steps.size()), optimal)
          << plan.stats.bellman_updates << " backups, trace:\n"
          << testing::PrintToString(plan.trace);
      EXPECT_GT(plan.stats.bellman_updates, 0);
      EXPECT_GE(plan.stats.subtasks, 1);
    }
  }
}

TEST(CleanupPlanning, EveryPlannerFindsOptimalPlansOnThePapersMap) {
  expect_optimal_plans("cleanup.yaml");
}

TEST(CleanupPlanning, EveryPlannerFindsOptimalPlansOnTheDoubledMap) {
  expect_optimal_plans("cleanup_large.yaml");
}

TEST(CleanupPlanning, AmdpTakesTheBlockToTheGreenRoomInTwelveStepsThroughTheHierarchy) {
  PlanningWorld world("cleanup.yaml");
  const Goal goal = world.bind(Level::kL2, "blockInRegion block0 roomIsGreen");
  ASSERT_EQ(goal.atoms.front().region, "room1");
  const auto amdp = world.planner("amdp");
  const Plan plan = amdp->plan(PlanningProblem{&world.hierarchy(), goal, world.start(), {}});
  ASSERT_TRUE(plan.solved) << plan.failure;
  EXPECT_EQ(plan.steps.size(), 12u);
  EXPECT_EQ(check_plan(world.hierarchy(), goal, world.start(), plan), "");
  // Top down: one L2 action, whose L1 subtasks are solved by L0 subtasks.
  ASSERT_FALSE(plan.trace.empty());
  EXPECT_EQ(plan.trace.front().rfind("L2 ", 0), 0u) << plan.trace.front();
  EXPECT_TRUE(std::find(plan.trace.begin(), plan.trace.end(), "L2 blockToRoom(block0, room1)") !=
              plan.trace.end())
      << testing::PrintToString(plan.trace);
  const auto count_prefix = [&](const std::string& prefix) {
    return std::count_if(plan.trace.begin(), plan.trace.end(),
                         [&](const std::string& line) { return line.rfind(prefix, 0) == 0; });
  };
  EXPECT_GE(count_prefix("  L1 "), 2);
  EXPECT_GE(count_prefix("    L0 "), 2);
  EXPECT_GE(plan.stats.subtasks, 4);
}

TEST(CleanupPlanning, SubtasksThatEndWhenTheyLeaveTheirAbstractStateSearchLess) {
  // Doubled map, "go to the green room": from the red room the agent must walk past door0 to
  // door1; a subtask that may wander back through door0 explores far more of the grid.
  PlanningWorld world("cleanup_large.yaml");
  const Goal goal = world.bind(Level::kL2, "agentInRegion agent0 roomIsGreen");
  const int optimal = shortest_plan_length(world.hierarchy(), goal, world.start());
  std::int64_t backups[2] = {0, 0};
  const std::string terminations[2] = {"left_state", "goal"};
  for (int i = 0; i < 2; ++i) {
    SCOPED_TRACE(terminations[i]);
    const auto amdp = world.planner_plugin("amdp", {{"heuristic", std::string("manhattan")},
                                                    {"subtask_termination", terminations[i]}});
    const Plan plan = amdp->plan(PlanningProblem{&world.hierarchy(), goal, world.start(), {}});
    ASSERT_TRUE(plan.solved) << plan.failure;
    EXPECT_EQ(static_cast<int>(plan.steps.size()), optimal);
    EXPECT_EQ(check_plan(world.hierarchy(), goal, world.start(), plan), "");
    backups[i] = plan.stats.bellman_updates;
  }
  EXPECT_LT(2 * backups[0], backups[1]) << backups[0] << " vs " << backups[1];
}

TEST(CleanupPlanning, AnL0GoalIsPlannedAtL0Only) {
  PlanningWorld world("cleanup.yaml");
  const Goal goal = world.bind(Level::kL0, "agentInRoom agent0 roomIsRed");
  const auto amdp = world.planner("amdp");
  const Plan plan = amdp->plan(PlanningProblem{&world.hierarchy(), goal, world.start(), {}});
  ASSERT_TRUE(plan.solved) << plan.failure;
  EXPECT_EQ(plan.stats.subtasks, 1);
  ASSERT_EQ(plan.trace.size(), 1u);
  EXPECT_EQ(plan.trace.front().rfind("L0 ", 0), 0u) << plan.trace.front();
}

TEST(CleanupPlanning, HeuristicSavesBackupsAndBothAreMuchCheaperThanFlat) {
  PlanningWorld world("cleanup_large.yaml");
  const Goal goal = world.bind(Level::kL2,
                               "agentInRegion agent0 roomIsGreen blockInRegion "
                               "block0 roomIsBlue");
  const auto problem = PlanningProblem{&world.hierarchy(), goal, world.start(), {}};
  const Plan amdp = world.planner("amdp")->plan(problem);
  const Plan nh = world.planner("nh")->plan(problem);
  const Plan base = world.planner("base")->plan(problem);
  ASSERT_TRUE(amdp.solved) << amdp.failure;
  ASSERT_TRUE(nh.solved) << nh.failure;
  ASSERT_TRUE(base.solved) << base.failure;
  EXPECT_LT(amdp.stats.bellman_updates, nh.stats.bellman_updates);
  EXPECT_LT(nh.stats.bellman_updates * 5, base.stats.bellman_updates);
}

TEST(CleanupPlanning, StartingInTheGoalIsAnEmptySolvedPlan) {
  PlanningWorld world("cleanup.yaml");
  const Goal goal = world.bind(Level::kL2, "agentInRegion agent0 roomIsBlue");
  for (const char* id : {"amdp", "nh", "base"}) {
    const Plan plan =
        world.planner(id)->plan(PlanningProblem{&world.hierarchy(), goal, world.start(), {}});
    EXPECT_TRUE(plan.solved) << id << ": " << plan.failure;
    EXPECT_TRUE(plan.steps.empty()) << id;
  }
}

TEST(CleanupPlanning, ABudgetTooSmallIsAFailureWithAReasonNotAThrow) {
  PlanningWorld world("cleanup_large.yaml");
  const Goal goal = world.bind(Level::kL2, "blockInRegion block0 roomIsGreen");
  const auto starved = world.planner_plugin(
      "brtdp", {{"max_bellman_updates", std::int64_t{10}}, {"max_rollouts", std::int64_t{1}}});
  const Plan plan = starved->plan(PlanningProblem{&world.hierarchy(), goal, world.start(), {}});
  EXPECT_FALSE(plan.solved);
  EXPECT_NE(plan.failure.find("no path"), std::string::npos) << plan.failure;

  const auto starved_amdp = world.planner_plugin(
      "amdp", {{"max_bellman_updates_l0", std::int64_t{3}}, {"heuristic", std::string("none")}});
  const Plan hierarchical =
      starved_amdp->plan(PlanningProblem{&world.hierarchy(), goal, world.start(), {}});
  EXPECT_FALSE(hierarchical.solved);
  EXPECT_NE(hierarchical.failure.find("L0"), std::string::npos) << hierarchical.failure;
}

TEST(CleanupPlanning, BadParametersAreRejectedByName) {
  PlanningWorld world("cleanup.yaml");
  try {
    world.planner_plugin("brtdp", {{"outcome_selection", std::string("greedy")}});
    FAIL() << "accepted outcome_selection: greedy";
  } catch (const std::exception& error) {
    EXPECT_NE(std::string(error.what()).find("outcome_selection"), std::string::npos)
        << error.what();
  }
  try {
    world.planner_plugin("brtdp", {{"lower_init", 2.0}});
    FAIL() << "accepted lower_init above upper_init";
  } catch (const std::exception& error) {
    EXPECT_NE(std::string(error.what()).find("lower_init"), std::string::npos) << error.what();
  }
  try {
    world.planner_plugin("amdp", {{"subtask_planner", std::string("amdp")}});
    FAIL() << "accepted a subtask planner without an MdpSolver";
  } catch (const std::exception& error) {
    EXPECT_NE(std::string(error.what()).find("mdp_solver"), std::string::npos) << error.what();
  }
  const auto brtdp = world.planner_plugin("brtdp", {});
  EXPECT_NE(brtdp->mdp_solver(), nullptr);
}

}  // namespace
}  // namespace strata::planner_test
