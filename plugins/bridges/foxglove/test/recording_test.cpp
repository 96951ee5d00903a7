// The MCAP writer and reader (runtime) and the scene channels, as `strata run --record` uses
// them; and the Foxglove server's bounded queues with a client that never reads.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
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

fs::path fresh_folder(const std::string& name) {
  const fs::path folder = fs::temp_directory_path() / (name + "-" + std::to_string(::getpid()));
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

TEST(McapFile, RoundTripsChannelsMessagesAndSeeksByTime) {
  const fs::path folder = fresh_folder("strata-mcap-roundtrip");
  const fs::path file = folder / "run.mcap";
  {
    McapWriter writer(file, 1024);  // small chunks: many of them
    writer.advertise_channels(scene_channels());
    for (int i = 0; i < 500; ++i) {
      writer.publish_message(static_cast<std::uint16_t>(SceneChannel::kPose),
                             static_cast<std::uint64_t>(i) * 1000000,
                             "{\"i\":" + std::to_string(i) + "}");
    }
    EXPECT_FALSE(fs::exists(file)) << "the file appears only once it is complete";
    writer.close();
  }
  EXPECT_EQ(std::distance(fs::directory_iterator(folder), fs::directory_iterator()), 1);
  const McapReader reader(file);
  EXPECT_EQ(reader.channels().size(), scene_channels().size());
  EXPECT_EQ(reader.message_count(), 500u);
  EXPECT_EQ(reader.message_counts().at(static_cast<std::uint16_t>(SceneChannel::kPose)), 500u);
  EXPECT_GT(reader.chunk_count(), 5u);
  EXPECT_EQ(reader.end_time_ns(), 499u * 1000000);
  const std::vector<McapMessage> later = reader.messages(400u * 1000000);
  ASSERT_EQ(later.size(), 100u);
  EXPECT_EQ(later.front().data, "{\"i\":400}");
  EXPECT_EQ(later.front().sequence, 400u);
}

TEST(McapFile, ATruncatedOrCorruptedFileIsRefusedWithTheReason) {
  const fs::path folder = fresh_folder("strata-mcap-corrupt");
  const fs::path file = folder / "run.mcap";
  {
    McapWriter writer(file);
    writer.advertise_channels(scene_channels());
    writer.publish_message(1, 5, "{}");
    writer.close();
  }
  std::string bytes;
  {
    std::ifstream in(file, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  const auto expect_refused = [&](const std::string& content, const std::string& reason) {
    const fs::path bad = folder / "bad.mcap";
    std::ofstream(bad, std::ios::binary) << content;
    try {
      const McapReader reader(bad);
      (void)reader.messages();
      ADD_FAILURE() << "read a bad file without complaint: " << reason;
    } catch (const McapError& error) {
      EXPECT_NE(std::string(error.what()).find(reason), std::string::npos) << error.what();
      EXPECT_NE(std::string(error.what()).find("bad.mcap"), std::string::npos) << error.what();
    }
  };
  expect_refused(bytes.substr(0, bytes.size() - 20), "trailing magic");
  expect_refused("not an mcap file at all, just some text padding it out", "bad magic");
  std::string flipped = bytes;
  flipped[bytes.size() / 2] ^= 0x5A;  // inside the summary's schemas or the chunk
  expect_refused(flipped, "CRC");
}

TEST(McapFile, AWriterForAMissingFolderSaysWhich) {
  try {
    McapWriter writer("/nonexistent-strata-folder/run.mcap");
    FAIL() << "no error";
  } catch (const McapError& error) {
    EXPECT_NE(std::string(error.what()).find("/nonexistent-strata-folder"), std::string::npos);
  }
}

class CollectingSink : public PublishesChannels {
 public:
  void advertise_channels(const std::vector<MessageChannel>& channels) override {
    channels_ = channels;
  }
  void publish_message(std::uint16_t channel, std::uint64_t time_ns,
                       const std::string& payload) override {
    messages.push_back({channel, 0, time_ns, payload});
  }
  std::vector<MessageChannel> channels_;
  std::vector<McapMessage> messages;
};

TEST(SceneStream, TheMapPoseAndWorldMessagesCarryTheScene) {
  CollectingSink sink;
  const WorldMap map = small_map();
  SceneStream scene(map, {&sink});
  scene.start(initial_state(map));
  scene.sample(BodySample{2.5, BodyPose{0.75, 0.75, 1.5707963}, 0.1, 0.0});
  ASSERT_EQ(sink.messages.size(), 5u);  // map, world, pose, tf, velocity
  const nlohmann::json update = nlohmann::json::parse(sink.messages[0].data);
  const nlohmann::json& entity = update.at("entities").at(0);
  EXPECT_EQ(entity.at("frame_id"), "map");
  // One floor for the room, its 16 boundary cells as walls, the block (a chair: a cube).
  EXPECT_EQ(entity.at("cubes").size(), 1u + 16u + 1u);
  WorldMap read_map;
  WorldState read_state;
  parse_world_message(sink.messages[1].data, &read_map, &read_state);
  EXPECT_EQ(read_map.rooms.at(0).bounds, map.rooms.at(0).bounds);
  EXPECT_EQ(read_state, initial_state(map));
  const nlohmann::json pose = nlohmann::json::parse(sink.messages[2].data);
  EXPECT_EQ(pose.at("timestamp").at("sec"), 2);
  EXPECT_EQ(pose.at("timestamp").at("nsec"), 500000000);
  EXPECT_NEAR(pose.at("pose").at("orientation").at("z").get<double>(), std::sqrt(0.5), 1e-3);
  EXPECT_EQ(sink.messages[2].log_time_ns, 2500000000u);
  // A body clock that restarts (a reset) does not send the recording back in time.
  scene.sample(BodySample{0.5, BodyPose{}, 0.0, 0.0});
  EXPECT_GE(sink.messages.back().log_time_ns, 2500000000u);
}

int connect_and_subscribe_without_reading(int port, int channel) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<std::uint16_t>(port));
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof(address)) != 0) return -1;
  const int small = 4096;  // a tiny receive buffer: the server's writes back up at once
  ::setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &small, sizeof(small));
  const std::string handshake =
      "GET / HTTP/1.1\r\nHost: x\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
      "Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\n"
      "Sec-WebSocket-Protocol: foxglove.websocket.v1\r\n\r\n";
  ::send(fd, handshake.data(), handshake.size(), 0);
  const std::string op = "{\"op\":\"subscribe\",\"subscriptions\":[{\"id\":7,\"channelId\":" +
                         std::to_string(channel) + "}]}";
  std::string frame = {static_cast<char>(0x81), static_cast<char>(0x80 | op.size()), 0, 0, 0, 0};
  frame += op;  // the mask is 0: the payload goes as is
  ::send(fd, frame.data(), frame.size(), 0);
  return fd;
}

