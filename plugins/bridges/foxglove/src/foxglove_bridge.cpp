#include "strata_foxglove/foxglove_bridge.hpp"

#include <iostream>
#include <nlohmann/json.hpp>

namespace strata::foxglove {

FoxgloveBridge::FoxgloveBridge() = default;

FoxgloveBridge::~FoxgloveBridge() {
  cleanup();
}

ParameterSchema FoxgloveBridge::parameter_schema() {
  using Spec = ParameterSpec;
  return {
      Spec::text("host", "address the live view listens on (loopback by default)", "127.0.0.1"),
      Spec::integer("port", "TCP port of the live view (Foxglove's default is 8765)", 8765, 1,
                    65535),
      Spec::integer("client_queue_frames",
                    "message frames queued per client; a client that lags loses its oldest", 256, 1,
                    1 << 20),
      Spec::integer("max_command_bytes", "longest command a client may publish", 4096, 1, 1 << 20),
      Spec::integer("pending_commands", "commands received but not yet taken by the server", 64, 1,
                    100000),
      Spec::real("stream_rate_hz",
                 "pose, /tf and velocity messages per second of wall time at most (0: every "
                 "sample); the newest is sent, the last of a run always; recordings keep all",
                 30.0, 0.0, 1000.0),
      Spec::boolean("quiet", "no connection log lines on stderr", false),
  };
}

void FoxgloveBridge::configure(const PluginContext&, const ParameterValues& parameters) {
  cleanup();
  params_.host = parameters.get_string("host");
  params_.port = static_cast<int>(parameters.get_int("port"));
  params_.client_queue_frames = static_cast<std::size_t>(parameters.get_int("client_queue_frames"));
  params_.max_command_bytes = static_cast<std::size_t>(parameters.get_int("max_command_bytes"));
  params_.pending_commands = static_cast<std::size_t>(parameters.get_int("pending_commands"));
  params_.stream_rate_hz = parameters.get_double("stream_rate_hz");
  params_.quiet = parameters.get_bool("quiet");
  FoxgloveServerOptions options;
  options.host = params_.host;
  options.port = params_.port;
  options.client_queue_frames = params_.client_queue_frames;
  options.stream_rate_hz = params_.stream_rate_hz;
  options.client_topics = {"/strata/command"};
  std::function<void(const std::string&)> log;
  if (!params_.quiet)
    log = [](const std::string& line) { std::cerr << "[foxglove] " << line << "\n"; };
  server_ = std::make_unique<FoxgloveServer>(
      options, [this](const ClientMessage& message) { take_command(message); }, log);
}

void FoxgloveBridge::cleanup() {
  server_.reset();
}

/// A command is JSON: {"text": "take the chair to the blue room"} with optional "id" and
/// "is_goal" (text is then a formal goal). A bad one is refused, so the client sees why.
void FoxgloveBridge::take_command(const ClientMessage& message) {
  CommandRequest request;
  request.client = message.client;
  try {
    const nlohmann::json command = nlohmann::json::parse(message.payload);
    request.text = command.at("text").get<std::string>();
    request.id = command.value("id", std::string());
    request.is_goal = command.value("is_goal", false);
    if (request.text.size() > params_.max_command_bytes)
      request.refusal = "command of " + std::to_string(request.text.size()) +
                        " bytes; the limit is max_command_bytes " +
                        std::to_string(params_.max_command_bytes);
  } catch (const nlohmann::json::exception& error) {
    request.refusal =
        std::string("expected {\"text\": \"...\"} on /strata/command: ") + error.what();
  }
  const std::lock_guard<std::mutex> lock(mutex_);
  if (request.id.empty()) request.id = "foxglove-" + std::to_string(next_id_++);
  if (pending_.size() >= params_.pending_commands && request.refusal.empty())
    request.refusal = "too many commands waiting (pending_commands " +
                      std::to_string(params_.pending_commands) + ")";
  pending_.push_back(std::move(request));
  arrived_.notify_one();
}

void FoxgloveBridge::poll(std::vector<CommandRequest>* incoming,
                          std::chrono::milliseconds timeout) {
  std::unique_lock<std::mutex> lock(mutex_);
  arrived_.wait_for(lock, timeout, [this] { return !pending_.empty(); });
  while (!pending_.empty()) {
    incoming->push_back(std::move(pending_.front()));
    pending_.pop_front();
  }
}

void FoxgloveBridge::advertise_channels(const std::vector<MessageChannel>& channels) {
  if (server_) server_->advertise(channels);
}

void FoxgloveBridge::publish_message(std::uint16_t channel_id, std::uint64_t log_time_ns,
                                     const std::string& payload) {
  if (server_) server_->publish(channel_id, log_time_ns, payload);
}

void FoxgloveBridge::flush_streams() {
  if (server_) server_->flush_streams();
}

}  // namespace strata::foxglove

STRATA_PLUGIN(strata::foxglove::FoxgloveBridge, kBridge, "foxglove", "0.1.0",
              "Foxglove WebSocket live view: scene channels out, commands in on /strata/command")
