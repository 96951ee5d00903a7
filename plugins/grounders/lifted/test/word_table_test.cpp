// WordTable against std::unordered_map: the same value for every word set (the last one set
// wins), absent words absent, across growth; add_bits ORs into a word's value.
#include "strata_lifted/word_table.hpp"

#include <gtest/gtest.h>

#include <random>
#include <string>
#include <unordered_map>

namespace strata::lifted {
namespace {

TEST(WordTable, AgreesWithAHashMapAcrossGrowth) {
  std::mt19937_64 random(3);
  WordTable table;
  std::unordered_map<std::string, std::uint32_t> reference;
  const auto random_word = [&] {
    std::string word(1 + random() % 9, 'a');
    for (char& c : word) c = static_cast<char>('a' + random() % 6);  // few letters: collisions
    return word;
  };
  EXPECT_EQ(table.get("red", 7), 7u) << "an empty table has no word";
  for (int i = 0; i < 3000; ++i) {
    const std::string word = random_word();
    const std::uint32_t value = static_cast<std::uint32_t>(random() % 1000);
    table.set(word, value);
    reference[word] = value;
    if (i % 100 == 0) {
      ASSERT_EQ(table.size(), reference.size());
      for (const auto& [known, expected] : reference) ASSERT_EQ(table.get(known, 5000), expected);
    }
  }
  for (int i = 0; i < 3000; ++i) {
    const std::string word = random_word();
    const auto found = reference.find(word);
    EXPECT_EQ(table.get(word, 5000), found == reference.end() ? 5000u : found->second) << word;
  }
  EXPECT_EQ(table.get("", 9), reference.count("") ? reference[""] : 9u);
}

TEST(WordTable, AddsBitsToAWordsValue) {
  WordTable table;
  table.add_bits("red", 1);
  table.add_bits("red", 4);
  table.add_bits("box", 2);
  EXPECT_EQ(table.get("red", 0), 5u);
  EXPECT_EQ(table.get("box", 0), 2u);
  EXPECT_EQ(table.get("bo", 0), 0u);
  EXPECT_EQ(table.get("boxes", 0), 0u);
  EXPECT_EQ(table.size(), 2u);
}

}  // namespace
}  // namespace strata::lifted
