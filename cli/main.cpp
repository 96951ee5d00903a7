// The `strata` program: dispatches to the built-in subcommands, else to a `strata-<name>`
// program (external_commands.hpp).
#include <iostream>

#include "cli_command.hpp"
#include "external_commands.hpp"

namespace {

std::string padded(const std::string& name) {
  return name + std::string(name.size() < 10 ? 10 - name.size() : 1, ' ');
}

int print_help() {
  std::cout << "usage: strata <command> [options]\n\ncommands:\n";
  for (const auto& [name, command] : strata::cli::registry()) {
    std::cout << "  " << padded(name) << command.summary << "\n";
  }
  bool first = true;
  for (const auto& [name, program] : strata::cli::external_commands()) {
    // `strata-bench-NAME` programs are benchmarks: `strata bench` lists them.
    if (strata::cli::registry().count(name) || name.rfind("bench-", 0) == 0) continue;
    if (first) std::cout << "\nexternal commands (strata-<name> programs):\n";
    first = false;
    std::cout << "  " << padded(name) << program.string() << "\n";
  }
  std::cout << "\n`strata help <command>` shows a command's options.\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "help" || args[0] == "--help" || args[0] == "-h") {
    if (args.size() >= 2) {
      const auto it = strata::cli::registry().find(args[1]);
      if (it != strata::cli::registry().end()) {
        std::cout << it->second.usage << "\n";
        return 0;
      }
      if (const auto program = strata::cli::find_external_command(args[1]))
        return strata::cli::run_external(*program, {"--help"});
    }
    return args.empty() ? (print_help(), 2) : print_help();
  }
  const std::vector<std::string> rest(args.begin() + 1, args.end());
  const auto it = strata::cli::registry().find(args[0]);
  if (it == strata::cli::registry().end()) {
    if (const auto program = strata::cli::find_external_command(args[0]))
      return strata::cli::run_external(*program, rest);
    std::cerr << "strata: unknown command '" << args[0] << "'\n";
    print_help();
    return 2;
  }
  return strata::cli::run_command(args[0], it->second, rest);
}
