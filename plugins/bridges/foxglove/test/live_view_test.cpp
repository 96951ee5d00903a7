// The live view of a run that goes much faster than real time, as a viewer sees it: the pose
// arrives at no more than the configured wall rate and ends on the run's last pose, every command
// log message arrives, and the recording made beside it still holds every sample.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <thread>

#include "small_world.hpp"
#include "strata/runtime/mcap_file.hpp"
#include "strata/runtime/scene_stream.hpp"
#include "strata_foxglove/foxglove_server.hpp"

namespace strata {
namespace {

namespace fs = std::filesystem;
using foxglove_test::small_map;
using Clock = std::chrono::steady_clock;
using nlohmann::json;

/// The bridge's channel side, as the "foxglove" plugin wires it to the server.
class ServerSink : public PublishesChannels {
 public:
  explicit ServerSink(foxglove::FoxgloveServer& server) : server_(server) {}
  void advertise_channels(const std::vector<MessageChannel>& channels) override {
    server_.advertise(channels);
  }
  void publish_message(std::uint16_t channel, std::uint64_t time_ns,
                       const std::string& payload) override {
    server_.publish(channel, time_ns, payload);
  }
  void flush_streams() override { server_.flush_streams(); }

 private:
  foxglove::FoxgloveServer& server_;
};

std::unique_ptr<foxglove::FoxgloveServer> start_server(double rate_hz, int* port) {
  for (int attempt = 0; attempt < 20; ++attempt) {
    *port = 20000 + (::getpid() * 13 + attempt * 151) % 30000;
    try {
      foxglove::FoxgloveServerOptions options;
      options.port = *port;
      options.stream_rate_hz = rate_hz;
      options.client_queue_frames = 100000;  // this client reads: nothing is dropped for lag
      return std::make_unique<foxglove::FoxgloveServer>(options, nullptr, nullptr);
    } catch (const std::runtime_error&) {
    }
  }
  return nullptr;
}

/// A client that reads: WebSocket frames over a plain loopback socket.
class ReadingClient {
 public:
  struct Message {
    std::uint32_t subscription;
    std::uint64_t time_ns;
    std::string payload;
  };

  explicit ReadingClient(int port) {
    fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_port = htons(static_cast<std::uint16_t>(port));
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (::connect(fd_, reinterpret_cast<sockaddr*>(&address), sizeof(address)) != 0)
      throw std::runtime_error("cannot connect");
    const std::string handshake =
        "GET / HTTP/1.1\r\nHost: x\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
        "Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\n"
        "Sec-WebSocket-Protocol: foxglove.websocket.v1\r\n\r\n";
    ::send(fd_, handshake.data(), handshake.size(), 0);
  }
  ~ReadingClient() { ::close(fd_); }

  /// Subscribes to each channel with the channel id as the subscription id.
  void subscribe(const std::vector<int>& channels) {
    json subscriptions = json::array();
    for (const int channel : channels)
      subscriptions.push_back({{"id", channel}, {"channelId", channel}});
    const std::string op = json{{"op", "subscribe"}, {"subscriptions", subscriptions}}.dump();
    std::string frame = {static_cast<char>(0x81)};
    if (op.size() < 126) {
      frame += static_cast<char>(0x80 | op.size());
    } else {
      frame += {static_cast<char>(0x80 | 126), static_cast<char>(op.size() >> 8),
                static_cast<char>(op.size() & 0xFF)};
    }
    frame += std::string(4, '\0');  // a zero mask: the payload goes as is
    frame += op;
    ::send(fd_, frame.data(), frame.size(), 0);
  }

  /// Reads until `done` says so or `seconds` passed; false on timeout.
  bool read_until(const std::function<bool(const Message&)>& done, double seconds) {
    const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                             std::chrono::duration<double>(seconds));
    while (Clock::now() < deadline) {
      Message message;
      if (!next_binary(&message, deadline)) return false;
      messages.push_back(message);
      if (done(message)) return true;
    }
    return false;
  }

  std::vector<Message> messages;

 private:
  bool fill(std::size_t bytes, Clock::time_point deadline) {
    while (buffer_.size() < bytes) {
      pollfd ready{fd_, POLLIN, 0};
      const auto left =
          std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
      if (left.count() <= 0 || ::poll(&ready, 1, static_cast<int>(left.count())) <= 0) return false;
      char chunk[65536];
      const ssize_t got = ::recv(fd_, chunk, sizeof(chunk), 0);
      if (got <= 0) return false;
      buffer_.append(chunk, static_cast<std::size_t>(got));
    }
    return true;
  }

