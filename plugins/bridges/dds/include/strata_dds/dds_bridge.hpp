#pragma once
/// @file
/// The "dds" bridge plugin: commands in over Cyclone DDS (ROS 2 std_msgs/String on
/// rt/strata/command, or strata_msgs/CommandRequest with a client-chosen id on
/// rt/strata/request), results, statuses and poses out.

#include <chrono>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "strata/bridge.hpp"
#include "strata/velocity_commands.hpp"
#include "strata_dds/accepted_ids.hpp"
#include "strata_dds/bridge_params.hpp"
#include "strata_dds/messages.hpp"
#include "strata_dds/participant.hpp"

namespace strata::dds {

class DdsBridge final : public Bridge, public ForwardsBaseVelocity {
 public:
  DdsBridge();
  ~DdsBridge() override;

  static ParameterSchema parameter_schema();

  void configure(const PluginContext& context, const ParameterValues& parameters) override;
  void cleanup() override;

  void poll(std::vector<CommandRequest>* incoming, std::chrono::milliseconds timeout) override;
  void publish_status(const std::string& id, CommandStatus status,
                      const std::string& message) override;
  void publish_result(const CommandResult& result) override;
  void publish_pose(const BodySample& sample) override;
  /// Publishes rt/cmd_vel from now on when publish_cmd_vel is auto.
  void forward_base_velocity() override;

 private:
  /// What was said about a request id, so a client's resend gets it again and every result
  /// lists the command's statuses (for a client whose status reader missed some).
  struct Answered {
    std::vector<SentStatus> statuses;  ///< in order; the last kMaxListedStatuses of them
    std::uint32_t next_sequence = 0;
    std::unique_ptr<CommandResult> result;     ///< the last one
    std::optional<std::uint64_t> fingerprint;  ///< of the request, once admitted
  };

  void take_commands(std::vector<CommandRequest>* incoming);
  void take_requests(std::vector<CommandRequest>* incoming);
  /// Checks, dedupes and acknowledges one request; appends it when it is new and well formed.
  void admit(CommandRequest request, std::vector<CommandRequest>* incoming);
  /// For a request id already answered: publishes the last status and result again (same
  /// content), or refuses the request (the id was used for something else). True if handled.
  bool repeat_answer(const CommandRequest& request, std::uint64_t fingerprint);
  /// Passes `request` on marked as refused, so the server answers and counts it.
  void refuse(CommandRequest request, const std::string& message,
              std::vector<CommandRequest>* incoming);
  /// Answers a request whose id already belongs to another command, without touching what
  /// is remembered for that command.
  void refuse_reused_id(const CommandRequest& request, const std::string& message);
  /// Throws DdsError naming the other server when one already serves this namespace.
  void refuse_if_already_served();
  void announce_server();
  /// "strata serve (pid 123 on host, namespace '/robot1', DDS domain 0)".
  std::string server_description() const;
  void write_status(const std::string& id, const SentStatus& status);
  void write_result(const CommandResult& result, const std::vector<SentStatus>& statuses);
  Answered& remember(const std::string& id);
  std::string generated_id();
  void create_cmd_vel_writer();

  std::unique_ptr<Participant> participant_;
  dds_entity_t command_reader_ = 0;
  dds_entity_t request_reader_ = 0;
  dds_entity_t result_writer_ = 0;
  dds_entity_t status_writer_ = 0;
  dds_entity_t pose_writer_ = 0;
  dds_entity_t cmd_vel_writer_ = 0;  ///< 0 unless publishing cmd_vel
  dds_entity_t waitset_ = 0;

  dds_entity_t server_writer_ = 0;  ///< announces this server on names_.server

  BridgeParams params_;
  TopicNames names_;
  double pose_period_s_ = 0.0;
  std::unique_ptr<AcceptedIds> accepted_;  ///< ids ever admitted (durable: at-most-once)
  std::string id_prefix_;
  std::uint64_t next_id_ = 1;

  std::mutex mutex_;  ///< guards answered_, answer_order_ and last_pose_time_
  std::unordered_map<std::string, Answered> answered_;
  std::deque<std::string> answer_order_;
  std::chrono::steady_clock::time_point last_pose_time_{};
};

}  // namespace strata::dds
