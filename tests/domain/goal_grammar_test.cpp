// The goal grammar: the paper's map expresses exactly the corpus's label inventories, bigger
// worlds expand with their rooms, doors and blocks, and every listed goal binds.
#include "strata/goal_grammar.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <set>

#include "domain_test_support.hpp"
#include "strata/goal.hpp"
#include "strata/runtime/binder.hpp"

namespace strata {
namespace {

std::set<std::string> corpus_commands(Level level) {
  std::ifstream in(testing::source_dir() / "corpus" / (to_string(level) + ".commands"));
  std::set<std::string> commands;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty()) commands.insert(line);
  }
  return commands;
}

TEST(GoalGrammarTest, ThePapersMapExpressesExactlyTheCorpusInventories) {
  const WorldMap map = testing::load_map("cleanup");
  for (const Level level : {Level::kL0, Level::kL1, Level::kL2}) {
    const std::vector<std::string> goals = expressible_goals(map, level);
    EXPECT_EQ(goals.size(), count_expressible_goals(map, level));
    const std::set<std::string> unique(goals.begin(), goals.end());
    EXPECT_EQ(unique.size(), goals.size()) << to_string(level);
    EXPECT_EQ(unique, corpus_commands(level)) << to_string(level);
  }
}

TEST(GoalGrammarTest, FourRoomsWithTwoBlocksHasEveryCombinationAndTheyAllBind) {
  const WorldMap map = testing::load_map("four_rooms");
  // (regions + "no atom")^(agent + 2 blocks) - the empty goal.
  EXPECT_EQ(count_expressible_goals(map, Level::kL2), 5u * 5u * 5u - 1u);
  EXPECT_EQ(count_expressible_goals(map, Level::kL1), 9u * 9u * 9u - 1u);
  EXPECT_EQ(count_expressible_goals(map, Level::kL0), 5u * 5u * 5u - 1u + 4u);
  const GoalGrammar grammar = goal_grammar(map, Level::kL1);
  EXPECT_EQ(grammar.regions,
            (std::vector<std::string>{"roomIsRed", "roomIsGreen", "roomIsBlue", "roomIsYellow",
                                      "door0", "door1", "door2", "door3"}));
  for (const Level level : {Level::kL0, Level::kL1, Level::kL2}) {
    for (const std::string& label : expressible_goals(map, level)) {
      EXPECT_EQ(why_not_expressible(map, level, label), "") << label;
      EXPECT_NO_THROW(bind_goal(parse_goal_label(level, label), map, initial_state(map))) << label;
    }
  }
  const std::vector<std::string> l2 = expressible_goals(map, Level::kL2);
  EXPECT_NE(std::find(l2.begin(), l2.end(),
                      "agentInRegion agent0 roomIsGreen blockInRegion block0 roomIsGreen "
                      "blockInRegion block1 roomIsYellow"),
            l2.end());
}

TEST(GoalGrammarTest, WhatIsNotExpressibleSaysWhyAndWhatExists) {
  const WorldMap map = testing::load_map("four_rooms");
  EXPECT_NE(why_not_expressible(map, Level::kL2, "agentInRegion agent0 roomIsPurple")
                .find("regions: roomIsRed, roomIsGreen, roomIsBlue, roomIsYellow"),
            std::string::npos);
  EXPECT_NE(why_not_expressible(map, Level::kL2, "blockInRegion block7 roomIsRed")
                .find("blocks: block0, block1"),
            std::string::npos);
  EXPECT_NE(why_not_expressible(map, Level::kL2, "agentInRegion agent0 door1").find("no region"),
            std::string::npos);
  EXPECT_EQ(why_not_expressible(map, Level::kL1, "agentInRegion agent0 door1"), "");
  EXPECT_NE(why_not_expressible(map, Level::kL2,
                                "blockInRegion block0 roomIsRed blockInRegion block0 roomIsBlue")
                .find("two goals"),
            std::string::npos);
  EXPECT_FALSE(why_not_expressible(map, Level::kL1, "agentInRoom agent0 roomIsRed").empty());
}

TEST(GoalGrammarTest, RoomsSharingAColourAreNamedByName) {
  WorldMap map = testing::load_map("four_rooms");
  map.rooms[3].colour = "red";
  const GoalGrammar grammar = goal_grammar(map, Level::kL2);
  EXPECT_EQ(grammar.regions,
            (std::vector<std::string>{"room0", "roomIsGreen", "roomIsBlue", "room3"}));
}

}  // namespace
}  // namespace strata
