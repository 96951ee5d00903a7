// Propositional functions: holds() for the corpus vocabulary at each level, terminal states of
// the level MDPs, and the Manhattan upper bound.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <set>
#include <unordered_map>
#include <unordered_set>

#include "domain_test_support.hpp"
#include "strata/domain/binder.hpp"

namespace strata {
namespace {

using testing::state_of;

class CleanupGoalsTest : public ::testing::Test {
 protected:
  Goal bound(const std::string& text, const WorldState& start) const {
    return bind_goal(parse_goal(text), domain.map(), start);
  }
  bool holds(const std::string& text, const WorldState& state) const {
    return domain.holds(bound(text, initial_state(domain.map())), state);
  }
  CleanupHierarchy domain{testing::load_map("cleanup"), ActionSet::kCardinal};
};

TEST_F(CleanupGoalsTest, L0RoomAtomsMeanStrictlyInside) {
  EXPECT_TRUE(holds("L0 agentInRoom agent0 roomIsRed", state_of(6, 3, Facing::kNorth, 2, 2)));
  EXPECT_FALSE(holds("L0 agentInRoom agent0 roomIsRed", state_of(6, 4, Facing::kNorth, 2, 2)));
  EXPECT_TRUE(holds("L0 agentInRoom agent0 roomIsGreen", state_of(1, 7, Facing::kNorth, 2, 2)));
  EXPECT_TRUE(holds("L0 blockInRoom block0 roomIsBlue", state_of(1, 2, Facing::kNorth, 6, 5)));
  EXPECT_FALSE(holds("L0 blockInRoom block0 roomIsBlue", state_of(1, 2, Facing::kNorth, 6, 4)));
  EXPECT_TRUE(holds("L0 blockInRoom block0 roomIsGreen", state_of(1, 2, Facing::kNorth, 3, 5)));
}

TEST_F(CleanupGoalsTest, ConjunctionsNeedEveryAtom) {
  const std::string both = "L0 agentInRoom agent0 roomIsGreen blockInRoom block0 roomIsBlue";
  EXPECT_TRUE(holds(both, state_of(2, 6, Facing::kNorth, 6, 6)));
  EXPECT_FALSE(holds(both, state_of(2, 6, Facing::kNorth, 2, 2)));
  EXPECT_FALSE(holds(both, state_of(6, 3, Facing::kNorth, 6, 6)));
  const std::string other = "L2 agentInRegion agent0 roomIsBlue blockInRegion block0 roomIsGreen";
  EXPECT_TRUE(holds(other, state_of(5, 5, Facing::kNorth, 2, 6)));
  EXPECT_FALSE(holds(other, state_of(6, 4, Facing::kNorth, 2, 6)));
}

TEST_F(CleanupGoalsTest, L1RegionsIncludeDoorsAndL2RoomsDoNot) {
  EXPECT_TRUE(holds("L1 agentInRegion agent0 door0", state_of(6, 4, Facing::kNorth, 2, 2)));
  EXPECT_FALSE(holds("L1 agentInRegion agent0 door0", state_of(6, 5, Facing::kNorth, 2, 2)));
  EXPECT_TRUE(holds("L1 blockInRegion block0 door1", state_of(2, 3, Facing::kNorth, 2, 4)));
  EXPECT_TRUE(holds("L1 agentInRegion agent0 roomIsRed", state_of(6, 3, Facing::kNorth, 2, 2)));
  EXPECT_FALSE(holds("L1 agentInRegion agent0 roomIsRed", state_of(6, 4, Facing::kNorth, 2, 2)));
  // L2: strictly inside the room, whatever the agent faces.
  EXPECT_FALSE(holds("L2 agentInRegion agent0 roomIsBlue", state_of(6, 4, Facing::kNorth, 2, 2)));
  EXPECT_TRUE(holds("L2 agentInRegion agent0 roomIsBlue", state_of(6, 5, Facing::kSouth, 2, 2)));
  EXPECT_THROW(holds("L2 agentInRegion agent0 door0", state_of(6, 5, Facing::kSouth, 2, 2)),
               BindError);
}

TEST_F(CleanupGoalsTest, GoDirectionNeedsTheCellAndTheFacing) {
  const WorldState start = initial_state(domain.map());  // (6,6) south
  const Goal north = bound("L0 goNorth", start);
  EXPECT_TRUE(domain.holds(north, state_of(6, 7, Facing::kNorth, 2, 2)));
  EXPECT_FALSE(domain.holds(north, state_of(6, 7, Facing::kSouth, 2, 2)));
  EXPECT_FALSE(domain.holds(north, start));
  // Towards a wall: turn to face it on the start cell.
  const WorldState corner = state_of(7, 7, Facing::kSouth, 2, 2);
  const Goal east = bound("L0 goEast", corner);
  EXPECT_TRUE(domain.holds(east, domain.step(corner, PrimitiveAction::kEast)));
  const Goal unbound = parse_goal("L0 goEast");
  EXPECT_THROW(domain.holds(unbound, corner), std::invalid_argument);
}

TEST_F(CleanupGoalsTest, UnboundOrMisplacedNamesAreErrors) {
  const WorldState start = initial_state(domain.map());
  EXPECT_THROW(domain.holds(parse_goal("L2 agentInRegion agent0 roomIsBlue"), start),
               std::invalid_argument);
  EXPECT_THROW(domain.holds(parse_goal("L2 agentInRegion agent0 door0"), start),
               std::invalid_argument);
  EXPECT_THROW(domain.holds(parse_goal("L2 blockInRegion block7 room1"), start),
               std::invalid_argument);
  EXPECT_THROW(domain.make_mdp(Level::kL2, parse_goal("L1 agentInRegion agent0 door0"), start,
                               Heuristic::kNone),
               std::invalid_argument);
}

TEST_F(CleanupGoalsTest, ManhattanUpperBoundIsTheSpecsFormula) {
  const WorldState start = initial_state(domain.map());
  const Goal red = bound("L0 agentInRoom agent0 roomIsRed", start);
  const auto with = domain.make_mdp(Level::kL0, red, start, Heuristic::kManhattan);
  const auto without = domain.make_mdp(Level::kL0, red, start, Heuristic::kNone);
  // (6,6) to the red interior (y <= 3): 3 steps -> 0.99^2.
  EXPECT_NEAR(with->upper_bound(with->initial_state()), std::pow(0.99, 2), 1e-12);
  EXPECT_DOUBLE_EQ(without->upper_bound(without->initial_state()), 1.0);
  // Block goal: agent (6,6) -> block (2,2) is 8, minus 1; block (2,2) -> blue interior
  // (x 5..7, y 5..7) is 6: d = 13.
  const Goal blue = bound("L0 blockInRoom block0 roomIsBlue", start);
  const auto block_mdp = domain.make_mdp(Level::kL0, blue, start, Heuristic::kManhattan);
  EXPECT_NEAR(block_mdp->upper_bound(block_mdp->initial_state()), std::pow(0.99, 12), 1e-12);
  EXPECT_DOUBLE_EQ(block_mdp->lower_bound(block_mdp->initial_state()), 0.0);
  EXPECT_DOUBLE_EQ(block_mdp->discount(), 0.99);
}

// Every state reachable from the start: the Manhattan bound never underestimates the true
// optimal value (admissible), for every attested goal form.
TEST_F(CleanupGoalsTest, ManhattanUpperBoundIsAdmissible) {
  const WorldState start = initial_state(domain.map());
  for (const std::string text :
       {"L0 agentInRoom agent0 roomIsGreen", "L0 blockInRoom block0 roomIsBlue",
        "L0 agentInRoom agent0 roomIsGreen blockInRoom block0 roomIsBlue",
        "L1 agentInRegion agent0 door1", "L2 blockInRegion block0 roomIsGreen"}) {
    const Goal goal = bound(text, start);
    const auto mdp = domain.make_mdp(Level::kL0, goal, start, Heuristic::kManhattan);
    // Backward breadth-first distances are awkward; value-iterate the deterministic MDP instead.
    std::vector<StateKey> states{mdp->initial_state()};
    std::unordered_map<StateKey, std::size_t> index{{mdp->initial_state(), 0}};
    std::vector<std::vector<std::size_t>> successors;
    std::vector<int> actions;
    std::vector<Outcome> outcomes;
    for (std::size_t i = 0; i < states.size(); ++i) {
      successors.emplace_back();
      if (mdp->is_terminal(states[i])) continue;
      mdp->applicable_actions(states[i], &actions);
      for (const int action : actions) {
        mdp->outcomes(states[i], action, &outcomes);
        const auto [it, added] = index.emplace(outcomes[0].next, states.size());
        if (added) states.push_back(outcomes[0].next);
        successors[i].push_back(it->second);
      }
    }
    std::vector<double> value(states.size(), 0.0);
    for (int sweep = 0; sweep < 200; ++sweep) {
      for (std::size_t i = 0; i < states.size(); ++i) {
        double best = 0.0;
        for (const std::size_t next : successors[i]) {
          const double q = mdp->is_terminal(states[next]) ? 1.0 : 0.99 * value[next];
          best = std::max(best, q);
        }
        value[i] = best;
      }
    }
    for (std::size_t i = 0; i < states.size(); ++i) {
      ASSERT_GE(mdp->upper_bound(states[i]) + 1e-9, value[i])
          << text << " at " << mdp->state_name(states[i]);
    }
  }
}

// Every distinct label of the paper's corpus binds to the classic map, is false at the start,
// and is reachable at its own level and over L0 (breadth-first on the level MDPs).
TEST_F(CleanupGoalsTest, EveryCorpusLabelBindsAndIsReachable) {
  const char* corpus = std::getenv("STRATA_CORPUS");
  if (corpus == nullptr) GTEST_SKIP() << "STRATA_CORPUS is not set: the paper's corpus is needed";
  const WorldState start = initial_state(domain.map());
  int checked = 0;
  for (const std::string level_name : {"L0", "L1", "L2"}) {
    std::ifstream in(std::filesystem::path(corpus) / (level_name + ".ml"));
    ASSERT_TRUE(in) << "cannot read " << level_name << ".ml in " << corpus;
    std::set<std::string> labels;
    for (std::string line; std::getline(in, line);) {
      if (!line.empty()) labels.insert(line);
    }
    for (const std::string& label : labels) {
      const Goal goal = bind_goal(parse_goal(level_name + " " + label), domain.map(), start);
      EXPECT_FALSE(domain.holds(goal, start)) << to_string(goal);
      for (const Level level : {Level::kL0, goal.level}) {
        const auto mdp = domain.make_mdp(level, goal, start, Heuristic::kManhattan);
        std::vector<StateKey> frontier{mdp->initial_state()};
        std::unordered_set<StateKey> seen{mdp->initial_state()};
        bool reached = false;
        std::vector<int> actions;
        std::vector<Outcome> outcomes;
        for (std::size_t i = 0; i < frontier.size() && !reached; ++i) {
          reached = mdp->is_terminal(frontier[i]);
          if (reached && level == Level::kL0) {
            EXPECT_TRUE(domain.holds(goal, mdp->world_state_of(frontier[i])));
          }
          mdp->applicable_actions(frontier[i], &actions);
          for (const int action : actions) {
            mdp->outcomes(frontier[i], action, &outcomes);
            if (seen.insert(outcomes[0].next).second) frontier.push_back(outcomes[0].next);
          }
        }
        EXPECT_TRUE(reached) << to_string(goal) << " unreachable at " << to_string(level);
      }
      ++checked;
    }
  }
  EXPECT_EQ(checked, 22);  // the 22 (level, label) classes that occur (corpus README)
}

}  // namespace
}  // namespace strata
