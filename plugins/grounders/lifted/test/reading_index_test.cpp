// ReadingIndex against std::unordered_map: the same positions for the same keys, the first
// position kept for a key given twice, nothing left over after clear(), and growth past the
// expected count.
#include "strata_lifted/reading_index.hpp"

#include <gtest/gtest.h>

#include <random>
#include <unordered_map>

namespace strata::lifted {
namespace {

TEST(ReadingIndex, AgreesWithAHashMapAcrossClearsAndGrowth) {
  std::mt19937_64 random(11);
  ReadingIndex index;
  for (const std::size_t count : {0u, 1u, 5u, 40u, 300u, 3u, 2000u, 7u}) {
    // Expect fewer keys than come, half the time, so the index has to grow.
    index.clear(count % 2 == 0 ? count : count / 4);
    std::unordered_map<std::uint64_t, std::size_t> reference;
    std::vector<std::uint64_t> keys;
    for (std::size_t i = 0; i < count; ++i) {
      // Small keys collide in the low bits, as reading keys do; some repeat.
      const std::uint64_t key = i % 5 == 4 && !keys.empty() ? keys[random() % keys.size()]
                                                            : (random() % 4096) << (i % 3 * 16);
      keys.push_back(key);
      const auto [at, inserted] = reference.emplace(key, i);
      EXPECT_EQ(index.find_or_insert(key, i), at->second) << "key " << key;
    }
    EXPECT_EQ(index.size(), reference.size());
    for (const auto& [key, position] : reference) EXPECT_EQ(index.find(key), position);
    for (int probe = 0; probe < 200; ++probe) {
      const std::uint64_t key = random();
      if (reference.count(key) == 0) {
        EXPECT_EQ(index.find(key), ReadingIndex::kAbsent);
      }
    }
  }
  index.clear(4);
  EXPECT_EQ(index.size(), 0u);
  EXPECT_EQ(index.find(0), ReadingIndex::kAbsent) << "a cleared index keeps no key";
}

TEST(ReadingIndex, RefusesTheReservedKey) {
  ReadingIndex index;
  EXPECT_THROW(index.find_or_insert(ReadingIndex::kEmpty, 0), std::invalid_argument);
  EXPECT_EQ(index.find(ReadingIndex::kEmpty), ReadingIndex::kAbsent);
}

}  // namespace
}  // namespace strata::lifted
