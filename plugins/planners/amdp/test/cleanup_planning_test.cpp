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
        ADD_FAILURE() << plan.failure.detail;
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
  const Plan plan =
      amdp->plan(PlanningProblem{&world.hierarchy(), goal, world.start(), {}, /*with_trace=*/true});
  ASSERT_TRUE(plan.solved) << plan.failure.detail;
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
    ASSERT_TRUE(plan.solved) << plan.failure.detail;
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
  const Plan plan =
      amdp->plan(PlanningProblem{&world.hierarchy(), goal, world.start(), {}, /*with_trace=*/true});
  ASSERT_TRUE(plan.solved) << plan.failure.detail;
  EXPECT_EQ(plan.stats.subtasks, 1);
  ASSERT_EQ(plan.trace.size(), 1u);
  EXPECT_EQ(plan.trace.front().rfind("L0 ", 0), 0u) << plan.trace.front();
}

TEST(CleanupPlanning, TheTraceIsBuiltOnlyWhenAskedFor) {
  PlanningWorld world("cleanup.yaml");
  const Goal goal = world.bind(Level::kL2, "blockInRegion block0 roomIsGreen");
  for (const std::string id : {"amdp", "base"}) {
    SCOPED_TRACE(id);
    const Plan plan =
        world.planner(id)->plan(PlanningProblem{&world.hierarchy(), goal, world.start(), {}});
    ASSERT_TRUE(plan.solved) << plan.failure.detail;
    EXPECT_TRUE(plan.trace.empty()) << testing::PrintToString(plan.trace);
    const Plan traced = world.planner(id)->plan(
        PlanningProblem{&world.hierarchy(), goal, world.start(), {}, /*with_trace=*/true});
    EXPECT_FALSE(traced.trace.empty());
    EXPECT_EQ(traced.steps.size(), plan.steps.size());
  }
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
  ASSERT_TRUE(amdp.solved) << amdp.failure.detail;
  ASSERT_TRUE(nh.solved) << nh.failure.detail;
  ASSERT_TRUE(base.solved) << base.failure.detail;
  EXPECT_LT(amdp.stats.bellman_updates, nh.stats.bellman_updates);
  EXPECT_LT(nh.stats.bellman_updates * 5, base.stats.bellman_updates);
}

