#include "strata_brtdp/bound_table.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <random>
#include <unordered_map>

namespace strata::brtdp {
namespace {

TEST(BoundTable, AgreesWithStdUnorderedMapOverManyRandomKeysAndGrowths) {
  BoundTable table(4);
  std::unordered_map<StateKey, double> reference;
  std::mt19937_64 random(7);
  for (int i = 0; i < 20000; ++i) {
    // Few distinct keys in a narrow range, so that repeated inserts are exercised too.
    const StateKey key = random() % 5000;
    bool inserted = false;
    const std::size_t slot =
        table.insert(key, StateBounds{0.0, static_cast<double>(key)}, &inserted);
    EXPECT_EQ(inserted, reference.count(key) == 0) << "key " << key;
    if (inserted) reference[key] = static_cast<double>(key);
    table.at(slot).lower = reference[key] / 2;
  }
  EXPECT_EQ(table.size(), reference.size());
  for (const auto& [key, upper] : reference) {
    const StateId slot = table.find(key);
    ASSERT_NE(slot, kNoState) << "key " << key;
    EXPECT_EQ(table.key_of(slot), key);
    EXPECT_EQ(table.at(slot).upper, upper);
    EXPECT_EQ(table.at(slot).lower, upper / 2);
  }
  EXPECT_EQ(table.find(5001), kNoState);
}

TEST(BoundTable, StoresExtremeKeysWithDenseStableIds) {
  BoundTable table;
  const StateKey all_ones = std::numeric_limits<StateKey>::max();
  EXPECT_EQ(table.find(all_ones), kNoState);
  bool inserted = false;
  EXPECT_EQ(table.insert(all_ones, StateBounds{0.25, 0.5}, &inserted), 0);
  EXPECT_TRUE(inserted);
  EXPECT_EQ(table.insert(0, StateBounds{0.1, 0.2}, &inserted), 1);
  // Ids survive the table growing.
  for (StateKey key = 1; key < 1000; ++key) table.insert(key << 40, StateBounds{}, &inserted);
  EXPECT_EQ(table.find(all_ones), 0);
  EXPECT_EQ(table.find(0), 1);
  ASSERT_NE(table.find(all_ones), kNoState);
  EXPECT_EQ(table.at(table.find(all_ones)).upper, 0.5);
  EXPECT_EQ(table.at(table.find(0)).upper, 0.2);
  EXPECT_EQ(table.size(), 1001u);
  table.clear();
  EXPECT_EQ(table.size(), 0u);
  EXPECT_EQ(table.find(all_ones), kNoState);
  EXPECT_EQ(table.find(0), kNoState);
}

}  // namespace
}  // namespace strata::brtdp
