// `strata watch`: prints the results, statuses and poses a `strata serve` publishes.
#include "cli_command.hpp"

#if STRATA_HAVE_DDS
#include <atomic>
#include <csignal>
#include <iostream>
#include <thread>

#include "strata_dds/bridge_client.hpp"
#include "strata_dds/client_flags.hpp"
#include "strata_dds/event_format.hpp"
#include "strata_dds/robot_discovery.hpp"

namespace strata::cli {
namespace {

std::string usage() {
  return "usage: strata watch [options]\n"
         "  Prints results, statuses and poses as they arrive, until Ctrl-C (each status once; "
         "one\n"
         "  its reader missed comes before the result that lists it). Without --robot it\n"
         "  shows every robot served on the domain (each line names its namespace); with\n"
         "  --robot NS only that one.\n"
         "\n"
         "  --json               one JSON object per line\n"
         "  --no-pose            leave out poses\n"
         "  --count N            stop after N lines\n"
         "  --timeout S          stop after S seconds\n" +
         dds::client_flags_usage();
}

std::atomic<bool> watch_stopped{false};

extern "C" void stop_watching(int) {
  watch_stopped = true;
}

int run_watch(const std::vector<std::string>& args) {
  std::vector<std::string> value_flags = dds::client_value_flags();
  value_flags.insert(value_flags.end(), {"--count", "--timeout"});
  std::vector<std::string> bool_flags = dds::client_bool_flags();
  bool_flags.insert(bool_flags.end(), {"--json", "--no-pose"});
  const Arguments arguments(args, value_flags, bool_flags);
  if (!arguments.positionals().empty()) throw UsageError{"watch takes no positional arguments"};
  const long long count = arguments.integer("--count", 0);
  const double timeout_s = arguments.number("--timeout", 0.0);
  if (count < 0 || timeout_s < 0.0) throw UsageError{"--count and --timeout must not be negative"};
  std::map<std::string, std::string> flags;
  for (const std::string& flag : dds::client_value_flags()) {
    if (arguments.has(flag)) flags[flag] = arguments.value(flag);
  }
  for (const std::string& flag : dds::client_bool_flags()) {
    if (arguments.has(flag)) flags[flag] = "true";
  }
  dds::ClientOptions options;
  try {
    options.network = dds::network_options_from_flags(flags);
    options.robot_namespace = dds::robot_namespace_from_flags(flags);
  } catch (const std::invalid_argument& error) {
    throw UsageError{error.what()};
  }
  options.name = "strata-watch";
  options.listen_to_poses = !arguments.has("--no-pose");
  std::signal(SIGINT, stop_watching);
  std::signal(SIGTERM, stop_watching);
  const bool json = arguments.has("--json");
  const bool every_robot = !arguments.has("--robot");
  std::unique_ptr<dds::RobotDiscovery> discovery;
  std::vector<std::pair<std::string, std::unique_ptr<dds::BridgeClient>>> robots;
  if (every_robot) {
    discovery = std::make_unique<dds::RobotDiscovery>(options.network);
  } else {
    robots.emplace_back("", std::make_unique<dds::BridgeClient>(options));
  }
  std::cerr << "watching DDS domain " << dds::resolve_domain_id(options.network.domain_id)
            << (every_robot ? ", every robot" : "") << " (Ctrl-C to stop)\n";
  const auto start = std::chrono::steady_clock::now();
  // Each status once, also those this watch's readers missed (a result lists them).
  dds::ObserverLedger ledger;
  long long printed = 0;
  bool found = false;
  while (!watch_stopped) {
    if (discovery) {
      for (const std::string& robot : discovery->newly_found()) {
        dds::ClientOptions robot_options = options;
        robot_options.robot_namespace = robot;
        const std::string label = "/" + robot;
        std::cerr << "found robot " << label << std::endl;
        robots.emplace_back(label, std::make_unique<dds::BridgeClient>(robot_options));
      }
    }
    if (!every_robot && !found && robots.front().second->server_matched()) {
      found = true;
      std::cerr << "found a Strata server" << std::endl;
    }
    if (timeout_s > 0.0 &&
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() >=
            timeout_s) {
      break;
    }
    if (robots.empty()) std::this_thread::sleep_for(std::chrono::milliseconds(100));
    // One pass over every robot takes about 100 ms.
    const auto slice = std::chrono::milliseconds(std::max<long long>(
        5, 100 / std::max<long long>(1, static_cast<long long>(robots.size()))));
    for (const auto& [label, client] : robots) {
      for (dds::ClientEvent& heard : client->receive(slice)) {
        heard.robot = label;
        for (const dds::ClientEvent& event : ledger.admit(heard)) {
          std::cout << (json ? dds::event_json(event) : dds::event_line(event)) << std::endl;
          if (count > 0 && ++printed >= count) return 0;
        }
      }
    }
  }
  return 0;
}

const Registration registration("watch", Command{"print results, statuses and poses from DDS",
                                                 usage(), run_watch});

}  // namespace
}  // namespace strata::cli
#endif
