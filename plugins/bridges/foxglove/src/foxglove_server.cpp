// The Foxglove WebSocket server. libwebsockets is single-threaded: only its service thread
// touches connections; publishers queue frames under the mutex and wake it with
// lws_cancel_service, the one call lws allows from other threads.
#include "strata_foxglove/foxglove_server.hpp"

#include <libwebsockets.h>

#include <atomic>
#include <chrono>
#include <deque>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <thread>

namespace strata::foxglove {

namespace {

using nlohmann::json;

constexpr const char* kSubprotocol = "foxglove.websocket.v1";
constexpr std::uint8_t kMessageDataOpcode = 0x01;    // server -> client binary
constexpr std::uint8_t kClientMessageOpcode = 0x01;  // client -> server binary
constexpr int kFramesPerWritable = 64;

using Clock = std::chrono::steady_clock;

/// A published message on its way to the service thread, which encodes and fans it out.
struct Outgoing {
  std::uint16_t channel = 0;
  std::uint64_t time_ns = 0;
  std::string payload;
};

/// A stream channel's rate limit: the newest sample not yet sent, and when the next may go.
struct StreamState {
  Clock::time_point next_send{};
  bool held = false;
  Outgoing newest;
};

struct Frame {
  std::string bytes;  ///< LWS_PRE bytes of room, then the payload
  bool binary = false;
  bool data = false;  ///< a message frame (may be dropped), else a control frame
};

Frame make_frame(const std::string& payload, bool binary, bool data) {
  Frame frame{std::string(LWS_PRE, '\0'), binary, data};
  frame.bytes += payload;
  return frame;
}

template <typename T>
void put_le(std::string& out, T value) {
  for (std::size_t i = 0; i < sizeof(T); ++i)
    out.push_back(static_cast<char>((value >> (8 * i)) & 0xFF));
}

std::string status_op(int level, const std::string& message) {
  return json{{"op", "status"}, {"level", level}, {"message", message}}.dump();
}

}  // namespace

struct Client {
  std::string name;
  std::map<std::uint32_t, std::uint16_t> subscriptions;  ///< subscription id -> channel
  std::map<std::uint32_t, std::string> client_channels;  ///< client channel id -> topic
  std::deque<Frame> queue;
  std::size_t data_frames = 0;
  std::string incoming;  ///< a message arriving in fragments
  std::uint64_t sent = 0, dropped = 0;
};

struct FoxgloveServer::Impl {
  /// The service thread's timer that sends held stream samples; lws calls back with `timer`.
  struct FlushTimer {
    lws_sorted_usec_list_t timer{};  // first: the callback gets its address
    Impl* owner = nullptr;
    bool scheduled = false;  ///< service thread only
  };

  FoxgloveServerOptions options;
  std::function<void(const ClientMessage&)> on_message;
  std::function<void(const std::string&)> log;
  mutable std::mutex mutex;  ///< guards everything below but the lws context
  std::map<lws*, std::unique_ptr<Client>> clients;
  std::vector<MessageChannel> channels;
  std::map<std::uint16_t, std::pair<std::uint64_t, std::string>> latest;
  std::vector<Outgoing> outbox;                  ///< published, not yet fanned out
  std::map<std::uint16_t, StreamState> streams;  ///< the stream channels (when thinned)
  /// A sample is held: the timer is scheduled, or the service thread was woken to schedule it.
  bool flush_armed = false;
  FlushTimer flush_timer;
  FoxgloveServerCounters counters;
  std::vector<lws_protocols> protocols;
  lws_context* context = nullptr;
  std::atomic<bool> stopping{false};
  /// A wakeup of the service thread is on its way: publishers need not send another.
  std::atomic<bool> wake_pending{false};
  std::thread service;

  void wake() {
    if (!wake_pending.exchange(true)) lws_cancel_service(context);
  }