  bool next_binary(Message* message, Clock::time_point deadline) {
    if (!upgraded_) {
      while (buffer_.find("\r\n\r\n") == std::string::npos)
        if (!fill(buffer_.size() + 1, deadline)) return false;
      buffer_.erase(0, buffer_.find("\r\n\r\n") + 4);
      upgraded_ = true;
    }
    for (;;) {
      if (!fill(2, deadline)) return false;
      const int opcode = buffer_[0] & 0x0F;
      std::size_t length = static_cast<std::uint8_t>(buffer_[1]) & 0x7F, header = 2;
      if (length == 126 || length == 127) {
        header = length == 126 ? 4 : 10;
        if (!fill(header, deadline)) return false;
        length = 0;
        for (std::size_t i = 2; i < header; ++i)
          length = (length << 8) | static_cast<std::uint8_t>(buffer_[i]);
      }
      if (!fill(header + length, deadline)) return false;
      const std::string payload = buffer_.substr(header, length);
      buffer_.erase(0, header + length);
      if (opcode != 2 || payload.size() < 13) continue;  // serverInfo, advertise, status
      std::memcpy(&message->subscription, payload.data() + 1, 4);
      std::memcpy(&message->time_ns, payload.data() + 5, 8);
      message->payload = payload.substr(13);
      return true;
    }
  }

