#pragma once
// The `strata` program's subcommands register themselves (strata/command_line.hpp), one file
// per subcommand; benchmarks register under `strata bench`.

#include <map>
#include <string>

#include "strata/command_line.hpp"

namespace strata::cli {

/// `strata bench <name> ...`: each benchmark registers itself like a command.
std::map<std::string, Command>& bench_registry();

struct BenchRegistration {
  BenchRegistration(const std::string& name, Command command);
};

}  // namespace strata::cli
