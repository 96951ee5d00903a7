#include "strata_brtdp/bound_table.hpp"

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
  keys_.assign(capacity, kEmptyKey);
  bounds_.resize(capacity + 1);
  mask_ = capacity - 1;
}

std::size_t BoundTable::slot_of(StateKey key) const {
  std::size_t slot = mix(key) & mask_;
  while (keys_[slot] != kEmptyKey && keys_[slot] != key) slot = (slot + 1) & mask_;
  return slot;
}

std::size_t BoundTable::find(StateKey key) const {
  if (key == kEmptyKey) return has_all_ones_key_ ? keys_.size() : kMissing;
  const std::size_t slot = slot_of(key);
  return keys_[slot] == key ? slot : kMissing;
}

std::size_t BoundTable::insert(StateKey key, const StateBounds& initial, bool* inserted) {
  if (key == kEmptyKey) {
    *inserted = !has_all_ones_key_;
    if (*inserted) {
      has_all_ones_key_ = true;
      bounds_.back() = initial;
      ++size_;
    }
    return keys_.size();
  }
  std::size_t slot = slot_of(key);
  if (keys_[slot] == key) {
    *inserted = false;
    return slot;
  }
  if ((size_ + 1) * 2 > keys_.size()) {
    grow();
    slot = slot_of(key);
  }
  keys_[slot] = key;
  bounds_[slot] = initial;
  ++size_;
  *inserted = true;
  return slot;
}

void BoundTable::grow() {
  std::vector<StateKey> old_keys(keys_.size() * 2, kEmptyKey);
  std::vector<StateBounds> old_bounds(old_keys.size() + 1);
  old_keys.swap(keys_);
  old_bounds.swap(bounds_);
  mask_ = keys_.size() - 1;
  bounds_.back() = old_bounds.back();
  for (std::size_t slot = 0; slot < old_keys.size(); ++slot) {
    if (old_keys[slot] == kEmptyKey) continue;
    const std::size_t target = slot_of(old_keys[slot]);
    keys_[target] = old_keys[slot];
    bounds_[target] = old_bounds[slot];
  }
}

void BoundTable::clear() {
  std::fill(keys_.begin(), keys_.end(), kEmptyKey);
  size_ = 0;
  has_all_ones_key_ = false;
}

}  // namespace strata::brtdp