  void say(const std::string& line) const {
    if (log) log(line);
  }
  std::string advertise_op() const;
  void push(Client& client, Frame frame);
  void queue_message(Client& client, std::uint32_t subscription, std::uint64_t time_ns,
                     const std::string& payload);
  void fan_out(const Outgoing& message);
  Clock::duration stream_period() const;
  Clock::duration held_grace() const;
  void send_held_streams(Clock::time_point now, bool all);
  void drain_outbox();
  void schedule_flush();
  static void on_flush_timer(lws_sorted_usec_list_t* timer);
  void on_text(lws* wsi, Client& client, const std::string& text);
  void on_binary(Client& client, const std::string& bytes);
  int write_one(lws* wsi);
  static int callback(lws* wsi, lws_callback_reasons reason, void* user, void* in, size_t length);
};

std::string FoxgloveServer::Impl::advertise_op() const {
  json list = json::array();
  for (const MessageChannel& channel : channels) {
    list.push_back({{"id", channel.id},
                    {"topic", channel.topic},
                    {"encoding", channel.message_encoding},
                    {"schemaName", channel.schema_name},
                    {"schema", channel.schema},
                    {"schemaEncoding", channel.schema_encoding}});
  }
  return json{{"op", "advertise"}, {"channels", list}}.dump();
}

void FoxgloveServer::Impl::push(Client& client, Frame frame) {
  if (frame.data) {
    // Bounded: a client that does not keep up loses its oldest frames, the newest still go out.
    while (client.data_frames >= options.client_queue_frames) {
      auto oldest = client.queue.begin();
      while (oldest != client.queue.end() && !oldest->data) ++oldest;
      if (oldest == client.queue.end()) break;
      client.queue.erase(oldest);
      --client.data_frames;
      ++client.dropped;
      ++counters.frames_dropped;
    }
    ++client.data_frames;
  }
  client.queue.push_back(std::move(frame));
}

void FoxgloveServer::Impl::queue_message(Client& client, std::uint32_t subscription,
                                         std::uint64_t time_ns, const std::string& payload) {
  std::string bytes;
  bytes.reserve(13 + payload.size());
  put_le<std::uint8_t>(bytes, kMessageDataOpcode);
  put_le<std::uint32_t>(bytes, subscription);
  put_le<std::uint64_t>(bytes, time_ns);
  bytes += payload;
  push(client, make_frame(bytes, true, true));
}

void FoxgloveServer::Impl::fan_out(const Outgoing& message) {
  for (auto& [connection, client] : clients) {
    for (const auto& [subscription, channel] : client->subscriptions) {
      if (channel == message.channel)
        queue_message(*client, subscription, message.time_ns, message.payload);
    }
  }
}

Clock::duration FoxgloveServer::Impl::stream_period() const {
  return std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(1.0 / options.stream_rate_hz));
}

/// How long after its period a held sample waits for a newer one before the timer sends it: a
/// fast run's next sample comes sooner and goes at once (fresh, not the held one); a real-time
/// body's sample that came a little early, or the last before a pause, is sent then.
Clock::duration FoxgloveServer::Impl::held_grace() const {
  return std::min<Clock::duration>(stream_period() / 2, std::chrono::milliseconds(5));
}

/// Moves held stream samples due by `due` (or all of them) to the outbox. Under mutex.
void FoxgloveServer::Impl::send_held_streams(Clock::time_point due, bool all) {
  const Clock::time_point now = Clock::now();
  for (auto& [channel, stream] : streams) {
    if (!stream.held || (!all && due < stream.next_send)) continue;
    stream.next_send = now + stream_period();
    stream.held = false;
    outbox.push_back(std::move(stream.newest));
  }
}

/// Service thread, under mutex: encodes what was published for the clients that subscribed.
void FoxgloveServer::Impl::drain_outbox() {
  std::vector<Outgoing> messages;
  messages.swap(outbox);
  for (const Outgoing& message : messages) fan_out(message);
  for (const auto& [connection, client] : clients) {
    if (!client->queue.empty()) lws_callback_on_writable(connection);
  }
}

/// Service thread, under mutex: runs the timer when the earliest held sample is due.
void FoxgloveServer::Impl::schedule_flush() {
  if (flush_timer.scheduled) return;
  std::optional<Clock::time_point> earliest;
  for (const auto& [channel, stream] : streams) {
    if (stream.held && (!earliest || stream.next_send < *earliest)) earliest = stream.next_send;
  }
  if (!earliest) {
    flush_armed = false;  // the next held sample wakes the service thread again
    return;
  }
  const auto wait = std::chrono::duration_cast<std::chrono::microseconds>(*earliest + held_grace() -
                                                                          Clock::now());
  flush_timer.scheduled = true;
  lws_sul_schedule(context, 0, &flush_timer.timer, &Impl::on_flush_timer,
                   std::max<lws_usec_t>(1, wait.count()));
}

