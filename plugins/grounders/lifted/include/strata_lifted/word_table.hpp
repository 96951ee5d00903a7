#pragma once
// A map from words to a small number (a word id, or bits of word classes), for the lookups
// ground() makes for every token: open addressing in flat arrays with a cheap hash, where
// std::unordered_map hashes with a general-purpose function and divides by a prime.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace strata::lifted {

class WordTable {
 public:
  /// Sets `word`'s value (the last one set wins).
  void set(std::string_view word, std::uint32_t value);
  /// `word`'s value ORed with `bits` (0 when it had none).
  void add_bits(std::string_view word, std::uint32_t bits);
  /// `word`'s value, or `absent` when it has none.
  std::uint32_t get(std::string_view word, std::uint32_t absent) const;
  std::size_t size() const { return words_.size(); }

 private:
  static std::uint64_t hash(std::string_view word);
  /// The slot holding `word`, or the empty slot where it would go.
  std::size_t slot_of(std::string_view word, std::uint64_t hash) const;
  void grow();

  std::vector<std::string> words_;
  std::vector<std::uint32_t> values_;
  std::vector<std::uint32_t> slots_;  // position in words_ + 1; 0 = empty
  std::size_t mask_ = 0;
};

}  // namespace strata::lifted
