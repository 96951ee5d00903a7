// The shared tokenizer: the paper's whitespace mode and the normalised mode for raw user text.
#include <gtest/gtest.h>

#include "strata/text.hpp"

namespace strata {
namespace {

using Tokens = std::vector<std::string>;

TEST(Tokenizer, WhitespaceModeSplitsOnSpacesOnly) {
  EXPECT_EQ(tokenize("go to the red room , then stop .", TokenizerMode::kWhitespace),
            (Tokens{"go", "to", "the", "red", "room", ",", "then", "stop", "."}));
  EXPECT_EQ(tokenize("  Go\tUP  3\n", TokenizerMode::kWhitespace), (Tokens{"Go", "UP", "3"}));
  EXPECT_TRUE(tokenize("", TokenizerMode::kWhitespace).empty());
}

TEST(Tokenizer, NormalizedModeHandlesRawUserText) {
  EXPECT_EQ(tokenize("Go to the red room, then push the chair.", TokenizerMode::kNormalized),
            (Tokens{"go", "to", "the", "red", "room", "then", "push", "the", "chair"}));
  EXPECT_EQ(tokenize("GO DOWN 4 squares!!", TokenizerMode::kNormalized),
            (Tokens{"go", "down", "four", "squares"}));
  EXPECT_EQ(tokenize("down1 x4 up,3", TokenizerMode::kNormalized),
            (Tokens{"down", "one", "x", "four", "up", "three"}));
  EXPECT_EQ(tokenize("don't 'stop'", TokenizerMode::kNormalized), (Tokens{"don't", "stop"}));
  EXPECT_EQ(tokenize("turn 90 or 180 degrees, 25 steps", TokenizerMode::kNormalized),
            (Tokens{"turn", "ninety", "or", "one_eighty", "degrees", "25", "steps"}));
}

TEST(Tokenizer, NormalizedModeMatchesThePapersPreprocessedText) {
  // The paper's Jan-2017 rows were lowercased with digits spelled out: the same words result.
  EXPECT_EQ(tokenize("walk up three then right six", TokenizerMode::kNormalized),
            tokenize("Walk up 3, then right 6.", TokenizerMode::kNormalized));
}

TEST(Tokenizer, OddBytesAreSeparatorsNotCrashes) {
  const std::string invalid_utf8 = std::string("go\xff\xfe") + "north" + "\xc3";
  EXPECT_EQ(tokenize(invalid_utf8, TokenizerMode::kNormalized), (Tokens{"go", "north"}));
  const std::string control =
      std::string("go\x01\x02to\x7f") + "red" + std::string(1, '\0') + "room";
  EXPECT_EQ(tokenize(control, TokenizerMode::kNormalized), (Tokens{"go", "to", "red", "room"}));
  // Valid non-ASCII letters stay inside a word.
  EXPECT_EQ(tokenize("caf\xc3\xa9 room", TokenizerMode::kNormalized),
            (Tokens{"caf\xc3\xa9", "room"}));
  EXPECT_TRUE(tokenize("?!.,;:", TokenizerMode::kNormalized).empty());
}

TEST(Tokenizer, LongInputIsCapped) {
  std::string text;
  for (int i = 0; i < 10000; ++i) text += "go ";
  EXPECT_EQ(tokenize(text, TokenizerMode::kNormalized, 512).size(), 512U);
  EXPECT_EQ(tokenize(text, TokenizerMode::kWhitespace, 100).size(), 100U);
}

}  // namespace
}  // namespace strata
