#include "strata_dds/messages.hpp"

#include <chrono>
#include <cmath>

namespace strata::dds {

namespace {

std::string text_of(const char* text) {
  return text == nullptr ? std::string() : std::string(text);
}

char* mutable_text(const std::string& text) {
  return const_cast<char*>(text.c_str());
}

// Length of the UTF-8 sequence starting at `text[i]`, or 0 when it is not valid UTF-8
// (overlong forms, surrogates and code points above U+10FFFF are invalid).
std::size_t utf8_sequence_length(std::string_view text, const std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char lead = byte(i);
  if (lead < 0x80) return 1;
  std::size_t length = 0;
  std::uint32_t code = 0;
  if ((lead & 0xE0) == 0xC0) {
    length = 2;
    code = lead & 0x1F;
  } else if ((lead & 0xF0) == 0xE0) {
    length = 3;
    code = lead & 0x0F;
  } else if ((lead & 0xF8) == 0xF0) {
    length = 4;
    code = lead & 0x07;
  } else {
    return 0;
  }
  if (i + length > text.size()) return 0;
  for (std::size_t k = 1; k < length; ++k) {
    if ((byte(i + k) & 0xC0) != 0x80) return 0;
    code = (code << 6) | (byte(i + k) & 0x3F);
  }
  static constexpr std::uint32_t kSmallest[] = {0, 0, 0x80, 0x800, 0x10000};
  if (code < kSmallest[length] || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) return 0;
  return length;
}

}  // namespace

std::optional<std::string> command_text_problem(std::string_view text,
                                                const std::size_t max_bytes) {
  if (text.size() > max_bytes) {
    return "command is " + std::to_string(text.size()) + " bytes long (the limit is " +
           std::to_string(max_bytes) + ")";
  }
  bool only_space = true;
  for (std::size_t i = 0; i < text.size();) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c < 0x20 && c != '\t' && c != '\n' && c != '\r') {
      return "command has a control character (code " + std::to_string(c) + ") at byte " +
             std::to_string(i);
    }
    const std::size_t length = utf8_sequence_length(text, i);
    if (length == 0) return "command is not valid UTF-8 (at byte " + std::to_string(i) + ")";
    if (!(c == ' ' || c == '\t' || c == '\n' || c == '\r')) only_space = false;
    i += length;
  }
  if (only_space) return std::string("command is empty");
  return std::nullopt;
}

std::string status_name(const CommandStatus status) {
  return to_string(status);
}

std::optional<CommandStatus> status_from_code(const int code) {
  if (code < static_cast<int>(CommandStatus::kReceived) ||
      code > static_cast<int>(CommandStatus::kPreempted)) {
    return std::nullopt;
  }
  return static_cast<CommandStatus>(code);
}

bool is_terminal(const CommandStatus status) {
  return status == CommandStatus::kRejected || status == CommandStatus::kSucceeded ||
         status == CommandStatus::kFailed || status == CommandStatus::kPreempted;
}

builtin_interfaces_msg_dds__Time_ now_stamp() {
  const auto since_epoch = std::chrono::system_clock::now().time_since_epoch();
  const auto seconds = std::chrono::duration_cast<std::chrono::seconds>(since_epoch);
  const auto nanoseconds =
      std::chrono::duration_cast<std::chrono::nanoseconds>(since_epoch - seconds);
  builtin_interfaces_msg_dds__Time_ stamp{};
  stamp.sec = static_cast<std::int32_t>(seconds.count());
  stamp.nanosec = static_cast<std::uint32_t>(nanoseconds.count());
  return stamp;
}

CommandRequest request_from_sample(const strata_msgs_msg_dds__CommandRequest_& sample) {
  CommandRequest request;
  request.id = text_of(sample.id);
  request.text = text_of(sample.text);
  request.is_goal = sample.is_goal;
  request.client = text_of(sample.client);
  return request;
}

CommandResult result_from_sample(const strata_msgs_msg_dds__CommandResult_& sample) {
  CommandResult result;
  result.id = text_of(sample.id);
  result.text = text_of(sample.text);
  result.status = status_from_code(sample.status).value_or(CommandStatus::kFailed);
  result.message = text_of(sample.message);
  result.level = text_of(sample.level);
  result.lifted = text_of(sample.lifted);
  result.grounded = text_of(sample.grounded);
  result.probability = sample.probability;
  for (std::uint32_t i = 0; i < sample.alternatives._length; ++i) {
    const strata_msgs_msg_dds__CommandAlternative_& alternative = sample.alternatives._buffer[i];
    CommandAlternative read{
        text_of(alternative.level), text_of(alternative.lifted), alternative.probability, {}};
    for (std::uint32_t g = 0; g < alternative.then_goals._length; ++g) {
      const strata_msgs_msg_dds__CommandAlternativeGoal_& later = alternative.then_goals._buffer[g];
      read.then.push_back({text_of(later.level), text_of(later.lifted)});
    }
    result.alternatives.push_back(std::move(read));
  }
  result.ground_ms = sample.ground_ms;
  result.plan_ms = sample.plan_ms;
  result.execute_ms = sample.execute_ms;
  result.steps = sample.steps;
  for (std::uint32_t i = 0; i < sample.goals._length; ++i) {
    const strata_msgs_msg_dds__CommandGoalResult_& goal = sample.goals._buffer[i];
    result.goals.push_back({text_of(goal.level), text_of(goal.lifted), text_of(goal.grounded),
                            goal.reached, text_of(goal.failure_kind), text_of(goal.failure_detail),
                            goal.steps, goal.plan_ms});
  }
  return result;
}

