// `strata send TEXT`: a DDS client. Publishes a command, prints its statuses and result; the
// exit status says how it went. Needs no world file.
#include "cli_command.hpp"

#if STRATA_HAVE_DDS
#include <iostream>

#include "strata_dds/bridge_client.hpp"
#include "strata_dds/client_flags.hpp"
#include "strata_dds/event_format.hpp"
#include "strata_dds/messages.hpp"

namespace strata::cli {
namespace {

std::string usage() {
  return "usage: strata send TEXT [options]\n"
         "  Publishes TEXT to a `strata serve` over DDS and prints the statuses and the result.\n"
         "\n"
         "  --goal               TEXT is a formal goal (\"L2 blockInRegion block0 roomIsBlue\")\n"
         "  --wait               wait for the final result (succeeded/failed/preempted), not just "
         "the\n"
         "                       grounding\n"
         "  --json               one JSON object per status/result line\n"
         "  --id ID              the request id (default: generated)\n"
         "  --ros                publish as ROS 2 std_msgs/String on /strata/command (as `ros2 "
         "topic pub`\n"
         "                       would); the server then picks the id and results are matched by "
         "text\n"
         "  --timeout S          give up after S seconds (default 10; 300 with --wait)\n"
         "  --discovery S        how long to look for a server (default 10)\n"
         "  --quiet              print only the result\n" +
         dds::client_flags_usage() +
         "\n  exit status: 0 grounded (or succeeded with --wait), 1 rejected/failed/preempted,\n"
         "  2 bad usage, 3 no server or no answer in time";
}

std::map<std::string, std::string> given_flags(const Arguments& arguments) {
  std::map<std::string, std::string> flags;
  for (const std::string& flag : dds::client_value_flags()) {
    if (arguments.has(flag)) flags[flag] = arguments.value(flag);
  }
  for (const std::string& flag : dds::client_bool_flags()) {
    if (arguments.has(flag)) flags[flag] = "true";
  }
  return flags;
}

int run_send(const std::vector<std::string>& args) {
  std::vector<std::string> value_flags = dds::client_value_flags();
  value_flags.insert(value_flags.end(), {"--id", "--timeout", "--discovery"});
  std::vector<std::string> bool_flags = dds::client_bool_flags();
  bool_flags.insert(bool_flags.end(), {"--goal", "--wait", "--json", "--ros", "--quiet"});
  const Arguments arguments(args, value_flags, bool_flags);
  if (arguments.positionals().size() != 1) throw UsageError{"expected one TEXT (quote it)"};
  const std::string text = arguments.positionals()[0];
  const bool wait = arguments.has("--wait");
  const bool json = arguments.has("--json");
  const bool quiet = arguments.has("--quiet");
  if (arguments.has("--ros") && (arguments.has("--goal") || arguments.has("--id"))) {
    throw UsageError{"--ros sends plain text: it takes neither --goal nor --id"};
  }
  const double timeout_s = arguments.number("--timeout", wait ? 300.0 : 10.0);
  const double discovery_s = arguments.number("--discovery", 10.0);
  if (timeout_s <= 0.0 || discovery_s <= 0.0)
    throw UsageError{"--timeout and --discovery must be positive"};

  dds::ClientOptions options;
  try {
    options.network = dds::network_options_from_flags(given_flags(arguments));
    options.robot_namespace = dds::robot_namespace_from_flags(given_flags(arguments));
  } catch (const std::invalid_argument& error) {
    throw UsageError{error.what()};
  }
  // Refused before sending: with --ros there is no id to match the server's rejection on.
  const auto text_problem = dds::command_text_problem(text, std::string::npos);
  if (arguments.has("--ros") && text_problem) throw UsageError{"--ros: " + *text_problem};
  options.name = "strata-send";
  dds::BridgeClient client(options);
  if (!client.wait_for_server(
          std::chrono::milliseconds(static_cast<long long>(discovery_s * 1000)))) {
    std::cerr << "strata send: no Strata server found on DDS domain " << client.domain_id()
              << " within " << discovery_s << " s (is `strata serve` running with the same domain, "
              << "interfaces and security?)\n";
    return 3;
  }
  const auto print = [&](const dds::ClientEvent& event) {
    const bool is_result = event.kind == dds::ClientEvent::Kind::kResult;
    if (quiet && !is_result) return;
    std::cout << (json ? dds::event_json(event) : dds::event_line(event)) << std::endl;
  };
  const auto timeout = std::chrono::milliseconds(static_cast<long long>(timeout_s * 1000));

  CommandResult result;
  bool answered = false;
  if (arguments.has("--ros")) {
    // No id to match on: the first result for this text (final, with --wait) is ours; it lists
    // the command's statuses before it, so they are shown too.
    client.send_text(text);
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    std::string id;
    dds::StatusLedger ledger;
    while (!answered && std::chrono::steady_clock::now() < deadline) {
      for (const dds::ClientEvent& heard : client.receive(std::chrono::milliseconds(100))) {
        if (heard.kind == dds::ClientEvent::Kind::kResult && id.empty() &&
            heard.result.text == text) {
          id = heard.id;
        }
        if (id.empty() || heard.id != id || answered) continue;
        for (const dds::ClientEvent& event : ledger.admit(heard)) {
          print(event);
          if (event.kind == dds::ClientEvent::Kind::kResult &&
              (!wait || dds::is_terminal(event.result.status))) {
            result = event.result;
            answered = true;
            break;
          }
        }
      }
    }
  } else {
    CommandRequest request;
    request.id = arguments.value("--id", client.next_id());
    request.text = text;
    request.is_goal = arguments.has("--goal");
    dds::CallOutcome outcome;
    try {
      outcome = client.call(request, wait, timeout, print);
    } catch (const std::invalid_argument& error) {
      throw UsageError{error.what()};
    }
    answered = outcome.answered;
    result = outcome.result;
    if (outcome.server_lost) {
      std::cerr << "strata send: " << outcome.problem << "\n";
      return 3;
    }
  }
  if (!answered) {
    std::cerr << "strata send: no " << (wait ? "final " : "") << "result within " << timeout_s
              << " s\n";
    return 3;
  }
  const bool success = wait ? result.status == CommandStatus::kSucceeded
                            : result.status == CommandStatus::kGrounded ||
                                  result.status == CommandStatus::kSucceeded;
  return success ? 0 : 1;
}

const Registration registration("send", Command{"send a command to a `strata serve` over DDS",
                                                usage(), run_send});

}  // namespace
}  // namespace strata::cli
#endif
