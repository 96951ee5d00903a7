#pragma once
// The states a BRTDP solve has seen: their lower/upper bounds and their expanded transitions,
// in dense arrays indexed by a state id, with an open-addressing hash index (linear probing,
// power-of-two capacity, load <= 1/2) from StateKey to id. Ids never move, so a state's
// successors are stored once as ids and every later backup is plain array work: no hashing and
// no calls into the MDP. std::unordered_map's node allocations made the same solve ~2x slower.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "strata/mdp.hpp"

namespace strata::brtdp {

using StateId = std::int32_t;
inline constexpr StateId kNoState = -1;

/// The bounds of one state, and where its transitions are (edges [first_edge, end_edge)).
struct StateBounds {
  double lower = 0.0;
  double upper = 1.0;
  bool terminal = false;
  std::int32_t first_edge = -1;  ///< -1 until the state is expanded
  std::int32_t end_edge = -1;
};

/// One outcome of one action, with the successor as an id.
struct Edge {
  StateId next = kNoState;
  std::int32_t action = 0;
  double probability = 1.0;
  double reward = 0.0;
};

class BoundTable {
 public:
  explicit BoundTable(std::size_t expected_states = 64);

  /// The id of `key`, or kNoState.
  StateId find(StateKey key) const;
  /// Adds `key` with `initial` if absent; returns its id and whether it was added. Ids are
  /// dense (0, 1, 2, ...) and stable, but references from at() are invalidated by an insert.
  StateId insert(StateKey key, const StateBounds& initial, bool* inserted);

  StateBounds& at(StateId id) { return bounds_[static_cast<std::size_t>(id)]; }
  const StateBounds& at(StateId id) const { return bounds_[static_cast<std::size_t>(id)]; }
  StateKey key_of(StateId id) const { return keys_[static_cast<std::size_t>(id)]; }
  std::size_t size() const { return keys_.size(); }
  /// Hash slots allocated (twice the states it holds before growing, at least).
  std::size_t capacity() const { return slot_ids_.size(); }
  /// Forgets every state but keeps the memory; costs O(states), not O(capacity).
  void clear();

 private:
  std::size_t slot_of(StateKey key) const;
  void grow();

  std::vector<StateKey> slot_keys_;
  std::vector<StateId> slot_ids_;  // kNoState = empty slot
  std::size_t mask_ = 0;
  std::vector<std::uint32_t> slots_;  // by id: where its key is in the hash index
  std::vector<StateKey> keys_;        // by id
  std::vector<StateBounds> bounds_;   // by id
};

}  // namespace strata::brtdp
