#pragma once
/// @file
/// The "foxglove" bridge: a live view of the run for Foxglove (the WebSocket protocol, see
/// foxglove_server.hpp). It shows the scene channels the runtime publishes (PublishesChannels)
/// and takes commands clients publish on /strata/command, which join the same queue as every
/// other bridge's. Statuses, results and poses reach it as channel messages, so its Bridge
/// publish_* calls have nothing left to do.

#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>

#include "strata/bridge.hpp"
#include "strata/message_channels.hpp"
#include "strata_foxglove/foxglove_server.hpp"

namespace strata::foxglove {

/// The bridge's settings, read once in configure.
struct FoxgloveBridgeParams {
  std::string host = "127.0.0.1";
  int port = 8765;
  std::size_t client_queue_frames = 256;
  std::size_t max_command_bytes = 4096;
  std::size_t pending_commands = 64;  ///< commands received but not yet polled; more are refused
  /// Pose, transform and velocity messages per second of wall time at most (0: every sample).
  double stream_rate_hz = 30.0;
  bool quiet = false;
};

class FoxgloveBridge : public Bridge, public PublishesChannels {
 public:
  FoxgloveBridge();
  ~FoxgloveBridge() override;
  static ParameterSchema parameter_schema();
  void configure(const PluginContext& context, const ParameterValues& parameters) override;
  void cleanup() override;

  void poll(std::vector<CommandRequest>* incoming, std::chrono::milliseconds timeout) override;
  void publish_status(const std::string&, CommandStatus, const std::string&) override {}
  void publish_result(const CommandResult&) override {}
  void publish_pose(const BodySample&) override {}

  void advertise_channels(const std::vector<MessageChannel>& channels) override;
  void publish_message(std::uint16_t channel_id, std::uint64_t log_time_ns,
                       const std::string& payload) override;
  void flush_streams() override;

 private:
  void take_command(const ClientMessage& message);
  FoxgloveBridgeParams params_;
  std::unique_ptr<FoxgloveServer> server_;
  std::mutex mutex_;
  std::condition_variable arrived_;
  std::deque<CommandRequest> pending_;
  std::uint64_t next_id_ = 1;
};

}  // namespace strata::foxglove
