#pragma once
/// @file
/// A Foxglove WebSocket protocol server (subprotocol foxglove.websocket.v1) on libwebsockets:
/// advertises channels, sends subscribed messages as binary messageData frames and takes the
/// messages clients publish (clientPublish). Every client has a bounded send queue: a client
/// that does not read loses its oldest frames (counted), and a publisher never waits for it.
/// Stream channels (MessageChannel::stream: the robot's pose) are thinned to a wall-clock rate:
/// a simulation running many times faster than real time still sends a viewer only what it can
/// show, and the newest sample of each channel always goes out (at the latest one period later).
/// Publishing only queues: encoding frames and fanning out to clients run on the service thread.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "strata/message_channels.hpp"

namespace strata::foxglove {

struct FoxgloveServerOptions {
  std::string host = "127.0.0.1";
  int port = 8765;
  std::size_t client_queue_frames = 256;  ///< data frames waiting per client; more drop the oldest
  std::string name = "strata";
  /// Messages per second of wall time at most on each stream channel (0: every message). Within
  /// a period the newest sample replaces the one held back; flush_streams() sends it at once.
  double stream_rate_hz = 30.0;
  /// Topics clients may publish on (e.g. "/strata/command"); others are refused with a status.
  std::vector<std::string> client_topics;
};

/// A message a client published on one of FoxgloveServerOptions::client_topics.
struct ClientMessage {
  std::string client;  ///< "ws:127.0.0.1:53422"
  std::string topic;
  std::string payload;
};

struct FoxgloveServerCounters {
  std::uint64_t clients_connected = 0;  ///< since start
  std::uint64_t frames_sent = 0;
  std::uint64_t frames_dropped = 0;           ///< for clients that lagged
  std::uint64_t stream_messages_thinned = 0;  ///< stream samples replaced by a newer one unsent
};

class FoxgloveServer {
 public:
  /// Listens on host:port and starts the service thread. Throws std::runtime_error when it
  /// cannot listen (the message names the address). `on_message` and `log` run on that thread.
  FoxgloveServer(FoxgloveServerOptions options,
                 std::function<void(const ClientMessage&)> on_message,
                 std::function<void(const std::string&)> log);
  ~FoxgloveServer();
  FoxgloveServer(const FoxgloveServer&) = delete;
  FoxgloveServer& operator=(const FoxgloveServer&) = delete;

  /// The channels every client is told about (now and on connecting).
  void advertise(const std::vector<MessageChannel>& channels);
  /// Queues the message for every client subscribed to the channel and keeps it as the channel's
  /// latest, which a client subscribing later gets first. Never blocks on a client.
  void publish(std::uint16_t channel_id, std::uint64_t time_ns, const std::string& payload);
  /// Sends the stream samples held back by the rate now (a run ended: show where it ended).
  void flush_streams();
  FoxgloveServerCounters counters() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace strata::foxglove
