#pragma once
/// @file
/// Python's random module (MT19937, seeded from an integer, random() and the Python 2 shuffle),
/// so the paper's "random.seed(21); random.shuffle(data)" order is reproduced exactly.

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include "strata/export.hpp"

namespace strata {

class STRATA_EXPORT PythonRandom {
 public:
  explicit PythonRandom(std::uint32_t seed);
  /// random.random(): a double in [0, 1) with 53 random bits.
  double random();
  /// Python 2's random.shuffle: for i from n-1 down to 1, j = int(random() * (i + 1)); swap.
  template <class T>
  void python2_shuffle(std::vector<T>* items) {
    for (std::size_t i = items->size(); i-- > 1;) {
      const std::size_t j = static_cast<std::size_t>(random() * static_cast<double>(i + 1));
      std::swap((*items)[i], (*items)[j]);
    }
  }
  std::uint32_t next_u32();

 private:
  std::array<std::uint32_t, 624> state_{};
  int index_ = 624;
};

}  // namespace strata
