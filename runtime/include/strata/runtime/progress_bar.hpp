#pragma once
/// @file
/// A progress bar on stderr for long work (training, cross-validation). Never writes to stdout.
///
/// On a terminal it redraws one line ("label [#####.....]  45%  12/27  3.1 s"); when stderr is
/// not a terminal it prints an occasional plain line (every 10 %), so logs stay readable.

#include <chrono>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>

#include "strata/export.hpp"

namespace strata {

class STRATA_EXPORT ProgressBar {
 public:
  /// `enabled` = false makes every call a no-op (e.g. for --quiet or --json runs).
  explicit ProgressBar(std::string label, bool enabled = true);
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  /// Reports `done` of `total` units. Thread-safe; redraws at most ~20 times a second.
  void update(std::int64_t done, std::int64_t total);
  /// Draws the final state and ends the line. Called by the destructor if not called before.
  void finish();
  /// A callback for TrainOptions::progress / EvaluationOptions::progress that feeds this bar.
  std::function<void(std::int64_t, std::int64_t)> callback();

  /// True when stderr is a terminal (then the bar redraws in place).
  static bool stderr_is_terminal();

 private:
  void draw_locked(bool final_draw);

  std::string label_;
  bool enabled_;
  bool terminal_;
  bool finished_ = false;
  std::int64_t done_ = 0;
  std::int64_t total_ = 0;
  int last_plain_decile_ = -1;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_;
  std::mutex mutex_;
};

}  // namespace strata