void FoxgloveServer::Impl::on_flush_timer(lws_sorted_usec_list_t* timer) {
  Impl& self = *reinterpret_cast<FlushTimer*>(timer)->owner;
  const std::lock_guard<std::mutex> lock(self.mutex);
  self.flush_timer.scheduled = false;
  self.send_held_streams(Clock::now() - self.held_grace(), false);
  self.drain_outbox();
  self.schedule_flush();  // samples held since, or not yet due
}

void FoxgloveServer::Impl::on_text(lws* wsi, Client& client, const std::string& text) {
  json op;
  try {
    op = json::parse(text);
    const std::string name = op.at("op").get<std::string>();
    if (name == "subscribe") {
      for (const json& subscription : op.at("subscriptions")) {
        const auto id = subscription.at("id").get<std::uint32_t>();
        const auto channel = subscription.at("channelId").get<std::uint16_t>();
        client.subscriptions[id] = channel;
        // The channel's latest message first: the map is published once, at start.
        if (const auto it = latest.find(channel); it != latest.end())
          queue_message(client, id, it->second.first, it->second.second);
      }
    } else if (name == "unsubscribe") {
      for (const json& id : op.at("subscriptionIds"))
        client.subscriptions.erase(id.get<std::uint32_t>());
    } else if (name == "advertise" || name == "clientAdvertise") {  // the older name too
      for (const json& channel : op.at("channels")) {
        const std::string topic = channel.at("topic").get<std::string>();
        const std::string encoding = channel.value("encoding", "");
        bool allowed = false;
        for (const std::string& accepted : options.client_topics)
          allowed = allowed || accepted == topic;
        if (!allowed || encoding != "json") {
          push(client, make_frame(status_op(2, "cannot publish on " + topic + " (" + encoding +
                                                   "): only json on /strata/command is taken"),
                                  false, false));
          continue;
        }
        client.client_channels[channel.at("id").get<std::uint32_t>()] = topic;
      }
    } else if (name == "unadvertise" || name == "clientUnadvertise") {
      for (const json& id : op.at("channelIds"))
        client.client_channels.erase(id.get<std::uint32_t>());
    } else {
      push(client, make_frame(status_op(1, "unsupported op '" + name + "'"), false, false));
    }
  } catch (const json::exception& error) {
    push(client,
         make_frame(status_op(2, std::string("bad message: ") + error.what()), false, false));
  }
  lws_callback_on_writable(wsi);
}

void FoxgloveServer::Impl::on_binary(Client& client, const std::string& bytes) {
  if (bytes.size() < 5 || static_cast<std::uint8_t>(bytes[0]) != kClientMessageOpcode) {
    push(client, make_frame(status_op(2, "bad binary message (expected op 1, channel id, data)"),
                            false, false));
    return;
  }
  std::uint32_t channel = 0;
  for (int i = 0; i < 4; ++i)
    channel |= static_cast<std::uint32_t>(static_cast<std::uint8_t>(bytes[1 + i])) << (8 * i);
  const auto it = client.client_channels.find(channel);
  if (it == client.client_channels.end()) {
    push(client, make_frame(status_op(2, "message on client channel " + std::to_string(channel) +
                                             ", which was not advertised"),
                            false, false));
    return;
  }
  if (on_message) on_message(ClientMessage{client.name, it->second, bytes.substr(5)});
}

