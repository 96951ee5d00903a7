#include "strata_dds/client_events.hpp"

#include <algorithm>
#include <limits>
#include <optional>

#include "strata_dds/messages.hpp"

namespace strata::dds {

namespace {

/// A status arriving this far past a gap means a broken sender, not a lost first status:
/// everything held is shown rather than kept without bound.
constexpr std::size_t kMaxHeldStatuses = 64;

std::string sample_text(const char* text) {
  return text == nullptr ? std::string() : std::string(text);
}

double stamp_seconds(const builtin_interfaces_msg_dds__Time_& stamp) {
  return static_cast<double>(stamp.sec) + 1e-9 * static_cast<double>(stamp.nanosec);
}

}  // namespace

ClientEvent status_event(const strata_msgs_msg_dds__CommandStatus_& sample) {
  ClientEvent event;
  event.kind = ClientEvent::Kind::kStatus;
  event.id = sample_text(sample.id);
  event.status = status_from_code(sample.status).value_or(CommandStatus::kFailed);
  event.message = sample_text(sample.message);
  event.stamp_s = stamp_seconds(sample.stamp);
  event.sequence = sample.sequence_number;
  return event;
}

ClientEvent result_event(const strata_msgs_msg_dds__CommandResult_& sample) {
  ClientEvent event;
  event.kind = ClientEvent::Kind::kResult;
  event.result = result_from_sample(sample);
  event.id = event.result.id;
  event.status = event.result.status;
  event.message = event.result.message;
  event.stamp_s = stamp_seconds(sample.stamp);
  for (std::uint32_t i = 0; i < sample.statuses._length; ++i) {
    ClientEvent status = status_event(sample.statuses._buffer[i]);
    status.id = event.id;  // what the result says is about the result's command
    event.statuses.push_back(std::move(status));
  }
  return event;
}

std::vector<ClientEvent> StatusLedger::admit(const ClientEvent& event) {
  std::vector<ClientEvent> shown;
  if (event.kind == ClientEvent::Kind::kStatus) {
    if (event.sequence < next_ || held_.count(event.sequence) > 0) return shown;  // a repeat
    held_.emplace(event.sequence, event);
    release(
        held_.size() > kMaxHeldStatuses ? std::optional<std::uint64_t>(kEverything) : std::nullopt,
        &shown);
    return shown;
  }
  if (event.kind != ClientEvent::Kind::kResult) return shown;
  // The result lists the command's statuses up to now: those not shown yet come first, and any
  // still missing below the last one listed are not coming (the server no longer has them).
  std::optional<std::uint64_t> through;
  for (const ClientEvent& status : event.statuses) {
    if (status.sequence >= next_) held_.emplace(status.sequence, status);
    through = std::max<std::uint64_t>(through.value_or(0), status.sequence);
  }
  // Nothing follows a final result: show whatever is still held.
  if (is_terminal(event.result.status)) through = kEverything;
  release(through, &shown);
  if (results_shown_.insert(static_cast<int>(event.result.status)).second) {
    shown.push_back(event);
    shown.back().statuses.clear();  // shown above
  }
  return shown;
}

void StatusLedger::release(const std::optional<std::uint64_t> through,
                           std::vector<ClientEvent>* shown) {
  while (!held_.empty()) {
    const auto first = held_.begin();
    const bool listed = through.has_value() && first->first <= *through;
    if (!listed && first->first != next_) return;
    next_ = first->first + 1;
    shown->push_back(std::move(first->second));
    held_.erase(first);
  }
}

ObserverLedger::ObserverLedger(const std::size_t max_commands)
    : max_commands_(std::max<std::size_t>(1, max_commands)) {}

ObserverLedger::Shown& ObserverLedger::shown_of(const std::string& command) {
  const auto [entry, inserted] = shown_.try_emplace(command);
  if (inserted) {
    order_.push_back(command);
    if (order_.size() > max_commands_) {
      shown_.erase(order_.front());
      order_.pop_front();
    }
  }
  return shown_.at(command);
}

std::vector<ClientEvent> ObserverLedger::admit(const ClientEvent& event) {
  if (event.kind == ClientEvent::Kind::kPose) return {event};
  // The status code is part of the key: a reused id's refusal is numbered 0 like the first
  // status of the command that owns the id, and is news.
  const auto key = [](const ClientEvent& status) {
    return (std::uint64_t{status.sequence} << 8) | static_cast<std::uint64_t>(status.status);
  };
  Shown& shown = shown_of(event.robot + "\n" + event.id);
  std::vector<ClientEvent> to_show;
  if (event.kind == ClientEvent::Kind::kStatus) {
    if (shown.statuses.insert(key(event)).second) to_show.push_back(event);
    return to_show;
  }
  for (const ClientEvent& status : event.statuses) {
    if (!shown.statuses.insert(key(status)).second) continue;
    to_show.push_back(status);
    to_show.back().robot = event.robot;
  }
  if (shown.results.insert(static_cast<int>(event.result.status)).second) {
    to_show.push_back(event);
    to_show.back().statuses.clear();
  }
  return to_show;
}

}  // namespace strata::dds
