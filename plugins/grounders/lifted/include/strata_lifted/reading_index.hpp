#pragma once
// Positions of readings by their key, for the joint head's mix: open addressing in flat arrays
// that a thread keeps between calls (cleared, never freed), so mixing allocates nothing once
// the arrays have grown to the largest world seen.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace strata::lifted {

class ReadingIndex {
 public:
  /// The value no key may have.
  static constexpr std::uint64_t kEmpty = ~std::uint64_t{0};
  /// Returned by find() for a key not stored.
  static constexpr std::size_t kAbsent = ~std::size_t{0};

  /// Empties the index, with room for `expected` keys before it grows.
  void clear(std::size_t expected);
  /// The position stored for `key`; stores `position` for it first when it has none.
  std::size_t find_or_insert(std::uint64_t key, std::size_t position);
  /// The position stored for `key`, or kAbsent.
  std::size_t find(std::uint64_t key) const;
  std::size_t size() const { return size_; }

 private:
  std::size_t slot_of(std::uint64_t key) const;
  void grow();

  std::vector<std::uint64_t> keys_;     // kEmpty = a free slot
  std::vector<std::size_t> positions_;  // the position of keys_[i]
  std::size_t size_ = 0;
};

}  // namespace strata::lifted