int FoxgloveServer::Impl::write_one(lws* wsi) {
  // Several frames per writable event while the socket takes them: one poll round trip per
  // frame would cost more than the frames.
  for (int written = 0; written < kFramesPerWritable; ++written) {
    Frame frame;
    bool more = false;
    {
      const std::lock_guard<std::mutex> lock(mutex);
      const auto it = clients.find(wsi);
      if (it == clients.end() || it->second->queue.empty()) return 0;
      Client& client = *it->second;
      frame = std::move(client.queue.front());
      client.queue.pop_front();
      if (frame.data) --client.data_frames;
      ++client.sent;
      ++counters.frames_sent;
      more = !client.queue.empty();
    }
    const std::size_t length = frame.bytes.size() - LWS_PRE;
    auto* start = reinterpret_cast<unsigned char*>(frame.bytes.data()) + LWS_PRE;
    if (lws_write(wsi, start, length, frame.binary ? LWS_WRITE_BINARY : LWS_WRITE_TEXT) <
        static_cast<int>(length))
      return -1;  // the connection broke: close it
    if (!more) return 0;
    if (lws_send_pipe_choked(wsi)) break;
  }
  lws_callback_on_writable(wsi);
  return 0;
}

int FoxgloveServer::Impl::callback(lws* wsi, lws_callback_reasons reason, void* user, void* in,
                                   size_t length) {
  auto* self = static_cast<Impl*>(lws_context_user(lws_get_context(wsi)));
  switch (reason) {
    case LWS_CALLBACK_ESTABLISHED: {
      auto client = std::make_unique<Client>();
      char peer[128] = {0};
      lws_get_peer_simple(wsi, peer, sizeof(peer));
      client->name = std::string("ws:") + peer;
      const json info = {{"op", "serverInfo"},
                         {"name", self->options.name},
                         {"capabilities", json::array({"clientPublish"})},
                         {"supportedEncodings", json::array({"json"})},
                         {"metadata", json::object()},
                         {"sessionId", std::to_string(reinterpret_cast<std::uintptr_t>(wsi))}};
      {
        const std::lock_guard<std::mutex> lock(self->mutex);
        self->push(*client, make_frame(info.dump(), false, false));
        self->push(*client, make_frame(self->advertise_op(), false, false));
        ++self->counters.clients_connected;
        self->say(client->name + " connected");
        self->clients[wsi] = std::move(client);
      }
      lws_callback_on_writable(wsi);
      return 0;
    }
    case LWS_CALLBACK_CLOSED: {
      const std::lock_guard<std::mutex> lock(self->mutex);
      if (const auto it = self->clients.find(wsi); it != self->clients.end()) {
        self->say(it->second->name + " disconnected: " + std::to_string(it->second->sent) +
                  " frames sent, " + std::to_string(it->second->dropped) + " dropped");
        self->clients.erase(it);
      }
      return 0;
    }
    case LWS_CALLBACK_RECEIVE: {
      const std::lock_guard<std::mutex> lock(self->mutex);
      const auto it = self->clients.find(wsi);
      if (it == self->clients.end()) return 0;
      Client& client = *it->second;
      client.incoming.append(static_cast<const char*>(in), length);
      if (client.incoming.size() > (1u << 20)) return -1;  // no client op is this big
      if (!lws_is_final_fragment(wsi) || lws_remaining_packet_payload(wsi) != 0) return 0;
      const std::string message = std::move(client.incoming);
      client.incoming.clear();
      if (lws_frame_is_binary(wsi)) {
        self->on_binary(client, message);
        lws_callback_on_writable(wsi);
      } else {
        self->on_text(wsi, client, message);
      }
      return 0;
    }
    case LWS_CALLBACK_SERVER_WRITEABLE: return self->write_one(wsi);
    case LWS_CALLBACK_EVENT_WAIT_CANCELLED: {
      // A publisher queued messages or held a sample: fan out, ask to write, run the timer.
      self->wake_pending = false;
      const std::lock_guard<std::mutex> lock(self->mutex);
      self->drain_outbox();
      if (self->flush_armed) self->schedule_flush();
      return 0;
    }
    default: return lws_callback_http_dummy(wsi, reason, user, in, length);
  }
}

