#pragma once
/// @file
/// The paper's minibatch schedule (spec §2.4): consecutive batches of `batch_size` whose end
/// index is strictly below n, so the tail and a batch ending exactly at n are dropped.

#include <utility>
#include <vector>

#include "strata/export.hpp"

namespace strata::nn {

/// [begin, end) ranges. Data too small for one such batch (n <= batch_size) gives one batch of
/// all n items, so a tiny user corpus still trains.
STRATA_EXPORT std::vector<std::pair<int, int>> paper_minibatches(int n, int batch_size);

}  // namespace strata::nn
