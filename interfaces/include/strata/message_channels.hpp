#pragma once
/// @file
/// Opt-in capability of a bridge (or a recorder) that takes typed message channels: a live view
/// or a log file shows the map, the robot, the plan and the command log as they happen.

#include <cstdint>
#include <string>
#include <vector>

#include "strata/export.hpp"

namespace strata {

/// One channel of messages, as Foxglove and MCAP describe it: a topic, the encoding of its
/// messages (e.g. "json") and the schema they follow (e.g. "foxglove.SceneUpdate", a JSON Schema).
struct MessageChannel {
  std::uint16_t id = 0;  ///< unique among the channels advertised together; 0 is not used
  std::string topic;     ///< e.g. "/strata/map"
  std::string message_encoding = "json";
  std::string schema_name;                     ///< e.g. "foxglove.SceneUpdate"
  std::string schema_encoding = "jsonschema";  ///< how `schema` is written
  std::string schema;                          ///< the schema text
  /// A stream of samples of which only the newest matters to a viewer (the robot's pose, its
  /// velocity): a live view may thin it to a wall-clock rate. Recordings keep every message, and
  /// channels that are not streams (the command log, the map) are never thinned.
  bool stream = false;
};

/// Declared by a bridge or recorder that takes channel messages. Inherit it beside Bridge; the
/// runtime finds it with dynamic_cast.
class STRATA_EXPORT PublishesChannels {
 public:
  virtual ~PublishesChannels();
  /// Called once, before any message, with every channel that will be published.
  virtual void advertise_channels(const std::vector<MessageChannel>& channels) = 0;
  /// One message on an advertised channel, stamped with simulated time (nanoseconds). Called from
  /// the robot's thread: it must never block on a reader (a sink that cannot keep up drops).
  virtual void publish_message(std::uint16_t channel_id, std::uint64_t log_time_ns,
                               const std::string& payload) = 0;
  /// The run reached a point a viewer should see now (a command ended): a sink that holds back
  /// stream samples sends the newest of each at once. Called from the robot's thread; never
  /// blocks. By default nothing is held back.
  virtual void flush_streams();
};

}  // namespace strata
