#pragma once
/// @file
/// A client of the DDS bridge (used by `strata send`, `strata watch`, the bridge benchmark and
/// the tests): sends commands and receives results, statuses and poses.

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "strata/bridge.hpp"
#include "strata_dds/client_events.hpp"
#include "strata_dds/participant.hpp"

namespace strata::dds {

struct ClientOptions {
  NetworkOptions network;
  std::string name = "strata-client";  ///< sent with each request, for the server's logs
  /// The robot's ROS 2 namespace (the server's `namespace` parameter); "" = the root one.
  std::string robot_namespace;
  bool listen_to_poses = false;
  /// Resend a request when nothing about it was heard for this long, or a status of it waited
  /// that long behind a gap (the server answers a resend with what it last said, its result
  /// listing every status so far, so resending is harmless).
  std::chrono::milliseconds resend_after{500};
};

/// The answer to one request.
struct CallOutcome {
  bool answered = false;  ///< a (final, if asked) result arrived before the timeout
  CommandResult result;
  int resends = 0;
  /// Not answered because the server went away (its DDS participant's liveliness lease, a
  /// few seconds, ran out); `problem` says so.
  bool server_lost = false;
  std::string problem;  ///< why there is no answer ("" when answered)
};

class BridgeClient {
 public:
  /// Throws DdsError / std::invalid_argument when the participant cannot be made.
  explicit BridgeClient(ClientOptions options);
  ~BridgeClient();
  BridgeClient(const BridgeClient&) = delete;
  BridgeClient& operator=(const BridgeClient&) = delete;

  /// Waits until a server's request reader and its result and status writers are matched.
  bool wait_for_server(std::chrono::milliseconds timeout);
  /// Whether a server is matched right now (does not wait).
  bool server_matched() const;
  /// A fresh id: "<name>-<pid>-<random>-<n>".
  std::string next_id();
  /// Publishes on rt/strata/request (as it is: the server checks it).
  void send(const CommandRequest& request);
  /// Publishes plain text on rt/strata/command, as `ros2 topic pub` would. Throws
  /// std::invalid_argument for a text no server accepts (empty, not UTF-8, control
  /// characters): with no id to match on, the client could never see the server's rejection.
  void send_text(const std::string& text);
  /// Waits up to `timeout` for events and returns those that arrived (maybe none), results
  /// before statuses (a result lists the statuses before it), as heard: repeats and gaps
  /// included (StatusLedger puts one command's in order).
  std::vector<ClientEvent> receive(std::chrono::milliseconds timeout);
  /// Sends `request` (it needs an id) and waits for its result: the first one, or with
  /// `until_final` the one with a final status. Every event about it goes to `on_event`, once
  /// and in order: each status of the command (those this client's reader missed are taken
  /// from the result, which lists them), each before the result that follows it.
  /// Gives up early when the server it was talking to goes away (CallOutcome::server_lost).
  /// Throws std::invalid_argument for an id no server accepts (empty is fine: the server
  /// picks one, but then the answer cannot be matched).
  CallOutcome call(const CommandRequest& request, bool until_final,
                   std::chrono::milliseconds timeout,
                   const std::function<void(const ClientEvent&)>& on_event = {});

  int domain_id() const { return participant_->domain_id(); }
  const TopicNames& topics() const { return names_; }

 private:
  void take_results(std::vector<ClientEvent>* events);
  void take_statuses(std::vector<ClientEvent>* events);
  void take_poses(std::vector<ClientEvent>* events);

  ClientOptions options_;
  TopicNames names_;
  std::unique_ptr<Participant> participant_;
  dds_entity_t request_writer_ = 0;
  dds_entity_t command_writer_ = 0;
  dds_entity_t result_reader_ = 0;
  dds_entity_t status_reader_ = 0;
  dds_entity_t pose_reader_ = 0;
  dds_entity_t waitset_ = 0;
  std::string id_prefix_;
  std::uint64_t next_id_ = 1;
};

}  // namespace strata::dds
