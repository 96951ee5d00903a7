// `strata serve WORLD`: the runtime with a bridge (DDS by default), running until stopped.
#include <algorithm>
#include <atomic>
#include <csignal>
#include <iostream>

#include "cli_command.hpp"
#include "scene_outputs.hpp"
#include "strata/runtime/bridge_group.hpp"
#include "strata/runtime/command_server.hpp"
#include "strata/runtime/plugin_loader.hpp"
#include "strata/runtime/session.hpp"
#include "strata/runtime/world_config.hpp"
#include "strata/velocity_commands.hpp"

namespace strata::cli {
namespace {

constexpr const char* kServeUsage =
    "usage: strata serve WORLD [options]\n"
    "  Runs the world with its bridge until stopped (Ctrl-C / SIGTERM). Commands arrive as\n"
    "  ROS 2 std_msgs/String on /strata/command (DDS rt/strata/command) or as\n"
    "  strata_msgs/CommandRequest on /strata/request; results, statuses and poses go out on\n"
    "  /strata/result, /strata/status and /strata/pose (and /cmd_vel for a body driving a base).\n"
    "\n"
    "  --bridge ID          a bridge ID of the world (default: the world's default, else plugin "
    "dds)\n"
    "  --body ID            a body ID of the world\n"
    "  --grounder ID        a grounder ID of the world\n"
    "  --domain N           DDS domain id (default: the bridge's domain_id, else ROS_DOMAIN_ID, "
    "else 0)\n"
    "  --interfaces LIST    network interfaces, comma-separated (default: the bridge's, \"lo\")\n"
    "  --peers LIST         unicast discovery addresses, comma-separated\n"
    "  --queue-depth N      commands that may wait for execution (more are rejected)\n"
    "  --set KEY=VALUE      any other bridge parameter (repeatable as --set a=1,b=2)\n"
    "  --ground-only        answer the grounding of each command but do not execute it\n"
    "  --corpus DIR         corpus to train a missing grounder model from\n"
    "  --foxglove [HOST:]PORT  also serve a Foxglove WebSocket live view (host default\n"
    "                       127.0.0.1; Foxglove's port is 8765): map, pose, plan, command log;\n"
    "                       clients may publish {\"text\": ...} on /strata/command\n"
    "  --foxglove-rate HZ   pose, /tf and velocity messages per second of wall time at most in\n"
    "                       the live view (default 30; 0: every sample; the newest is sent,\n"
    "                       the last of a command always; recordings keep every sample)\n"
    "  --record DIR         record the session as DIR/serve-<UTC time>.mcap (closed on stop)\n"
    "  --quiet              no log lines on stderr\n"
    "  Prints \"ready\" on stdout once it listens; exit status 0 after a clean stop.";

std::atomic<bool> stop_requested{false};

extern "C" void request_stop(int) {
  stop_requested = true;
}

const PluginInstanceConfig* chosen_bridge(const WorldConfig& config, const std::string& requested) {
  if (!requested.empty()) return &config.instance(PluginKind::kBridge, requested);
  if (!config.default_bridge.empty())
    return &config.instance(PluginKind::kBridge, config.default_bridge);
  if (!config.bridges.empty()) return &config.bridges.begin()->second;
  return nullptr;
}

void override_parameter(const PluginInfo& info, std::map<std::string, ParameterValue>* parameters,
                        const std::string& key, const std::string& text) {
  for (const ParameterSpec& spec : info.schema) {
    if (spec.name == key) {
      (*parameters)[key] = ParameterValues::parse_text(spec, text);
      return;
    }
  }
  throw UsageError{"bridge plugin '" + info.name + "' has no parameter '" + key + "'"};
}

int run_serve(const std::vector<std::string>& args) {
  const Arguments arguments(
      args,
      {"--bridge", "--body", "--grounder", "--domain", "--interfaces", "--peers", "--queue-depth",
       "--set", "--corpus", "--foxglove", "--foxglove-rate", "--record"},
      {"--ground-only", "--quiet"});
  if (arguments.positionals().size() != 1) throw UsageError{"expected one WORLD file"};
  const bool quiet = arguments.has("--quiet");

  SessionOptions session_options;
  session_options.body_id = arguments.value("--body");
  session_options.grounder_id = arguments.value("--grounder");
  session_options.corpus_dir = arguments.value("--corpus");
  const std::unique_ptr<Session> session =
      Session::open(arguments.positionals()[0], session_options);
  const WorldConfig& config = session->config();
  // Load (or train) the grounder now: a bad --grounder or a corrupt model fails here, before
  // "ready", instead of rejecting every text command later (issue 11 item 13).
  session->grounder();

  PluginInstanceConfig bridge_config;
  if (const PluginInstanceConfig* configured = chosen_bridge(config, arguments.value("--bridge"))) {
    bridge_config = *configured;
    bridge_config.parameters = require_validated(config, *configured, session->loader());
  } else {
    bridge_config.id = "dds";
    bridge_config.kind = PluginKind::kBridge;
    bridge_config.plugin = "dds";
  }
  const PluginInfo info = session->loader().find(PluginKind::kBridge, bridge_config.plugin);
  std::map<std::string, ParameterValue> parameters = bridge_config.parameters;
  const std::pair<const char*, const char*> flag_keys[] = {{"--domain", "domain_id"},
                                                           {"--interfaces", "interfaces"},
                                                           {"--peers", "peers"},
                                                           {"--queue-depth", "queue_depth"}};
  for (const auto& [flag, key] : flag_keys) {
    if (arguments.has(flag)) override_parameter(info, &parameters, key, arguments.value(flag));
  }
  for (const std::string& assignment : arguments.has("--set")
                                           ? std::vector<std::string>{arguments.value("--set")}
                                           : std::vector<std::string>{}) {
    std::size_t begin = 0;
    while (begin <= assignment.size()) {
      const std::size_t end = std::min(assignment.find(',', begin), assignment.size());
      const std::string item = assignment.substr(begin, end - begin);
      const std::size_t equals = item.find('=');
      if (equals == std::string::npos)
        throw UsageError{"--set: expected KEY=VALUE, got '" + item + "'"};
      override_parameter(info, &parameters, item.substr(0, equals), item.substr(equals + 1));
      begin = end + 1;
    }
  }
  const ParameterValues values = ParameterValues::validate(info.schema, parameters);
  PluginContext context;
  context.instance_id = bridge_config.id;
  context.config_dir =
      config.file.has_parent_path() ? config.file.parent_path() : std::filesystem::path(".");
  context.map = &config.map;
  PluginPtr<Bridge> bridge = session->loader().instantiate_as<Bridge>(
      PluginKind::kBridge, bridge_config.plugin, parameters, context);
  // A body that drives a base by velocity has its commands forwarded by a bridge that can.
  if (auto* forwarding = dynamic_cast<ForwardsBaseVelocity*>(bridge.get());
      forwarding != nullptr && commands_base_velocity(session->body()))
    forwarding->forward_base_velocity();

  CommandServerOptions options;
  if (values.has("queue_depth"))
    options.queue_depth = static_cast<std::size_t>(values.get_int("queue_depth"));
  options.ground_only = arguments.has("--ground-only");
  if (!quiet)
    options.log = [](const std::string& line) { std::cerr << "[serve] " << line << "\n"; };
  SceneOutputs scene = open_scene_outputs(
      *session, arguments.value("--foxglove"),
      arguments.has("--record") ? recording_file_in(arguments.value("--record")) : "", quiet,
      live_view_rate(arguments));
  options.scene = scene.scene.get();
  std::vector<Bridge*> bridges = {bridge.get()};
  if (scene.live_view) bridges.push_back(scene.live_view.get());
  BridgeGroup all_bridges(bridges);

  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  std::signal(SIGPIPE, SIG_IGN);
  {
    CommandServer server(*session, all_bridges, options);
    std::string domain = "ROS_DOMAIN_ID or 0";
    if (values.has("domain_id") && values.get_int("domain_id") >= 0)
      domain = std::to_string(values.get_int("domain_id"));
    if (!quiet) {
      std::cerr << "[serve] world " << config.map.name << ", bridge " << bridge_config.id << " ("
                << bridge_config.plugin << "), DDS domain " << domain << ", queue depth "
                << options.queue_depth << (options.ground_only ? ", ground only" : "") << "\n";
    }
    std::cout << "ready" << std::endl;
    server.serve(stop_requested);
    const CommandServerCounters counters = server.counters();
    if (!quiet) {
      std::cerr << "[serve] stopping: " << counters.received << " received, " << counters.grounded
                << " grounded, " << counters.rejected << " rejected (" << counters.queue_full
                << " queue full), " << counters.succeeded << " succeeded, " << counters.failed
                << " failed, " << counters.preempted << " preempted\n";
    }
  }
  scene.close(quiet);
  bridge.reset();
  return 0;
}

const Registration serve_registration("serve",
                                      Command{"run a world behind its DDS bridge until stopped",
                                              kServeUsage, run_serve});

}  // namespace
}  // namespace strata::cli
