#pragma once
/// @file
/// Runs independent jobs (ensemble members, evaluation folds) on up to `threads` threads; the
/// first exception thrown by a job stops handing out further jobs and is rethrown to the caller
/// after all threads have joined.

#include <functional>

#include "strata/export.hpp"

namespace strata {

/// threads <= 0 means the hardware concurrency.
STRATA_EXPORT void parallel_for(int jobs, int threads, const std::function<void(int job)>& run);

}  // namespace strata