TEST(CleanupPlanning, StartingInTheGoalIsAnEmptySolvedPlan) {
  PlanningWorld world("cleanup.yaml");
  const Goal goal = world.bind(Level::kL2, "agentInRegion agent0 roomIsBlue");
  for (const char* id : {"amdp", "nh", "base"}) {
    const Plan plan =
        world.planner(id)->plan(PlanningProblem{&world.hierarchy(), goal, world.start(), {}});
    EXPECT_TRUE(plan.solved) << id << ": " << plan.failure.detail;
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
  EXPECT_EQ(plan.failure.kind, FailureKind::kNoPlanInBudget) << plan.failure.detail;
  EXPECT_NE(plan.failure.detail.find("of 10 backups"), std::string::npos) << plan.failure.detail;

  const auto starved_amdp = world.planner_plugin(
      "amdp", {{"max_bellman_updates_l0", std::int64_t{3}}, {"heuristic", std::string("none")}});
  const Plan hierarchical =
      starved_amdp->plan(PlanningProblem{&world.hierarchy(), goal, world.start(), {}});
  EXPECT_FALSE(hierarchical.solved);
  EXPECT_EQ(hierarchical.failure.kind, FailureKind::kNoPlanInBudget) << hierarchical.failure.detail;
  EXPECT_NE(hierarchical.failure.detail.find("L0"), std::string::npos)
      << hierarchical.failure.detail;
  EXPECT_NE(hierarchical.failure.detail.find("of 3 backups"), std::string::npos)
      << hierarchical.failure.detail;
}

TEST(CleanupPlanning, AGoalNoStateSatisfiesStopsOnABudgetThatIsNamed) {
  // One door cell cannot hold the agent and the chair, but the L1 model does not know that:
  // AMDP stops on its abstract-action budget and says so, and a starved flat solve on its
  // backups; neither claims "no path found".
  PlanningWorld world("cleanup.yaml");
  const Goal goal = world.bind(Level::kL1, "agentInRegion agent0 door0 blockInRegion block0 door0");
  const Plan plan =
      world.planner("amdp")->plan(PlanningProblem{&world.hierarchy(), goal, world.start(), {}});
  EXPECT_FALSE(plan.solved);
  EXPECT_EQ(plan.failure.kind, FailureKind::kNoPlanInBudget) << plan.failure.detail;
  EXPECT_NE(plan.failure.detail.find("max_abstract_actions"), std::string::npos)
      << plan.failure.detail;
  const auto starved = world.planner_plugin("brtdp", {{"max_bellman_updates", std::int64_t{500}}});
  const Plan flat = starved->plan(PlanningProblem{&world.hierarchy(), goal, world.start(), {}});
  EXPECT_FALSE(flat.solved);
  EXPECT_EQ(flat.failure.kind, FailureKind::kNoPlanInBudget) << flat.failure.detail;
}

// Issue 11 item 1: the three reproductions. Each ended in "no plan ... (0 backups)" because L2
// counts an agent or chair on a door cell as in the room it faces, so the L2 goal held there
// while the world's goal did not.
TEST(CleanupPlanning, Issue11GoalsThatEndOnADoorCellAreReached) {
  PlanningWorld world("cleanup.yaml");
  const auto amdp = world.planner("amdp");
  const auto expect_reached = [&](const Goal& goal, const WorldState& start) {
    SCOPED_TRACE(to_string(goal) + " from " + to_string(start));
    const int optimal = shortest_plan_length(world.hierarchy(), goal, start);
    ASSERT_GT(optimal, 0);
    const Plan plan = amdp->plan(PlanningProblem{&world.hierarchy(), goal, start, {}});
    ASSERT_TRUE(plan.solved) << plan.failure.detail;
    EXPECT_EQ(check_plan(world.hierarchy(), goal, start, plan), "");
  };
  expect_reached(world.bind(Level::kL2,
                            "agentInRegion agent0 roomIsGreen blockInRegion block0 "
                            "roomIsGreen"),
                 world.start());
  expect_reached(world.bind(Level::kL2,
                            "agentInRegion agent0 roomIsBlue blockInRegion block0 "
                            "roomIsBlue"),
                 world.start());
  WorldState on_door = world.start();
  on_door.agent.x = 6;
  on_door.agent.y = 4;
  expect_reached(world.bind(Level::kL2, "agentInRegion agent0 roomIsRed"), on_door);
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

namespace strata::planner_test {
namespace {

TEST(CleanupPlanning, ExactAbstractLevelsPlanAsShortAsTheBudgetedSolverWithFewerBackups) {
  PlanningWorld world("cleanup_large.yaml");
  const auto exact = world.planner_plugin("amdp", {{"abstract_solver", std::string("exact")}});
  const auto budgeted =
      world.planner_plugin("amdp", {{"abstract_solver", std::string("subtask_planner")}});
  std::int64_t backups[2] = {0, 0};
  for (const auto& [level, label] : attested_goals()) {
    if (level == Level::kL0) continue;
    const Goal goal = world.bind(level, label);
    SCOPED_TRACE(to_string(goal));
    const PlanningProblem problem{&world.hierarchy(), goal, world.start(), {}};
    const Plan by_search = exact->plan(problem);
    const Plan by_budget = budgeted->plan(problem);
    ASSERT_TRUE(by_search.solved) << by_search.failure.detail;
    ASSERT_TRUE(by_budget.solved) << by_budget.failure.detail;
    EXPECT_EQ(by_search.steps.size(), by_budget.steps.size());
    EXPECT_EQ(check_plan(world.hierarchy(), goal, world.start(), by_search), "");
    backups[0] += by_search.stats.bellman_updates;
    backups[1] += by_budget.stats.bellman_updates;
  }
  EXPECT_LT(backups[0], backups[1]);
}

}  // namespace
}  // namespace strata::planner_test
