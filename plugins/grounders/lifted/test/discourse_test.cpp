// Clauses at connectives of succession and repetitions (no network, no world).
#include "strata_lifted/discourse.hpp"

#include <gtest/gtest.h>

#include "strata/text.hpp"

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

// The clause positions of one sentence's tokens: the clauses clauses_of() reads from its text.
TEST(Discourse, ClauseSpansOfTheTokensAreTheClausesOfTheText) {
  const std::vector<std::string> texts = {
      "go to the red room and then go north twice",
      "first go west then go south and finally stop",
      "please go north then and then then go east and",
      "after that go after the chair followed by the box subsequently lastly",
      "take the chair to the red room and stay there",
      "then then then",
      "",
      "and so now go"};
  for (const std::string& text : texts) {
    ASSERT_TRUE(is_one_sentence(text)) << text;
    const std::vector<std::string> tokens = tokenize(text, TokenizerMode::kNormalized, 100);
    Clauses from_spans;
    for (const auto& [first, last] : clause_spans(tokens)) {
      ASSERT_LT(first, last) << text;
      ASSERT_LE(last, tokens.size()) << text;
      from_spans.emplace_back(tokens.begin() + static_cast<std::ptrdiff_t>(first),
                              tokens.begin() + static_cast<std::ptrdiff_t>(last));
    }
    EXPECT_EQ(from_spans, clauses_of(text, 100)) << text;
  }
  EXPECT_EQ(clause_spans({"go", "north", "then", "go", "east"}),
            (std::vector<std::pair<std::size_t, std::size_t>>{{0, 2}, {3, 5}}));
  EXPECT_FALSE(is_one_sentence("go north. then east"));
  EXPECT_FALSE(is_one_sentence("go north; east"));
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