strata_msgs_msg_dds__CommandStatus_ status_sample(const std::string& id, const SentStatus& status,
                                                  const std::string& name) {
  strata_msgs_msg_dds__CommandStatus_ sample{};
  sample.stamp = status.stamp;
  sample.id = mutable_text(id);
  sample.status = static_cast<std::uint8_t>(status.status);
  sample.status_name = mutable_text(name);
  sample.message = mutable_text(status.message);
  sample.sequence_number = status.sequence;
  return sample;
}

ResultSample::ResultSample(const CommandResult& result, const std::vector<SentStatus>& statuses)
    : status_name_(status_name(result.status)) {
  status_names_.reserve(statuses.size());
  for (const SentStatus& status : statuses) {
    status_names_.push_back(status_name(status.status));
    statuses_.push_back(status_sample(result.id, status, status_names_.back()));
  }
  alternative_goals_.resize(result.alternatives.size());
  for (std::size_t i = 0; i < result.alternatives.size(); ++i) {
    const CommandAlternative& alternative = result.alternatives[i];
    std::vector<strata_msgs_msg_dds__CommandAlternativeGoal_>& later = alternative_goals_[i];
    for (const CommandAlternativeGoal& goal : alternative.then)
      later.push_back({mutable_text(goal.level), mutable_text(goal.lifted)});
    strata_msgs_msg_dds__CommandAlternative_ entry{};
    entry.level = mutable_text(alternative.level);
    entry.lifted = mutable_text(alternative.lifted);
    entry.probability = alternative.probability;
    entry.then_goals._buffer = later.empty() ? nullptr : later.data();
    entry.then_goals._length = static_cast<std::uint32_t>(later.size());
    entry.then_goals._maximum = static_cast<std::uint32_t>(later.size());
    entry.then_goals._release = false;
    alternatives_.push_back(entry);
  }
  for (const CommandGoalResult& goal : result.goals) {
    strata_msgs_msg_dds__CommandGoalResult_ entry{};
    entry.level = mutable_text(goal.level);
    entry.lifted = mutable_text(goal.lifted);
    entry.grounded = mutable_text(goal.grounded);
    entry.reached = goal.reached;
    entry.failure_kind = mutable_text(goal.failure_kind);
    entry.failure_detail = mutable_text(goal.failure_detail);
    entry.steps = goal.steps;
    entry.plan_ms = goal.plan_ms;
    goals_.push_back(entry);
  }
  sample_.stamp = now_stamp();
  sample_.id = mutable_text(result.id);
  sample_.text = mutable_text(result.text);
  sample_.status = static_cast<std::uint8_t>(result.status);
  sample_.status_name = mutable_text(status_name_);
  sample_.message = mutable_text(result.message);
  sample_.level = mutable_text(result.level);
  sample_.lifted = mutable_text(result.lifted);
  sample_.grounded = mutable_text(result.grounded);
  sample_.probability = result.probability;
  sample_.alternatives._buffer = alternatives_.empty() ? nullptr : alternatives_.data();
  sample_.alternatives._length = static_cast<std::uint32_t>(alternatives_.size());
  sample_.alternatives._maximum = static_cast<std::uint32_t>(alternatives_.size());
  sample_.alternatives._release = false;
  sample_.ground_ms = result.ground_ms;
  sample_.plan_ms = result.plan_ms;
  sample_.execute_ms = result.execute_ms;
  sample_.steps = result.steps;
  sample_.goals._buffer = goals_.empty() ? nullptr : goals_.data();
  sample_.goals._length = static_cast<std::uint32_t>(goals_.size());
  sample_.goals._maximum = static_cast<std::uint32_t>(goals_.size());
  sample_.goals._release = false;
  sample_.statuses._buffer = statuses_.empty() ? nullptr : statuses_.data();
  sample_.statuses._length = static_cast<std::uint32_t>(statuses_.size());
  sample_.statuses._maximum = static_cast<std::uint32_t>(statuses_.size());
  sample_.statuses._release = false;
}

geometry_msgs_msg_dds__PoseStamped_ pose_sample(const BodyPose& pose, const char* frame_id) {
  geometry_msgs_msg_dds__PoseStamped_ sample{};
  sample.header.stamp = now_stamp();
  sample.header.frame_id = const_cast<char*>(frame_id);
  sample.pose.position.x = pose.x_m;
  sample.pose.position.y = pose.y_m;
  sample.pose.orientation.z = std::sin(pose.yaw_rad / 2.0);
  sample.pose.orientation.w = std::cos(pose.yaw_rad / 2.0);
  return sample;
}

BodyPose pose_from_sample(const geometry_msgs_msg_dds__PoseStamped_& sample) {
  const auto& q = sample.pose.orientation;
  BodyPose pose;
  pose.x_m = sample.pose.position.x;
  pose.y_m = sample.pose.position.y;
  pose.yaw_rad = std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
  return pose;
}

geometry_msgs_msg_dds__Twist_ twist_sample(const BodySample& sample) {
  geometry_msgs_msg_dds__Twist_ twist{};
  twist.linear.x = sample.linear_velocity_mps;
  twist.angular.z = sample.angular_velocity_radps;
  return twist;
}

}  // namespace strata::dds