  int fd_ = -1;
  bool upgraded_ = false;
  std::string buffer_;
};

constexpr auto kMap = static_cast<std::uint32_t>(SceneChannel::kMap);
constexpr auto kPose = static_cast<std::uint32_t>(SceneChannel::kPose);
constexpr auto kTransform = static_cast<std::uint32_t>(SceneChannel::kTransform);
constexpr auto kLog = static_cast<std::uint32_t>(SceneChannel::kCommandLog);

BodySample sample_number(int i) {
  return BodySample{(i + 1) / 30.0, BodyPose{0.25 + 0.001 * i, 0.5, 0.0}, 0.2, 0.0};  // 30 Hz
}

std::size_t count_on(const std::vector<ReadingClient::Message>& messages, std::uint32_t id) {
  std::size_t count = 0;
  for (const auto& message : messages) count += message.subscription == id ? 1 : 0;
  return count;
}

TEST(FoxgloveLiveView, AFastRunIsThinnedToTheWallRateEndsOnItsLastPoseAndKeepsEveryEvent) {
  const double rate_hz = 20.0;
  int port = 0;
  const std::unique_ptr<foxglove::FoxgloveServer> server = start_server(rate_hz, &port);
  ASSERT_TRUE(server) << "no free port";
  const fs::path file =
      fs::temp_directory_path() / ("strata-live-" + std::to_string(::getpid()) + ".mcap");
  ServerSink live_view(*server);
  McapWriter recording(file);
  const WorldMap map = small_map();
  SceneStream scene(map, {&live_view, &recording});
  scene.start(initial_state(map));

  ReadingClient client(port);
  client.subscribe({int(kMap), int(kPose), int(kTransform), int(kLog)});
  // The map is the channel's latest message, sent on subscribing: then the subscription holds.
  ASSERT_TRUE(client.read_until([](const auto& m) { return m.subscription == kMap; }, 60.0));

  // 40 simulated seconds in about one wall second (more on a loaded machine), a status every
  // 200 samples: the run goes ~40x faster than real time.
  const int samples = 1200;
  const auto start = Clock::now();
  for (int i = 0; i < samples; ++i) {
    scene.sample(sample_number(i));
    if (i % 200 == 199)
      scene.status("fast", CommandStatus::kExecuting, "step " + std::to_string(i / 200));
    std::this_thread::sleep_for(std::chrono::microseconds(800));
  }
  CommandResult result;
  result.id = "fast";
  result.status = CommandStatus::kSucceeded;
  scene.result(result);
  const auto last_ns =
      static_cast<std::uint64_t>(std::llround(sample_number(samples - 1).sim_time_s * 1e9));
  bool last_pose = false, got_result = false;
  ASSERT_TRUE(client.read_until(
      [&](const ReadingClient::Message& message) {
        last_pose = last_pose || (message.subscription == kPose && message.time_ns == last_ns);
        got_result = got_result || (message.subscription == kLog &&
                                    json::parse(message.payload).at("kind") == "result");
        return last_pose && got_result;
      },
      60.0))
      << "the final pose or the result did not arrive";
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();

  const std::size_t poses = count_on(client.messages, kPose);
  // At most one a period over the run, one ahead (the first) and the flush of the last.
  EXPECT_LE(poses, static_cast<std::size_t>(rate_hz * seconds) + 3) << seconds << " s";
  EXPECT_LT(poses, static_cast<std::size_t>(samples) / 4);
  EXPECT_GE(poses, 2u);
  // /tf is thinned beside the pose (its own channel: a period may split them at the edges).
  EXPECT_NEAR(static_cast<double>(count_on(client.messages, kTransform)),
              static_cast<double>(poses), 2.0);
  std::uint64_t previous = 0;
  for (const auto& message : client.messages) {
    if (message.subscription != kPose) continue;
    EXPECT_GT(message.time_ns, previous) << "poses out of order";
    previous = message.time_ns;
  }
  // The view ends where the robot ended, before the result says so.
  const auto last = std::find_if(client.messages.rbegin(), client.messages.rend(),
                                 [](const auto& m) { return m.subscription == kPose; });
  EXPECT_NEAR(json::parse(last->payload).at("pose").at("position").at("x").get<double>(),
              0.25 + 0.001 * (samples - 1), 1e-3);
  // Every status and the result, in order: the command log is never thinned.
  std::vector<std::string> log;
  for (const auto& message : client.messages) {
    if (message.subscription != kLog) continue;
    const json entry = json::parse(message.payload);
    log.push_back(entry.at("kind").get<std::string>() + " " + entry.value("message", ""));
  }
  ASSERT_EQ(log.size(), 7u);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(log[i], "status step " + std::to_string(i));
  EXPECT_EQ(log[6].substr(0, 6), "result");

  // The recording beside the live view keeps every sample.
  recording.close();
  const McapReader reader(file);
  std::map<std::uint16_t, std::size_t> recorded;
  for (const McapMessage& message : reader.messages()) ++recorded[message.channel_id];
  EXPECT_EQ(recorded[kPose], static_cast<std::size_t>(samples));
  EXPECT_EQ(recorded[kTransform], static_cast<std::size_t>(samples));
  EXPECT_EQ(recorded[static_cast<std::uint16_t>(SceneChannel::kVelocity)],
            static_cast<std::size_t>(samples));
  EXPECT_EQ(recorded[kLog], 7u);
  EXPECT_GT(server->counters().stream_messages_thinned, 0u);
  fs::remove(file);
}

// A live view at `rate_hz` with the map published, and a client subscribed to the map and the
// pose that has read the map.
void open_map_and_pose_view(const double rate_hz, std::unique_ptr<foxglove::FoxgloveServer>* server,
                            std::unique_ptr<ReadingClient>* client) {
  int port = 0;
  *server = start_server(rate_hz, &port);
  ASSERT_TRUE(*server) << "no free port";
  (*server)->advertise(scene_channels());
  (*server)->publish(kMap, 0, "{}");
  *client = std::make_unique<ReadingClient>(port);
  (*client)->subscribe({int(kMap), int(kPose)});
  ASSERT_TRUE((*client)->read_until([](const auto& m) { return m.subscription == kMap; }, 60.0));
}

TEST(FoxgloveLiveView, TheLastPoseArrivesWithoutAFlush) {
  std::unique_ptr<foxglove::FoxgloveServer> server;
  std::unique_ptr<ReadingClient> reader;
  ASSERT_NO_FATAL_FAILURE(open_map_and_pose_view(5.0, &server, &reader));
  ReadingClient& client = *reader;
  // Three samples inside one period: the first goes, the third waits for the period to end.
  for (int i = 1; i <= 3; ++i) server->publish(kPose, static_cast<std::uint64_t>(i), "{}");
  ASSERT_TRUE(client.read_until([](const auto& m) { return m.time_ns == 3; }, 60.0))
      << "the newest sample was held and never sent";
  EXPECT_EQ(count_on(client.messages, kPose), 2u);  // the second was replaced by the third
}

TEST(FoxgloveLiveView, TheRobotStoppingToPlanSendsItsHeldPoseAtOnce) {
  // One pose per 20 s: without the planning status the second pose would wait that long.
  int port = 0;
  const std::unique_ptr<foxglove::FoxgloveServer> server = start_server(0.05, &port);
  ASSERT_TRUE(server) << "no free port";
  ServerSink live_view(*server);
  const WorldMap map = small_map();
  SceneStream scene(map, {&live_view});
  scene.start(initial_state(map));
  ReadingClient client(port);
  client.subscribe({int(kMap), int(kPose), int(kLog)});
  ASSERT_TRUE(client.read_until([](const auto& m) { return m.subscription == kMap; }, 60.0));
  scene.sample(sample_number(0));  // the first of a period goes at once
  scene.sample(sample_number(1));  // held for the period
  const auto held_ns = static_cast<std::uint64_t>(std::llround(sample_number(1).sim_time_s * 1e9));
  const auto start = Clock::now();
  scene.status("plan", CommandStatus::kPlanning, "replanning");
  ASSERT_TRUE(client.read_until(
      [&](const auto& m) { return m.subscription == kPose && m.time_ns == held_ns; }, 10.0))
      << "the pose the robot stopped at waited for the period";
  EXPECT_LT(std::chrono::duration<double>(Clock::now() - start).count(), 10.0);
}

TEST(FoxgloveLiveView, RateZeroSendsEverySample) {
  std::unique_ptr<foxglove::FoxgloveServer> server;
  std::unique_ptr<ReadingClient> reader;
  ASSERT_NO_FATAL_FAILURE(open_map_and_pose_view(0.0, &server, &reader));
  ReadingClient& client = *reader;
  for (int i = 1; i <= 300; ++i) server->publish(kPose, static_cast<std::uint64_t>(i), "{}");
  ASSERT_TRUE(client.read_until([](const auto& m) { return m.time_ns == 300; }, 60.0));
  EXPECT_EQ(count_on(client.messages, kPose), 300u);
}

TEST(FoxgloveLiveView, ANegativeRateIsRefusedByName) {
  foxglove::FoxgloveServerOptions options;
  options.port = 0;
  options.stream_rate_hz = -1.0;
  try {
    foxglove::FoxgloveServer server(options, nullptr, nullptr);
    FAIL() << "no error";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("stream_rate_hz"), std::string::npos);
  }
}

}  // namespace
}  // namespace strata
