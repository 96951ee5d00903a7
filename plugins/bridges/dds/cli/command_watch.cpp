// `strata watch`: prints the results, statuses and poses a `strata serve` publishes.
#include "cli_command.hpp"

#if STRATA_HAVE_DDS
#include <atomic>
#include <csignal>
#include <iostream>

#include "strata_dds/bridge_client.hpp"
#include "strata_dds/client_flags.hpp"
#include "strata_dds/event_format.hpp"

namespace strata::cli {
namespace {

std::string usage() {
  return "usage: strata watch [options]\n"
         "  Prints results, statuses and poses as they arrive, until Ctrl-C.\n"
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
  dds::BridgeClient client(options);
  std::signal(SIGINT, stop_watching);
  std::signal(SIGTERM, stop_watching);
  std::cerr << "watching DDS domain " << client.domain_id() << " (Ctrl-C to stop)\n";
  const bool json = arguments.has("--json");
  const auto start = std::chrono::steady_clock::now();
  long long printed = 0;
  bool found = false;
  while (!watch_stopped) {
    if (!found && client.server_matched()) {
      found = true;
      std::cerr << "found a Strata server" << std::endl;
    }
    if (timeout_s > 0.0 &&
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() >=
            timeout_s) {
      break;
    }
    for (const dds::ClientEvent& event : client.receive(std::chrono::milliseconds(100))) {
      std::cout << (json ? dds::event_json(event) : dds::event_line(event)) << std::endl;
      if (count > 0 && ++printed >= count) return 0;
    }
  }
  return 0;
}

const Registration registration("watch", Command{"print results, statuses and poses from DDS",
                                                 usage(), run_watch});

}  // namespace
}  // namespace strata::cli
#endif
