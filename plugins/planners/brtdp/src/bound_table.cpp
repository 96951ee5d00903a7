#include "strata_brtdp/bound_table.hpp"

#include <algorithm>
#include <bit>

namespace strata::brtdp {

namespace {

// splitmix64's finaliser: packed state keys differ in few low bits, so mix before masking.
inline std::uint64_t mix(std::uint64_t value) {
  value ^= value >> 30;
  value *= 0xbf58476d1ce4e5b9ULL;
  value ^= value >> 27;
  value *= 0x94d049bb133111ebULL;
  value ^= value >> 31;
  return value;
}

}  // namespace

BoundTable::BoundTable(std::size_t expected_states) {
  const std::size_t capacity = std::bit_ceil(std::max<std::size_t>(16, expected_states * 2));
  slot_keys_.assign(capacity, 0);
  slot_ids_.assign(capacity, kNoState);
  mask_ = capacity - 1;
  slots_.reserve(expected_states);
  keys_.reserve(expected_states);
  bounds_.reserve(expected_states);
}

std::size_t BoundTable::slot_of(StateKey key) const {
  std::size_t slot = mix(key) & mask_;
  while (slot_ids_[slot] != kNoState && slot_keys_[slot] != key) slot = (slot + 1) & mask_;
  return slot;
}

StateId BoundTable::find(StateKey key) const {
  return slot_ids_[slot_of(key)];
}

StateId BoundTable::insert(StateKey key, const StateBounds& initial, bool* inserted) {
  std::size_t slot = slot_of(key);
  if (slot_ids_[slot] != kNoState) {
    *inserted = false;
    return slot_ids_[slot];
  }
  if ((keys_.size() + 1) * 2 > slot_ids_.size()) {
    grow();
    slot = slot_of(key);
  }
  const StateId id = static_cast<StateId>(keys_.size());
  slot_keys_[slot] = key;
  slot_ids_[slot] = id;
  slots_.push_back(static_cast<std::uint32_t>(slot));
  keys_.push_back(key);
  bounds_.push_back(initial);
  *inserted = true;
  return id;
}

void BoundTable::grow() {
  const std::size_t capacity = slot_ids_.size() * 2;
  slot_keys_.assign(capacity, 0);
  slot_ids_.assign(capacity, kNoState);
  mask_ = capacity - 1;
  for (std::size_t id = 0; id < keys_.size(); ++id) {
    const std::size_t slot = slot_of(keys_[id]);
    slot_keys_[slot] = keys_[id];
    slot_ids_[slot] = static_cast<StateId>(id);
    slots_[id] = static_cast<std::uint32_t>(slot);
  }
}

void BoundTable::clear() {
  for (const std::uint32_t slot : slots_) slot_ids_[slot] = kNoState;
  slots_.clear();
  keys_.clear();
  bounds_.clear();
}

}  // namespace strata::brtdp