FoxgloveServer::FoxgloveServer(FoxgloveServerOptions options,
                               std::function<void(const ClientMessage&)> on_message,
                               std::function<void(const std::string&)> log)
    : impl_(std::make_unique<Impl>()) {
  impl_->options = std::move(options);
  impl_->on_message = std::move(on_message);
  impl_->log = std::move(log);
  if (!(impl_->options.stream_rate_hz >= 0.0))
    throw std::invalid_argument("foxglove: stream_rate_hz must be 0 (every sample) or above");
  impl_->flush_timer.owner = impl_.get();
  impl_->protocols.push_back({kSubprotocol, &Impl::callback, 0, 64 * 1024, 0, nullptr, 0});
  impl_->protocols.push_back({nullptr, nullptr, 0, 0, 0, nullptr, 0});
  lws_set_log_level(LLL_ERR, nullptr);
  lws_context_creation_info info{};
  info.port = impl_->options.port;
  info.iface = impl_->options.host.c_str();
  info.protocols = impl_->protocols.data();
  info.user = impl_.get();
  info.gid = -1;
  info.uid = -1;
  info.options = LWS_SERVER_OPTION_DISABLE_IPV6;
  impl_->context = lws_create_context(&info);
  if (impl_->context == nullptr) {
    throw std::runtime_error("foxglove: cannot listen on " + impl_->options.host + ":" +
                             std::to_string(impl_->options.port) +
                             " (in use, or not an address of this machine)");
  }
  impl_->service = std::thread([impl = impl_.get()] {
    while (!impl->stopping.load()) lws_service(impl->context, 0);
  });
}

FoxgloveServer::~FoxgloveServer() {
  impl_->stopping = true;
  lws_cancel_service(impl_->context);
  impl_->service.join();
  lws_sul_cancel(&impl_->flush_timer.timer);
  lws_context_destroy(impl_->context);
}

void FoxgloveServer::advertise(const std::vector<MessageChannel>& channels) {
  {
    const std::lock_guard<std::mutex> lock(impl_->mutex);
    impl_->channels = channels;
    impl_->latest.clear();
    impl_->outbox.clear();
    impl_->streams.clear();
    if (impl_->options.stream_rate_hz > 0.0) {
      for (const MessageChannel& channel : channels)
        if (channel.stream) impl_->streams[channel.id];
    }
    for (auto& [connection, client] : impl_->clients) {
      client->subscriptions.clear();
      impl_->push(*client, make_frame(impl_->advertise_op(), false, false));
    }
  }
  impl_->wake();
}

void FoxgloveServer::publish(std::uint16_t channel_id, std::uint64_t time_ns,
                             const std::string& payload) {
  // Only queues (no encoding, no fan-out): this runs on the robot's thread.
  bool wake = false;
  {
    const std::lock_guard<std::mutex> lock(impl_->mutex);
    auto& latest = impl_->latest[channel_id];
    latest.first = time_ns;
    latest.second = payload;
    if (impl_->clients.empty()) return;  // nobody to send to; a later subscriber gets `latest`
    const auto stream = impl_->streams.find(channel_id);
    const Clock::time_point now =
        stream == impl_->streams.end() ? Clock::time_point{} : Clock::now();
    if (stream != impl_->streams.end() && now < stream->second.next_send) {
      // Within the period: the newest sample waits in place of the one before it.
      StreamState& state = stream->second;
      if (state.held) ++impl_->counters.stream_messages_thinned;
      state.held = true;
      state.newest.channel = channel_id;
      state.newest.time_ns = time_ns;
      state.newest.payload = payload;
      wake = !impl_->flush_armed;  // one wakeup a period, not one a sample
      impl_->flush_armed = true;
    } else {
      if (stream != impl_->streams.end()) {
        StreamState& state = stream->second;
        if (state.held) ++impl_->counters.stream_messages_thinned;
        state.held = false;
        // One a period at most; a sample arriving early waits (the timer sends the newest at
        // the period's end), so one arriving at the rate with jitter still goes out.
        state.next_send = now + impl_->stream_period();
      }
      impl_->outbox.push_back(Outgoing{channel_id, time_ns, payload});
      wake = true;
    }
  }
  if (wake) impl_->wake();
}

void FoxgloveServer::flush_streams() {
  {
    const std::lock_guard<std::mutex> lock(impl_->mutex);
    const std::size_t before = impl_->outbox.size();
    impl_->send_held_streams(Clock::now(), true);
    if (impl_->outbox.size() == before) return;
  }
  impl_->wake();
}

FoxgloveServerCounters FoxgloveServer::counters() const {
  const std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->counters;
}

}  // namespace strata::foxglove