TEST(FoxgloveServer, AClientThatNeverReadsLosesFramesAndNeverBlocksThePublisher) {
  int port = 0;
  std::unique_ptr<foxglove::FoxgloveServer> server;
  for (int attempt = 0; attempt < 20 && !server; ++attempt) {
    port = 20000 + (::getpid() * 7 + attempt * 131) % 30000;
    try {
      foxglove::FoxgloveServerOptions options;
      options.port = port;
      options.client_queue_frames = 8;
      options.stream_rate_hz = 0;  // every pose: the queue, not the rate, is under test
      server = std::make_unique<foxglove::FoxgloveServer>(options, nullptr, nullptr);
    } catch (const std::runtime_error&) {
    }
  }
  ASSERT_TRUE(server) << "no free port";
  server->advertise(scene_channels());
  const int fd = connect_and_subscribe_without_reading(port, 2);
  ASSERT_GE(fd, 0);
  const auto subscribed_by = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  const std::string payload(16 * 1024, 'x');
  std::uint64_t published = 0;
  // Publish until the queue overflowed (the subscription has to arrive first).
  while (server->counters().frames_dropped == 0 &&
         std::chrono::steady_clock::now() < subscribed_by) {
    server->publish(2, published++, payload);
    if (published % 64 == 0) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  EXPECT_GT(server->counters().frames_dropped, 0u) << published << " published";
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < 2000; ++i) server->publish(2, published++, payload);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(seconds, 20.0) << "publishing waited for a client that does not read";
  ::close(fd);
}

}  // namespace
}  // namespace strata
