#pragma once
/// @file
/// A small seeded random generator (xoshiro256**) owned by whoever needs randomness, so every
/// network is deterministic for its seed and no global RNG state exists.

#include <array>
#include <cstdint>

#include "strata/export.hpp"

namespace strata::nn {

class STRATA_EXPORT Random {
 public:
  explicit Random(std::uint64_t seed);
  std::uint64_t next_u64();
  /// Uniform in [0, 1) with 53 random bits.
  double uniform();
  /// Standard normal (Box-Muller, no cached second value so the stream is easy to reason about).
  double normal();
  /// Normal(0, stddev) re-drawn while beyond two standard deviations (TensorFlow's rule).
  double truncated_normal(double stddev);

 private:
  std::array<std::uint64_t, 4> state_{};
};

}  // namespace strata::nn
