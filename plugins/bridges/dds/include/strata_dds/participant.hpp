#pragma once
/// @file
/// A Cyclone DDS participant on a domain configured from NetworkOptions, the bridge's topic
/// names (ROS 2's "rt/" mangling) and its QoS profiles.

#include <dds/dds.h>

#include <map>
#include <memory>
#include <stdexcept>
#include <string>

#include "strata_dds/cyclone_config.hpp"

namespace strata::dds {

/// DDS topic names of the ROS 2 topics the bridge uses.
inline constexpr const char* kCommandTopic = "rt/strata/command";  ///< std_msgs/String
inline constexpr const char* kRequestTopic = "rt/strata/request";  ///< strata_msgs/CommandRequest
inline constexpr const char* kResultTopic = "rt/strata/result";    ///< strata_msgs/CommandResult
inline constexpr const char* kStatusTopic = "rt/strata/status";    ///< strata_msgs/CommandStatus
inline constexpr const char* kPoseTopic = "rt/strata/pose";        ///< geometry_msgs/PoseStamped
inline constexpr const char* kCmdVelTopic = "rt/cmd_vel";          ///< geometry_msgs/Twist

/// The DDS topic names of one robot's bridge. A robot namespace "robot1" puts them under
/// "rt/robot1/..." as ROS 2 does for a node in namespace /robot1, so several robots share a
/// domain; the empty namespace gives the names above.
struct TopicNames {
  std::string command, request, result, status, pose, cmd_vel;
  /// Where a server announces itself (std_msgs/String, transient-local): a second server for
  /// the same namespace sees the first and refuses to start.
  std::string server;
};

/// Why `robot_namespace` is not a ROS 2 namespace (letters, digits, '_' and '/'-separated
/// parts, each not starting with a digit), or "" when it is. Leading/trailing '/' are allowed.
std::string namespace_problem(const std::string& robot_namespace);
/// The namespace without leading or trailing '/' ("/robot1/" -> "robot1").
std::string normalized_namespace(const std::string& robot_namespace);
/// Throws std::invalid_argument (saying what is wrong) for a bad namespace.
TopicNames topic_names(const std::string& robot_namespace);

/// A DDS call failed; the message names the call and Cyclone's return code.
class DdsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Throws DdsError("<what>: <Cyclone's text>") when `code` is negative; returns it otherwise.
dds_return_t check_dds(dds_return_t code, const std::string& what);

/// Owns a dds_qos_t.
class Qos {
 public:
  Qos();
  ~Qos();
  Qos(const Qos&) = delete;
  Qos& operator=(const Qos&) = delete;
  dds_qos_t* get() const { return qos_; }

 private:
  dds_qos_t* qos_;
};

/// ROS 2's default profile (rmw_qos_profile_default): reliable, volatile, keep-last 10.
std::unique_ptr<Qos> ros_default_qos();
/// ROS 2's sensor-data profile: best effort, volatile, keep-last 5.
std::unique_ptr<Qos> sensor_data_qos();
/// Reliable and volatile like ROS 2's default (so it matches ROS 2 endpoints) but keep-all,
/// bounded to `max_samples`: reliable flow control instead of silently overwriting samples.
/// Writers with it have transport priority 1, which makes Cyclone deliver their samples
/// synchronously on the receiving side.
std::unique_ptr<Qos> reliable_keep_all_qos(int max_samples);

/// Reliable, volatile, keep-last `depth`: a writer whose history never blocks on a reader that
/// does not acknowledge (older samples are dropped for that reader instead).
std::unique_ptr<Qos> reliable_keep_last_qos(int depth);

/// A participant; several in one process share the process's domain instance, which must
/// then have the same configuration.
class Participant {
 public:
  /// Throws DdsError (participant refused, e.g. bad security documents) or
  /// std::invalid_argument (bad options).
  explicit Participant(const NetworkOptions& options);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  dds_entity_t handle() const { return participant_; }
  int domain_id() const { return domain_id_; }
  /// The topic of this name (created on first use).
  dds_entity_t topic(const dds_topic_descriptor_t& descriptor, const std::string& name);

 private:
  struct Domain;
  std::shared_ptr<Domain> domain_;
  int domain_id_ = 0;
  dds_entity_t participant_ = 0;
  std::map<std::string, dds_entity_t> topics_;
};

}  // namespace strata::dds
