#pragma once
// A minimal Foxglove WebSocket client for `strata bench foxglove`: connects over loopback,
// subscribes to every advertised channel and reports each messageData frame as it arrives.
#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <thread>

namespace strata::cli {

class LoopbackWsClient {
 public:
  /// Called on the reader thread: channel id, the frame's timestamp (ns), the payload size.
  using OnMessage = std::function<void(std::uint16_t, std::uint64_t, std::size_t)>;
  /// Connects, subscribes to every channel of the first advertise. Throws std::runtime_error.
  LoopbackWsClient(int port, OnMessage on_message);
  ~LoopbackWsClient();
  LoopbackWsClient(const LoopbackWsClient&) = delete;
  LoopbackWsClient& operator=(const LoopbackWsClient&) = delete;
  std::uint64_t frames() const { return frames_.load(); }

 private:
  bool read_frame(std::string* payload, int* opcode);
  void send_text(const std::string& text);
  void read_loop();
  int fd_ = -1;
  OnMessage on_message_;
  std::atomic<bool> stopping_{false};
  std::atomic<std::uint64_t> frames_{0};
  std::string buffer_;
  std::thread reader_;
};

}  // namespace strata::cli
