// SDK value types: goal parsing errors, Python's random, tokenisation.
#include <gtest/gtest.h>

#include "strata/goal.hpp"
#include "strata/py_random.hpp"
#include "strata/text.hpp"

namespace strata {
namespace {

TEST(GoalParsing, ParsesTheCorpusVocabulary) {
  const Goal goal = parse_goal("L0 agentInRoom agent0 roomIsGreen blockInRoom block0 roomIsBlue");
  EXPECT_EQ(goal.level, Level::kL0);
  ASSERT_EQ(goal.atoms.size(), 2u);
  EXPECT_EQ(goal.atoms[1].predicate, Predicate::kBlockInRoom);
  EXPECT_EQ(goal.atoms[1].region, "roomIsBlue");
  EXPECT_EQ(to_string(goal), "L0 agentInRoom agent0 roomIsGreen blockInRoom block0 roomIsBlue");
  EXPECT_EQ(parse_goal("L0 goNorth").atoms[0].direction, Facing::kNorth);
  EXPECT_EQ(label_of(parse_goal("L0 goWest")), "goWest");
}

TEST(GoalParsing, ErrorsSayWhatWasExpected) {
  const auto error_of = [](const std::string& text) -> std::string {
    try {
      (void)parse_goal(text);
    } catch (const GoalSyntaxError& error) {
      return error.what();
    }
    return "";
  };
  EXPECT_NE(error_of("blockInRegion block0 roomIsBlue").find("must start with its level"), std::string::npos);
  EXPECT_NE(error_of("L2 goNorth").find("L0 goal"), std::string::npos);
  EXPECT_NE(error_of("L1 agentInRoom agent0 room1").find("use 'agentInRegion'"), std::string::npos);
  EXPECT_NE(error_of("L2 blockInRegion block0").find("needs two arguments"), std::string::npos);
  EXPECT_NE(error_of("L2 fly agent0 room1").find("expected a predicate"), std::string::npos);
  EXPECT_NE(error_of("L2 agentInRegion block0 room1").find("takes an agent"), std::string::npos);
  EXPECT_NE(error_of("L2").find("empty goal"), std::string::npos);
}

TEST(PythonRandom, ReproducesCPythonSeed21) {
  PythonRandom random(21);
  EXPECT_DOUBLE_EQ(random.random(), 0.16494947983319797);
  EXPECT_DOUBLE_EQ(random.random(), 0.6897669242175674);
  EXPECT_DOUBLE_EQ(random.random(), 0.6349999404047206);
  PythonRandom shuffler(21);
  std::vector<int> items{0, 1, 2, 3, 4, 5, 6, 7, 8, 9};
  shuffler.python2_shuffle(&items);
  EXPECT_EQ(items, (std::vector<int>{0, 2, 7, 4, 8, 9, 3, 5, 6, 1}));
}

TEST(Tokenize, WhitespaceModeIsThePapersSplit) {
  EXPECT_EQ(tokenize("go  down , then up", TokenizerMode::kWhitespace),
            (std::vector<std::string>{"go", "down", ",", "then", "up"}));
}

TEST(Tokenize, NormalizedModeHandlesRawUserText) {
  EXPECT_EQ(tokenize("Go to the RED room, then push the chair.", TokenizerMode::kNormalized),
            (std::vector<std::string>{"go", "to", "the", "red", "room", "then", "push", "the", "chair"}));
  EXPECT_EQ(tokenize("go down1 x4 3 steps, don't", TokenizerMode::kNormalized),
            (std::vector<std::string>{"go", "down", "one", "x", "four", "three", "steps", "don't"}));
  EXPECT_TRUE(tokenize("", TokenizerMode::kNormalized).empty());
  EXPECT_EQ(tokenize("go\xff\xfe north\x01\x02", TokenizerMode::kNormalized),
            (std::vector<std::string>{"go", "north"}));
  std::string huge;
  for (int i = 0; i < 10000; ++i) huge += "north ";
  EXPECT_EQ(tokenize(huge, TokenizerMode::kNormalized, 512).size(), 512u);
}

}  // namespace
}  // namespace strata
