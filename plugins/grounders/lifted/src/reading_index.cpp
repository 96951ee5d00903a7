// Open-addressing index of reading keys (see reading_index.hpp).
#include "strata_lifted/reading_index.hpp"

#include <algorithm>
#include <stdexcept>

namespace strata::lifted {

namespace {

constexpr std::size_t kMinSlots = 64;

// Slots for `keys` at a load of at most one half: a power of two.
std::size_t slots_for(std::size_t keys) {
  std::size_t slots = kMinSlots;
  while (slots < 2 * keys) slots *= 2;
  return slots;
}

}  // namespace

void ReadingIndex::clear(std::size_t expected) {
  const std::size_t slots = slots_for(expected);
  if (keys_.size() < slots) {
    keys_.assign(slots, kEmpty);
    positions_.resize(slots);
  } else {
    std::fill(keys_.begin(), keys_.end(), kEmpty);
  }
  size_ = 0;
}

std::size_t ReadingIndex::slot_of(std::uint64_t key) const {
  // Fibonacci hashing, then linear probing; keys_.size() is a power of two.
  const std::size_t mask = keys_.size() - 1;
  std::size_t slot = static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ULL) >> 20) & mask;
  while (keys_[slot] != kEmpty && keys_[slot] != key) slot = (slot + 1) & mask;
  return slot;
}

std::size_t ReadingIndex::find_or_insert(std::uint64_t key, std::size_t position) {
  if (key == kEmpty) throw std::invalid_argument("ReadingIndex: the key kEmpty is reserved");
  if (keys_.empty()) clear(0);
  std::size_t slot = slot_of(key);
  if (keys_[slot] == key) return positions_[slot];
  if (2 * (size_ + 1) > keys_.size()) {
    grow();
    slot = slot_of(key);
  }
  keys_[slot] = key;
  positions_[slot] = position;
  ++size_;
  return position;
}

std::size_t ReadingIndex::find(std::uint64_t key) const {
  if (keys_.empty() || key == kEmpty) return kAbsent;
  const std::size_t slot = slot_of(key);
  return keys_[slot] == key ? positions_[slot] : kAbsent;
}

void ReadingIndex::grow() {
  std::vector<std::uint64_t> keys(keys_.size() * 2, kEmpty);
  std::vector<std::size_t> positions(keys.size());
  keys.swap(keys_);
  positions.swap(positions_);
  for (std::size_t i = 0; i < keys.size(); ++i) {
    if (keys[i] == kEmpty) continue;
    const std::size_t slot = slot_of(keys[i]);
    keys_[slot] = keys[i];
    positions_[slot] = positions[i];
  }
}

}  // namespace strata::lifted
