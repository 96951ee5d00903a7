#pragma once
/// @file
/// Conversions between Strata's bridge values and the IDL-generated DDS samples, and the
/// checks every incoming command text passes before anything else reads it.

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

/// A sample that points into a CommandResult (and owns the alternatives array); valid while
/// both live, which is long enough for dds_write.
class ResultSample {
 public:
  explicit ResultSample(const CommandResult& result);
  ResultSample(const ResultSample&) = delete;
  ResultSample& operator=(const ResultSample&) = delete;
  const strata_msgs_msg_dds__CommandResult_* get() const { return &sample_; }

 private:
  std::vector<strata_msgs_msg_dds__CommandAlternative_> alternatives_;
  std::vector<strata_msgs_msg_dds__CommandGoalResult_> goals_;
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
