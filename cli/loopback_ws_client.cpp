#include "loopback_ws_client.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace strata::cli {

namespace {

void send_all(int fd, const std::string& bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t sent = ::send(fd, bytes.data() + done, bytes.size() - done, MSG_NOSIGNAL);
    if (sent <= 0) throw std::runtime_error("bench client: send failed");
    done += static_cast<std::size_t>(sent);
  }
}

std::uint64_t little_endian(const std::string& bytes, std::size_t at, int count) {
  std::uint64_t value = 0;
  for (int i = 0; i < count; ++i)
    value |= static_cast<std::uint64_t>(static_cast<std::uint8_t>(bytes[at + i])) << (8 * i);
  return value;
}

}  // namespace

LoopbackWsClient::LoopbackWsClient(int port, OnMessage on_message)
    : on_message_(std::move(on_message)) {
  fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<std::uint16_t>(port));
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (fd_ < 0 || ::connect(fd_, reinterpret_cast<sockaddr*>(&address), sizeof(address)) != 0)
    throw std::runtime_error("bench client: cannot connect to 127.0.0.1:" + std::to_string(port));
  const int one = 1;
  ::setsockopt(fd_, IPPROTO_TCP, TCP_NODELAY, &one, sizeof(one));
  send_all(fd_,
           "GET / HTTP/1.1\r\nHost: 127.0.0.1\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
           "Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\n"
           "Sec-WebSocket-Protocol: foxglove.websocket.v1\r\n\r\n");
  // The handshake answer ends with an empty line; frames follow.
  while (buffer_.find("\r\n\r\n") == std::string::npos) {
    char chunk[4096];
    const ssize_t got = ::recv(fd_, chunk, sizeof(chunk), 0);
    if (got <= 0) throw std::runtime_error("bench client: no handshake answer");
    buffer_.append(chunk, static_cast<std::size_t>(got));
  }
  buffer_.erase(0, buffer_.find("\r\n\r\n") + 4);
  // serverInfo, then advertise: subscribe to every channel (subscription id = channel id).
  for (;;) {
    std::string payload;
    int opcode = 0;
    if (!read_frame(&payload, &opcode)) throw std::runtime_error("bench client: closed early");
    if (opcode != 1) continue;
    const nlohmann::json op = nlohmann::json::parse(payload);
    if (op.at("op") != "advertise") continue;
    nlohmann::json subscriptions = nlohmann::json::array();
    for (const auto& channel : op.at("channels"))
      subscriptions.push_back({{"id", channel.at("id")}, {"channelId", channel.at("id")}});
    send_text(nlohmann::json{{"op", "subscribe"}, {"subscriptions", subscriptions}}.dump());
    break;
  }
  reader_ = std::thread([this] { read_loop(); });
}

LoopbackWsClient::~LoopbackWsClient() {
  stopping_ = true;
  ::shutdown(fd_, SHUT_RDWR);
  if (reader_.joinable()) reader_.join();
  ::close(fd_);
}

void LoopbackWsClient::send_text(const std::string& text) {
  std::string frame;
  frame.push_back(static_cast<char>(0x81));
  if (text.size() < 126) {
    frame.push_back(static_cast<char>(0x80 | text.size()));
  } else {
    frame.push_back(static_cast<char>(0x80 | 126));
    frame.push_back(static_cast<char>((text.size() >> 8) & 0xFF));
    frame.push_back(static_cast<char>(text.size() & 0xFF));
  }
  const char mask[4] = {1, 2, 3, 4};
  frame.append(mask, 4);
  for (std::size_t i = 0; i < text.size(); ++i)
    frame.push_back(static_cast<char>(text[i] ^ mask[i % 4]));
  send_all(fd_, frame);
}

bool LoopbackWsClient::read_frame(std::string* payload, int* opcode) {
  const auto need = [this](std::size_t count) {
    while (buffer_.size() < count) {
      char chunk[65536];
      const ssize_t got = ::recv(fd_, chunk, sizeof(chunk), 0);
      if (got <= 0) return false;
      buffer_.append(chunk, static_cast<std::size_t>(got));
    }
    return true;
  };
  if (!need(2)) return false;
  *opcode = static_cast<std::uint8_t>(buffer_[0]) & 0x0F;
  std::uint64_t length = static_cast<std::uint8_t>(buffer_[1]) & 0x7F;
  std::size_t header = 2;
  if (length == 126 || length == 127) {
    const std::size_t bytes = length == 126 ? 2 : 8;
    if (!need(2 + bytes)) return false;
    length = 0;
    for (std::size_t i = 0; i < bytes; ++i)
      length = (length << 8) | static_cast<std::uint8_t>(buffer_[2 + i]);
    header += bytes;
  }
  if (!need(header + length)) return false;
  *payload = buffer_.substr(header, length);
  buffer_.erase(0, header + length);
  return true;
}

void LoopbackWsClient::read_loop() {
  std::string payload;
  int opcode = 0;
  while (!stopping_.load() && read_frame(&payload, &opcode)) {
    if (opcode != 2 || payload.size() < 13 || payload[0] != 0x01) continue;
    ++frames_;
    const auto channel = static_cast<std::uint16_t>(little_endian(payload, 1, 4));
    if (on_message_) on_message_(channel, little_endian(payload, 5, 8), payload.size() - 13);
  }
}

}  // namespace strata::cli
