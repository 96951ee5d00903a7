#pragma once
/// @file
/// The ensemble training loop shared by the neural grounders: members trained in parallel, each
/// with its own seeded random stream, progress reported after every epoch of every member.

#include <cstdint>
#include <functional>

#include "strata/export.hpp"
#include "strata/nn/random.hpp"

namespace strata::nn {

struct EnsembleTraining {
  int members = 1;
  int threads = 0;         ///< <= 0: the hardware concurrency
  std::uint64_t seed = 0;  ///< member m draws from Random(seed + m * 0x9E3779B97F4A7C15)
  int epochs = 1;
  std::int64_t steps_per_epoch = 0;
  /// (steps done, steps in all) over every member, called serialised; may be empty.
  std::function<void(std::int64_t, std::int64_t)> progress;
};

/// Runs `train_member(member, random, end_epoch)` for every member on up to `training.threads`
/// threads. The member calls `end_epoch()` after each of its epochs, which advances the shared
/// progress. The first exception of a member is rethrown after all have stopped.
STRATA_EXPORT void train_ensemble(
    const EnsembleTraining& training,
    const std::function<void(int member, Random* random, const std::function<void()>& end_epoch)>&
        train_member);

}  // namespace strata::nn
