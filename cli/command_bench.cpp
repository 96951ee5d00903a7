// `strata bench <name>`: dispatches to the registered benchmarks (planning, grounding, sim, ...).
#include <iostream>

#include "cli_command.hpp"
#include "external_commands.hpp"

namespace strata::cli {

std::map<std::string, Command>& bench_registry() {
  static std::map<std::string, Command> benches;
  return benches;
}

BenchRegistration::BenchRegistration(const std::string& name, Command command) {
  bench_registry()[name] = std::move(command);
}

namespace {

/// The registered benchmarks and the external `strata-bench-NAME` programs, one a line.
std::string bench_list() {
  std::string list = "benchmarks:\n";
  for (const auto& [name, command] : bench_registry()) {
    list += "  " + name + std::string(name.size() < 10 ? 10 - name.size() : 1, ' ') +
            command.summary + "\n";
  }
  // External benchmarks: `strata-bench-NAME` programs (e.g. the DDS bridge's `bridge`).
  for (const auto& [program_name, program] : external_commands()) {
    if (program_name.rfind("bench-", 0) != 0) continue;
    const std::string name = program_name.substr(6);
    if (bench_registry().count(name)) continue;
    list += "  " + name + std::string(name.size() < 10 ? 10 - name.size() : 1, ' ') + "(" +
            program.string() + ")\n";
  }
  return list + "\n`strata bench <benchmark> --help` shows its options.";
}

int run_bench(const std::vector<std::string>& args) {
  if (args.empty() || args[0] == "--list") {
    std::cout << "usage: strata bench <benchmark> [options]\n\n" << bench_list() << "\n";
    return 0;
  }
  const std::vector<std::string> rest(args.begin() + 1, args.end());
  const auto it = bench_registry().find(args[0]);
  if (it == bench_registry().end()) {
    if (const auto program = find_external_command("bench-" + args[0]))
      return run_external(*program, rest);
    throw UsageError{"unknown benchmark '" + args[0] + "'\n\n" + bench_list()};
  }
  if (!rest.empty() && (rest[0] == "--help" || rest[0] == "-h")) {
    std::cout << it->second.usage << "\n";
    return 0;
  }
  try {
    return it->second.run(rest);
  } catch (const UsageError& error) {
    std::cerr << "strata bench " << args[0] << ": " << error.message << "\n\n"
              << it->second.usage << "\n";
    return 2;
  }
}

const Registration bench_registration(
    "bench", Command{"timings: planning, grounding, sim, bridge, memory",
                     "usage: strata bench <benchmark> [options]  (`strata bench` alone lists them)",
                     run_bench});

}  // namespace

}  // namespace strata::cli
