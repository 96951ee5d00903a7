// Clauses at connectives of succession and repetitions (no network, no world).
#include "strata_lifted/discourse.hpp"

#include <gtest/gtest.h>

namespace strata::lifted {
namespace {

using Clauses = std::vector<std::vector<std::string>>;

TEST(Discourse, SplitsAtConnectivesAndSentenceEnds) {
  EXPECT_EQ(clauses_of("go to the red room and then go north twice", 100),
            (Clauses{{"go", "to", "the", "red", "room"}, {"go", "north", "twice"}}));
  EXPECT_EQ(clauses_of("First go west, then go south.", 100),
            (Clauses{{"go", "west"}, {"go", "south"}}));
  EXPECT_EQ(clauses_of("Go to the blue room. After that go back!", 100),
            (Clauses{{"go", "to", "the", "blue", "room"}, {"go", "back"}}));
  EXPECT_EQ(clauses_of("push the chair, and afterwards stop", 100),
            (Clauses{{"push", "the", "chair"}, {"stop"}}));
}

TEST(Discourse, AndAloneJoinsOneGoal) {
  EXPECT_EQ(clauses_of("take the chair to the red room and stay there", 100).size(), 1u);
  EXPECT_TRUE(clauses_of("", 100).empty());
  EXPECT_TRUE(clauses_of(" then . then ", 100).empty());
}

TEST(Discourse, CountsRepetitions) {
  EXPECT_EQ(repeats_in({"go", "north", "twice"}, 10), 2);
  EXPECT_EQ(repeats_in({"go", "east", "three", "times"}, 10), 3);
  EXPECT_EQ(repeats_in({"move", "four", "steps", "left"}, 10), 4);
  EXPECT_EQ(repeats_in({"go", "to", "room", "two"}, 10), 1);
  EXPECT_EQ(repeats_in({"go", "north", "ten", "times"}, 5), 5);
}

}  // namespace
}  // namespace strata::lifted
