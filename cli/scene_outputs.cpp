#include "scene_outputs.hpp"

#include <ctime>
#include <iostream>

#include "cli_command.hpp"

namespace strata::cli {

namespace fs = std::filesystem;

void parse_listen_address(const std::string& text, std::string* host, int* port) {
  const std::size_t colon = text.rfind(':');
  *host = colon == std::string::npos ? "127.0.0.1" : text.substr(0, colon);
  const std::string digits = colon == std::string::npos ? text : text.substr(colon + 1);
  char* end = nullptr;
  const long value = std::strtol(digits.c_str(), &end, 10);
  if (digits.empty() || *end != '\0' || value < 1 || value > 65535 || host->empty())
    throw UsageError{"--foxglove: expected [HOST:]PORT with PORT in 1..65535, got '" + text + "'"};
  *port = static_cast<int>(value);
}

std::optional<double> live_view_rate(const Arguments& arguments) {
  if (!arguments.has("--foxglove-rate")) return std::nullopt;
  if (!arguments.has("--foxglove")) throw UsageError{"--foxglove-rate needs --foxglove"};
  return arguments.number("--foxglove-rate", 0.0);
}

PluginPtr<Bridge> open_live_view(PluginLoader& loader, const std::string& address,
                                 const WorldMap* map, bool quiet,
                                 std::optional<double> stream_rate_hz) {
  std::string host;
  int port = 0;
  parse_listen_address(address, &host, &port);
  PluginContext context;
  context.instance_id = "foxglove";
  context.map = map;
  std::map<std::string, ParameterValue> parameters = {
      {"host", host}, {"port", static_cast<std::int64_t>(port)}, {"quiet", quiet}};
  if (stream_rate_hz) parameters["stream_rate_hz"] = *stream_rate_hz;
  PluginPtr<Bridge> bridge =
      loader.instantiate_as<Bridge>(PluginKind::kBridge, "foxglove", parameters, context);
  if (!quiet)
    std::cerr << "[foxglove] live view on ws://" << host << ":" << port
              << " (Foxglove: Open connection > Foxglove WebSocket)\n";
  return bridge;
}

PublishesChannels& channels_of(Bridge& bridge) {
  auto* channels = dynamic_cast<PublishesChannels*>(&bridge);
  if (channels == nullptr)
    throw PluginLoadError("the foxglove bridge plugin does not take channel messages");
  return *channels;
}

fs::path recording_file_in(const fs::path& folder) {
  if (!fs::is_directory(folder))
    throw UsageError{"--record: '" + folder.string() +
                     "' is not a folder (serve records into one)"};
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char name[64];
  std::strftime(name, sizeof(name), "serve-%Y%m%dT%H%M%SZ.mcap", &utc);
  return folder / name;
}

void SceneOutputs::close(bool quiet) {
  if (!recording) return;
  recording->close();
  if (!quiet)
    std::cerr << "[record] " << recording->message_count() << " messages in "
              << recording->file().string() << "\n";
}

SceneOutputs open_scene_outputs(Session& session, const std::string& foxglove_address,
                                const fs::path& record_file, bool quiet,
                                std::optional<double> stream_rate_hz) {
  SceneOutputs outputs;
  std::vector<PublishesChannels*> sinks;
  if (!foxglove_address.empty()) {
    outputs.live_view = open_live_view(session.loader(), foxglove_address, &session.config().map,
                                       quiet, stream_rate_hz);
    sinks.push_back(&channels_of(*outputs.live_view));
  }
  if (!record_file.empty()) {
    outputs.recording = std::make_unique<McapWriter>(record_file);
    sinks.push_back(outputs.recording.get());
  }
  if (sinks.empty()) return outputs;
  outputs.scene = std::make_unique<SceneStream>(session.config().map, sinks);
  outputs.scene->start(session.body().observe());
  return outputs;
}

void show_run(RunRequest* request, SceneStream* scene, const std::string& command_id) {
  request->on_sample = [scene](const BodySample& sample) { scene->sample(sample); };
  request->on_plan = [scene, command_id](const WorldState& start,
                                         const std::vector<PlanStep>& steps) {
    scene->plan(command_id, start, steps);
  };
  request->on_primitive = [scene, command_id](std::size_t index, PrimitiveAction action) {
    scene->primitive(command_id, index, action);
  };
  request->on_step = [scene](const WorldState& observed) { scene->state(observed); };
}

}  // namespace strata::cli
