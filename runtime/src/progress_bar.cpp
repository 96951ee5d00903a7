// Progress on stderr: an in-place bar on a terminal, occasional plain lines otherwise.
#include "strata/runtime/progress_bar.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace strata {

ProgressBar::ProgressBar(std::string label, bool enabled)
    : label_(std::move(label)),
      enabled_(enabled),
      terminal_(stderr_is_terminal()),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_ - std::chrono::seconds(1)) {}

ProgressBar::~ProgressBar() {
  finish();
}

bool ProgressBar::stderr_is_terminal() {
  return isatty(STDERR_FILENO) == 1;
}

std::function<void(std::int64_t, std::int64_t)> ProgressBar::callback() {
  return [this](std::int64_t done, std::int64_t total) { update(done, total); };
}

void ProgressBar::update(std::int64_t done, std::int64_t total) {
  if (!enabled_) return;
  const std::lock_guard<std::mutex> lock(mutex_);
  if (finished_) return;
  done_ = std::max<std::int64_t>(0, done);
  total_ = std::max<std::int64_t>(0, total);
  draw_locked(false);
}

void ProgressBar::finish() {
  if (!enabled_) return;
  const std::lock_guard<std::mutex> lock(mutex_);
  if (finished_) return;
  draw_locked(true);
  finished_ = true;
}

void ProgressBar::draw_locked(bool final_draw) {
  const auto now = std::chrono::steady_clock::now();
  const double elapsed_s = std::chrono::duration<double>(now - start_).count();
  const double fraction =
      total_ > 0 ? std::clamp(static_cast<double>(done_) / static_cast<double>(total_), 0.0, 1.0)
                 : 0.0;
  const int percent = static_cast<int>(fraction * 100.0);
  if (terminal_) {
    // Redraw at most every 50 ms, but always the last state.
    if (!final_draw && done_ < total_ && now - last_draw_ < std::chrono::milliseconds(50)) return;
    last_draw_ = now;
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(fraction * kWidth);
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.append(static_cast<std::size_t>(kWidth - filled), '.');
    std::fprintf(stderr, "\r%s [%s] %3d%%  %lld/%lld  %.1f s", label_.c_str(), bar.c_str(), percent,
                 static_cast<long long>(done_), static_cast<long long>(total_), elapsed_s);
    if (final_draw) std::fputc('\n', stderr);
    std::fflush(stderr);
    return;
  }
  // Not a terminal: one plain line per 10 % step, and one at the end.
  const int decile = percent / 10;
  if (final_draw) {
    if (total_ == 0 && last_plain_decile_ < 0) return;  // nothing was ever reported
    std::fprintf(stderr, "%s: done %lld/%lld in %.1f s\n", label_.c_str(),
                 static_cast<long long>(done_), static_cast<long long>(total_), elapsed_s);
  } else if (decile > last_plain_decile_) {
    last_plain_decile_ = decile;
    std::fprintf(stderr, "%s: %d%% (%lld/%lld, %.1f s)\n", label_.c_str(), percent,
                 static_cast<long long>(done_), static_cast<long long>(total_), elapsed_s);
  } else {
    return;
  }
  std::fflush(stderr);
}

}  // namespace strata
