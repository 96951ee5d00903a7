#pragma once
/// @file
/// What a bridge client hears (statuses, results, poses) as Strata values, and the ledger that
/// puts one command's statuses in order and fills in the ones a client missed.

#include <cstdint>
#include <deque>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "strata/body.hpp"
#include "strata/bridge.hpp"
#include "strata_msgs.h"

namespace strata::dds {

/// One thing a client heard.
struct ClientEvent {
  enum class Kind { kStatus, kResult, kPose };
  Kind kind = Kind::kStatus;
  std::string id;  ///< command id (status and result)
  CommandStatus status = CommandStatus::kReceived;
  std::string message;   ///< status message
  CommandResult result;  ///< kResult
  BodyPose pose;         ///< kPose
  double stamp_s = 0.0;  ///< the sender's wall-clock time
  /// The robot's namespace, set by clients that listen to several ("/" = the root one);
  /// printed only when set.
  std::string robot;
  /// kStatus: its place in its command's statuses (0 = the first).
  std::uint32_t sequence = 0;
  /// kResult: the command's statuses up to this result, in order (kStatus events).
  std::vector<ClientEvent> statuses;
};

/// A status sample as a kStatus event (an unknown status code reads as "failed").
ClientEvent status_event(const strata_msgs_msg_dds__CommandStatus_& sample);
/// A result sample as a kResult event, with the statuses it carries.
ClientEvent result_event(const strata_msgs_msg_dds__CommandResult_& sample);

/// One command's statuses and results as a client should show them: every status once, in the
/// order of its sequence number, before the result that follows it.
///
/// DDS matches each writer with each reader on its own, so the first statuses of a command a
/// client has just sent can be lost (the server's status writer has not yet matched the
/// client's new reader: volatile samples are not kept for it). A status that arrives after a
/// gap is held back until the missing one arrives or a result carries the command's statuses
/// up to then; a repeated status or result (a resend's answer) is dropped.
class StatusLedger {
 public:
  /// What to show now, in order, given `event` (a status or result of this ledger's command).
  std::vector<ClientEvent> admit(const ClientEvent& event);
  /// Whether a status is held back behind a gap (a resend makes the server send the statuses
  /// again in its last result).
  bool waiting_for_a_gap() const { return !held_.empty(); }

 private:
  static constexpr std::uint64_t kEverything = std::numeric_limits<std::uint64_t>::max();
  /// Moves into `shown`, in order, the held statuses numbered up to `through` and then those
  /// that follow on without a gap.
  void release(std::optional<std::uint64_t> through, std::vector<ClientEvent>* shown);

  std::uint64_t next_ = 0;  ///< the statuses before this one have been shown (or skipped)
  std::map<std::uint64_t, ClientEvent> held_;
  std::set<int> results_shown_;  ///< status codes of the results shown (a command has ~2)
};

/// What an observer of every command (`strata watch`) shows: each status once, as it arrives
/// (nothing is held back: a command may have started before the observer listened), and before
/// a result the statuses it lists that were not shown (the observer's reader missed them). A
/// repeated status or result (a resend's answer) is dropped. Poses pass through.
class ObserverLedger {
 public:
  /// Remembers what was shown of the last `max_commands` commands.
  explicit ObserverLedger(std::size_t max_commands = 1024);
  /// What to show now, in order, given `event` (of any command; `robot` tells apart commands
  /// of several robots).
  std::vector<ClientEvent> admit(const ClientEvent& event);

 private:
  struct Shown {
    std::set<std::uint64_t> statuses;  ///< sequence number and status code
    std::set<int> results;             ///< status codes
  };
  Shown& shown_of(const std::string& command);

  std::size_t max_commands_;
  std::map<std::string, Shown> shown_;
  std::deque<std::string> order_;  ///< commands in the order first heard, for forgetting
};

}  // namespace strata::dds
