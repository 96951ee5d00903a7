#pragma once
// Lower/upper value bounds keyed by StateKey: an open-addressing hash table (linear probing,
// power-of-two capacity, load <= 1/2). BRTDP does millions of lookups per solve, where
// std::unordered_map's node allocations and pointer chasing dominate the run time.

#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "strata/mdp.hpp"

namespace strata::brtdp {

/// The bounds of one state. `terminal` is cached so rollouts do not ask the MDP again.
struct StateBounds {
  double lower = 0.0;
  double upper = 1.0;
  bool terminal = false;
};

class BoundTable {
 public:
  explicit BoundTable(std::size_t expected_states = 1024);

  /// Index of `key`'s slot, or kMissing.
  std::size_t find(StateKey key) const;
  /// Inserts `key` with `initial` if absent; returns its slot and whether it was inserted.
  /// Inserting may move every slot: indices from before are invalid afterwards.
  std::size_t insert(StateKey key, const StateBounds& initial, bool* inserted);

  StateBounds& at(std::size_t slot) { return bounds_[slot]; }
  const StateBounds& at(std::size_t slot) const { return bounds_[slot]; }
  std::size_t size() const { return size_; }
  /// Forgets every state but keeps the memory, so a solver can reuse the table.
  void clear();

  static constexpr std::size_t kMissing = std::numeric_limits<std::size_t>::max();

 private:
  // The all-ones key marks an empty slot; a real state with that key lives in its own slot.
  static constexpr StateKey kEmptyKey = std::numeric_limits<StateKey>::max();

  std::size_t slot_of(StateKey key) const;
  void grow();

  std::vector<StateKey> keys_;
  std::vector<StateBounds> bounds_;  // one more than keys_: the last is the all-ones key's slot
  std::size_t mask_ = 0;
  std::size_t size_ = 0;
  bool has_all_ones_key_ = false;
};

}  // namespace strata::brtdp
