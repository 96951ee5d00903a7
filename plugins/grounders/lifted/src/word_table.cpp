// Open-addressing word table (see word_table.hpp).
#include "strata_lifted/word_table.hpp"

namespace strata::lifted {

std::uint64_t WordTable::hash(std::string_view word) {
  // FNV-1a: a few cycles per letter, and words are short.
  std::uint64_t h = 14695981039346656037ull;
  for (const char c : word) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ull;
  }
  return h ^ (h >> 29);
}

std::size_t WordTable::slot_of(std::string_view word, std::uint64_t hash) const {
  std::size_t slot = static_cast<std::size_t>(hash) & mask_;
  while (slots_[slot] != 0 && words_[slots_[slot] - 1] != word) slot = (slot + 1) & mask_;
  return slot;
}

void WordTable::grow() {
  const std::size_t capacity = slots_.empty() ? 64 : 2 * slots_.size();
  slots_.assign(capacity, 0);
  mask_ = capacity - 1;
  for (std::size_t i = 0; i < words_.size(); ++i)
    slots_[slot_of(words_[i], hash(words_[i]))] = static_cast<std::uint32_t>(i + 1);
}

void WordTable::set(std::string_view word, std::uint32_t value) {
  // At most half full, so probe runs stay short.
  if (2 * (words_.size() + 1) > slots_.size()) grow();
  const std::size_t slot = slot_of(word, hash(word));
  if (slots_[slot] != 0) {
    values_[slots_[slot] - 1] = value;
    return;
  }
  words_.emplace_back(word);
  values_.push_back(value);
  slots_[slot] = static_cast<std::uint32_t>(words_.size());
}

void WordTable::add_bits(std::string_view word, std::uint32_t bits) {
  set(word, get(word, 0) | bits);
}

std::uint32_t WordTable::get(std::string_view word, std::uint32_t absent) const {
  if (slots_.empty()) return absent;
  const std::uint32_t at = slots_[slot_of(word, hash(word))];
  return at == 0 ? absent : values_[at - 1];
}

}  // namespace strata::lifted
