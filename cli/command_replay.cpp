// `strata replay FILE.mcap`: what a recording holds, its scene as a PNG, or the recording
// played into the Foxglove live view at its recorded pace.
#include <atomic>
#include <cmath>
#include <csignal>
#include <iostream>
#include <nlohmann/json.hpp>
#include <thread>

#include "cli_command.hpp"
#include "scene_outputs.hpp"
#include "strata/domain/cleanup_domain.hpp"
#include "strata/runtime/map_renderer.hpp"
#include "strata/runtime/mcap_file.hpp"
#include "strata/runtime/scene_stream.hpp"

namespace strata::cli {
namespace {

constexpr const char* kReplayUsage =
    "usage: strata replay FILE.mcap [--foxglove [HOST:]PORT [--foxglove-rate HZ]] [--speed X]\n"
    "                    [--png FILE]\n"
    "  Reads a recording of `strata run --record` or `strata serve --record`: prints its channels\n"
    "  and message counts, draws its scene (the map, the last state and the robot's path) with\n"
    "  --png, and with --foxglove plays it into a Foxglove live view at the recorded pace\n"
    "  (prints \"ready\" on stdout once it listens, \"done\" when the recording has played).\n"
    "\n"
    "  --foxglove [HOST:]PORT  where the live view listens (host default 127.0.0.1)\n"
    "  --foxglove-rate HZ   pose, /tf and velocity messages per second of wall time at most in\n"
    "                       the live view (default 30; 0: every sample; the newest is sent,\n"
    "                       the last of a command always; recordings keep every sample)\n"
    "  --speed X            play X times faster than recorded (default 1; > 0)\n"
    "  --png FILE           draw the recorded scene\n"
    "  --quiet              no log lines on stderr";

std::atomic<bool> stop_replay{false};

extern "C" void request_replay_stop(int) {
  stop_replay = true;
}

void print_summary(const McapReader& reader) {
  const double seconds = (reader.end_time_ns() - reader.start_time_ns()) / 1e9;
  std::cout << "messages  " << reader.message_count() << " in " << reader.chunk_count()
            << " chunks, " << seconds << " s simulated\n";
  const auto counts = reader.message_counts();
  for (const MessageChannel& channel : reader.channels()) {
    const auto it = counts.find(channel.id);
    std::cout << "  " << channel.topic << "  " << channel.schema_name << "  "
              << (it == counts.end() ? 0 : it->second) << "\n";
  }
}

void render_png(const McapReader& reader, const std::string& file) {
  WorldMap map;
  WorldState first, last;
  std::vector<BodyPose> trajectory;
  bool have_world = false;
  for (const McapMessage& message : reader.messages()) {
    if (message.channel_id == static_cast<std::uint16_t>(SceneChannel::kWorld)) {
      parse_world_message(message.data, &map, &last);
      if (!have_world) {  // the path starts where the robot stood
        first = last;
        trajectory.push_back(BodyPose{(first.agent.x + 0.5) * map.cell_size_m,
                                      (first.agent.y + 0.5) * map.cell_size_m, 0.0});
      }
      have_world = true;
    } else if (message.channel_id == static_cast<std::uint16_t>(SceneChannel::kPose)) {
      const auto pose = nlohmann::json::parse(message.data).at("pose");
      const double z = pose.at("orientation").at("z");
      const double w = pose.at("orientation").at("w");
      trajectory.push_back(BodyPose{pose.at("position").at("x").get<double>(),
                                    pose.at("position").at("y").get<double>(),
                                    2 * std::atan2(z, w)});
    }
  }
  if (!have_world) throw std::runtime_error("--png: the recording has no /strata/world message");
  const CleanupHierarchy hierarchy(map, ActionSet::kCardinal);
  RenderOptions options;
  options.title = map.name + " (replayed)";
  render_run_png(file, hierarchy, {first, last}, trajectory, options);
  std::cout << "wrote " << file << "\n";
}

/// The recording's channels, the scene's stream channels (the pose) marked as such: a recording
/// does not store the mark.
std::vector<MessageChannel> replayed_channels(const McapReader& reader) {
  std::vector<MessageChannel> channels = reader.channels();
  const std::vector<MessageChannel> scene = scene_channels();
  for (MessageChannel& channel : channels) {
    for (const MessageChannel& known : scene)
      channel.stream = channel.stream || (known.stream && known.topic == channel.topic);
  }
  return channels;
}

void play(const McapReader& reader, const std::string& address, double speed,
          std::optional<double> stream_rate_hz, bool quiet) {
  PluginLoader loader;
  PluginPtr<Bridge> live_view = open_live_view(loader, address, nullptr, quiet, stream_rate_hz);
  PublishesChannels& channels = channels_of(*live_view);
  channels.advertise_channels(replayed_channels(reader));
  std::signal(SIGINT, request_replay_stop);
  std::signal(SIGTERM, request_replay_stop);
  std::cout << "ready" << std::endl;
  const auto wall_start = std::chrono::steady_clock::now();
  std::uint64_t refused = 0;
  for (const McapMessage& message : reader.messages()) {
    const double due_s = (message.log_time_ns - reader.start_time_ns()) / 1e9 / speed;
    while (!stop_replay.load()) {
      // Commands sent to a replay are not executed: they are only counted.
      std::vector<CommandRequest> ignored;
      live_view->poll(&ignored, std::chrono::milliseconds(0));
      refused += ignored.size();
      const double wait_s =
          due_s -
          std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
      if (wait_s <= 0) break;
      std::this_thread::sleep_for(std::chrono::duration<double>(std::min(wait_s, 0.05)));
    }
    if (stop_replay.load()) break;
    channels.publish_message(message.channel_id, message.log_time_ns, message.data);
  }
  channels.flush_streams();  // the view ends where the recording ends
  if (refused > 0 && !quiet)
    std::cerr << "[replay] " << refused << " commands received and not executed (a replay)\n";
  std::cout << "done" << std::endl;
  // Let the clients drain what was queued before the server goes.
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
}

int run_replay(const std::vector<std::string>& args) {
  const Arguments arguments(args, {"--foxglove", "--foxglove-rate", "--speed", "--png"},
                            {"--quiet"});
  if (arguments.positionals().size() != 1) throw UsageError{"expected one FILE.mcap"};
  const double speed = arguments.number("--speed", 1.0);
  if (!(speed > 0.0) || !std::isfinite(speed))
    throw UsageError{"--speed: expected a number > 0, got '" + arguments.value("--speed") + "'"};
  const McapReader reader(arguments.positionals()[0]);
  print_summary(reader);
  if (arguments.has("--png")) render_png(reader, arguments.value("--png"));
  if (arguments.has("--foxglove"))
    play(reader, arguments.value("--foxglove"), speed, live_view_rate(arguments),
         arguments.has("--quiet"));
  return 0;
}

const Registration replay_registration("replay",
                                       Command{"read a recording, draw it or play it live",
                                               kReplayUsage, run_replay});

}  // namespace
}  // namespace strata::cli
