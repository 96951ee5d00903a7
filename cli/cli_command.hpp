#pragma once
// The `strata` program's subcommands register themselves here, one file per subcommand.

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace strata::cli {

/// A subcommand: takes its arguments (after the subcommand name), returns the exit status.
struct Command {
  std::string summary;  ///< one line for `strata help`
  std::string usage;    ///< full usage text
  std::function<int(const std::vector<std::string>& args)> run;
};

std::map<std::string, Command>& registry();

/// Registers at static-initialisation time: `static const Registration r("run", {...});`
struct Registration {
  Registration(const std::string& name, Command command);
};

/// Thrown for bad command-line usage; main prints it with the subcommand's usage, exit 2.
struct UsageError {
  std::string message;
};

/// Minimal flag parsing: `--name value`, `--flag`, and positionals.
class Arguments {
 public:
  /// `value_flags` take a value, `bool_flags` do not; anything else starting with -- is an error.
  Arguments(const std::vector<std::string>& args, const std::vector<std::string>& value_flags,
            const std::vector<std::string>& bool_flags);
  bool has(const std::string& flag) const;
  std::string value(const std::string& flag, const std::string& fallback = "") const;
  /// Integer/double flags: a UsageError names the flag and the bad value.
  long long integer(const std::string& flag, long long fallback) const;
  double number(const std::string& flag, double fallback) const;
  const std::vector<std::string>& positionals() const { return positionals_; }

 private:
  std::map<std::string, std::string> values_;
  std::vector<std::string> positionals_;
};

}  // namespace strata::cli

namespace strata::cli {

/// `strata bench <name> ...`: each benchmark registers itself like a command.
std::map<std::string, Command>& bench_registry();

struct BenchRegistration {
  BenchRegistration(const std::string& name, Command command);
};

}  // namespace strata::cli
