#pragma once
/// @file
/// Elapsed-time helpers for the figures plugins and the runtime report (plan_ms, ground_ms, ...).

#include <time.h>

#include <chrono>

namespace strata {

/// Wall-clock (steady) milliseconds since `since`.
inline double milliseconds_since(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - since)
      .count();
}

/// CPU time the calling thread has used, in seconds. A system call on some virtual machines
/// (~1-2 us), so time batches rather than microsecond operations with it.
inline double thread_cpu_seconds() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + static_cast<double>(now.tv_nsec) * 1e-9;
}

}  // namespace strata
