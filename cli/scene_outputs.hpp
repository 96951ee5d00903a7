#pragma once
// The live view (--foxglove) and MCAP recording (--record) of `strata run`, `serve`, `replay`.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "strata/bridge.hpp"
#include "strata/command_line.hpp"
#include "strata/message_channels.hpp"
#include "strata/runtime/mcap_file.hpp"
#include "strata/runtime/plugin_loader.hpp"
#include "strata/runtime/scene_stream.hpp"
#include "strata/runtime/session.hpp"

namespace strata::cli {

/// "[HOST:]PORT" (the host defaults to loopback). Throws UsageError naming the flag.
void parse_listen_address(const std::string& text, std::string* host, int* port);

/// The "foxglove" bridge plugin listening on `address` ("[HOST:]PORT"), sending stream
/// channels (the pose) at `stream_rate_hz` per wall second at most (none: the plugin's default).
PluginPtr<Bridge> open_live_view(PluginLoader& loader, const std::string& address,
                                 const WorldMap* map, bool quiet,
                                 std::optional<double> stream_rate_hz = std::nullopt);
/// --foxglove-rate HZ if given (the plugin's schema checks its range).
std::optional<double> live_view_rate(const Arguments& arguments);
/// The bridge's PublishesChannels side; throws if the plugin lacks it.
PublishesChannels& channels_of(Bridge& bridge);

/// DIR/serve-<UTC time>.mcap; throws UsageError when DIR is not a folder.
std::filesystem::path recording_file_in(const std::filesystem::path& folder);

/// Where a run is shown: a live view, a recording, both or neither (then scene is null).
struct SceneOutputs {
  PluginPtr<Bridge> live_view;
  std::unique_ptr<McapWriter> recording;
  std::unique_ptr<SceneStream> scene;
  /// Closes the recording (renaming it into place) and says where it is.
  void close(bool quiet);
};

/// Opens what is asked for (an empty address or file = none) and publishes the map.
SceneOutputs open_scene_outputs(Session& session, const std::string& foxglove_address,
                                const std::filesystem::path& record_file, bool quiet,
                                std::optional<double> stream_rate_hz = std::nullopt);

/// Sends the run's samples, plans, primitives and states to `scene` under `command_id`.
void show_run(RunRequest* request, SceneStream* scene, const std::string& command_id);

}  // namespace strata::cli
