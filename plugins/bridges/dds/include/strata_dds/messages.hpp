#pragma once
/// @file
/// Conversions between Strata's bridge values and the IDL-generated DDS samples, and the
/// checks every incoming command text passes before anything else reads it.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "geometry_msgs.h"
#include "std_msgs.h"
#include "strata/body.hpp"
#include "strata/bridge.hpp"
#include "strata_msgs.h"

namespace strata::dds {

/// Why `text` cannot be a command (empty, longer than `max_bytes`, not UTF-8, control
/// characters), or nullopt when it is acceptable.
std::optional<std::string> command_text_problem(std::string_view text, std::size_t max_bytes);

/// "received", "grounded", ... (the status names on the wire).
std::string status_name(CommandStatus status);
/// The status of a wire code; nullopt for codes outside CommandStatus.
std::optional<CommandStatus> status_from_code(int code);
/// True for the statuses after which nothing more happens to a command.
bool is_terminal(CommandStatus status);

/// Wall-clock time as ROS 2's builtin_interfaces/Time.
builtin_interfaces_msg_dds__Time_ now_stamp();

CommandRequest request_from_sample(const strata_msgs_msg_dds__CommandRequest_& sample);
CommandResult result_from_sample(const strata_msgs_msg_dds__CommandResult_& sample);

/// One status of a command as the server sent it, kept for the results that list them.
struct SentStatus {
  std::uint32_t sequence = 0;  ///< its place in the command's statuses (0 = the first)
  CommandStatus status = CommandStatus::kReceived;
  std::string message;
  builtin_interfaces_msg_dds__Time_ stamp{};
};

/// A status sample of command `id` pointing into `status` and `name` (its status name).
strata_msgs_msg_dds__CommandStatus_ status_sample(const std::string& id, const SentStatus& status,
                                                  const std::string& name);

/// A sample that points into a CommandResult and the command's statuses (and owns the arrays);
/// valid while all three live, which is long enough for dds_write.
class ResultSample {
 public:
  explicit ResultSample(const CommandResult& result, const std::vector<SentStatus>& statuses = {});
  ResultSample(const ResultSample&) = delete;
  ResultSample& operator=(const ResultSample&) = delete;
  const strata_msgs_msg_dds__CommandResult_* get() const { return &sample_; }

 private:
  std::vector<strata_msgs_msg_dds__CommandAlternative_> alternatives_;
  /// Per alternative, its later goals (alternatives_[i].then_goals points into entry i).
  std::vector<std::vector<strata_msgs_msg_dds__CommandAlternativeGoal_>> alternative_goals_;
  std::vector<strata_msgs_msg_dds__CommandGoalResult_> goals_;
  std::vector<std::string> status_names_;  ///< of statuses_ (reserved: never reallocated)
  std::vector<strata_msgs_msg_dds__CommandStatus_> statuses_;
  std::string status_name_;
  strata_msgs_msg_dds__CommandResult_ sample_{};
};

/// A pose sample: header (stamp, frame "map") and the planar pose as position + yaw quaternion.
geometry_msgs_msg_dds__PoseStamped_ pose_sample(const BodyPose& pose, const char* frame_id);
/// The planar pose back from a pose sample (yaw from the quaternion).
BodyPose pose_from_sample(const geometry_msgs_msg_dds__PoseStamped_& sample);
/// The commanded velocity as a ROS 2 Twist (x forward, yaw rate about z).
geometry_msgs_msg_dds__Twist_ twist_sample(const BodySample& sample);

}  // namespace strata::dds
