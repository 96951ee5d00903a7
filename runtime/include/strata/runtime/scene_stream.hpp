#pragma once
/// @file
/// The run as typed message channels a stock Foxglove app renders: the map (foxglove.SceneUpdate:
/// rooms, walls, doors, blocks by shape and colour), the robot (foxglove.PoseInFrame and
/// foxglove.FrameTransform map -> base_link, its commanded velocity), the plan (a line through
/// the planned cells) and the current primitive, and the command log (text, hypotheses, goals,
/// status, failure kind). Sent to every sink: a live view, an MCAP recording, or both.

#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "strata/body.hpp"
#include "strata/bridge.hpp"
#include "strata/export.hpp"
#include "strata/message_channels.hpp"
#include "strata/planner.hpp"
#include "strata/world.hpp"

namespace strata {

/// The channel ids (stable: tests and recordings name them).
enum class SceneChannel : std::uint16_t {
  kMap = 1,         ///< /strata/map, foxglove.SceneUpdate
  kPose = 2,        ///< /strata/pose, foxglove.PoseInFrame
  kTransform = 3,   ///< /tf, foxglove.FrameTransform
  kVelocity = 4,    ///< /strata/velocity, strata.Velocity (commanded)
  kPlan = 5,        ///< /strata/plan, foxglove.SceneUpdate (a line strip)
  kPrimitive = 6,   ///< /strata/primitive, strata.Primitive
  kCommandLog = 7,  ///< /strata/command_log, strata.CommandLog
  kWorld = 8,       ///< /strata/world, strata.World: the map and state as data (for replay)
};

/// Every channel with its schema (JSON Schema, messages JSON-encoded).
STRATA_EXPORT std::vector<MessageChannel> scene_channels();

/// The map and state a /strata/world message holds. Throws std::invalid_argument on bad JSON.
STRATA_EXPORT void parse_world_message(const std::string& payload, WorldMap* map,
                                       WorldState* state);

/// Encodes run events into the scene channels and hands them to the sinks. Thread-safe: the
/// executor's thread and the command server's thread both report. Timestamps are simulated time
/// (the body's sample clock), never decreasing.
class STRATA_EXPORT SceneStream {
 public:
  SceneStream(WorldMap map, std::vector<PublishesChannels*> sinks);
  ~SceneStream();
  /// Advertises the channels and publishes the map in `state`.
  void start(const WorldState& state);
  void sample(const BodySample& sample);
  void plan(const std::string& command_id, const WorldState& start,
            const std::vector<PlanStep>& steps);
  void primitive(const std::string& command_id, std::size_t index, PrimitiveAction action);
  /// The observed state after a primitive: the map is published again when a block moved.
  void state(const WorldState& observed);
  void status(const std::string& command_id, CommandStatus status, const std::string& message);
  void result(const CommandResult& result);
  /// A run ended: sinks that hold back stream samples (a live view thinning poses to a wall
  /// rate) send the newest now, so the view ends where the robot ended. result() does this too,
  /// before its message.
  void flush();

 private:
  void publish(SceneChannel channel, const std::string& payload);
  void publish_map(const WorldState& state);
  void flush_sinks();
  WorldMap map_;
  std::vector<PublishesChannels*> sinks_;
  std::vector<bool> sink_failed_;
  std::mutex mutex_;
  std::uint64_t now_ns_ = 0;
  double clock_offset_s_ = 0.0;  ///< added to a body clock that restarted (e.g. after reset)
  double last_sample_s_ = 0.0;
  WorldState last_state_;
};

}  // namespace strata
