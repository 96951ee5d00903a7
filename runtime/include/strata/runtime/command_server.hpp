#pragma once
/// @file
/// The serve loop behind `strata serve`: commands from a bridge are grounded (or bound) at
/// once and answered, then queued (bounded) for one worker that plans and executes them.
/// "stop" / "cancel" preempt the running command.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "strata/bridge.hpp"
#include "strata/export.hpp"

namespace strata {

class SceneStream;

class Session;

struct CommandServerOptions {
  /// Commands accepted but not yet executing; one more is rejected with "queue full".
  std::size_t queue_depth = 16;
  /// Answer the grounding and stop there (no planning or execution); for benchmarks.
  bool ground_only = false;
  /// How long one bridge poll may block.
  std::chrono::milliseconds poll_timeout{50};
  /// One line per notable event (received, rejected, finished); empty = silent.
  std::function<void(const std::string&)> log;
  /// Also shows every status, result, pose, plan and primitive here (a live view, a
  /// recording); must outlive the server. nullptr = none.
  SceneStream* scene = nullptr;
};

/// What the server has done so far.
struct CommandServerCounters {
  std::uint64_t received = 0;
  std::uint64_t grounded = 0;
  std::uint64_t rejected = 0;  ///< including queue-full rejections
  std::uint64_t queue_full = 0;
  std::uint64_t succeeded = 0;
  std::uint64_t failed = 0;
  std::uint64_t preempted = 0;
};

class STRATA_EXPORT CommandServer {
 public:
  /// Both must outlive the server. Starts the worker thread.
  CommandServer(Session& session, Bridge& bridge, CommandServerOptions options);
  /// Preempts the running command, drops the queue and joins the worker.
  ~CommandServer();
  CommandServer(const CommandServer&) = delete;
  CommandServer& operator=(const CommandServer&) = delete;

  /// Polls the bridge once and handles what arrived.
  void serve_once();
  /// Serves until `stop` becomes true.
  void serve(const std::atomic<bool>& stop);
  CommandServerCounters counters() const;

  /// True for the texts that preempt instead of being grounded ("stop", "Cancel!", ...).
  static bool is_stop_text(const std::string& text);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace strata
