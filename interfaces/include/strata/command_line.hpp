#pragma once
/// @file
/// Command-line helpers shared by the `strata` program and external `strata-<name>` programs:
/// one command, its flags, and how it reports bad usage. `strata NAME ...` runs the program
/// `strata-NAME` when it has no built-in command NAME (see ARCHITECTURE.md).

#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "strata/executable_dir.hpp"
#include "strata/export.hpp"

namespace strata::cli {

/// A subcommand: takes its arguments (after the subcommand name), returns the exit status.
struct Command {
  std::string summary;  ///< one line for `strata help`
  std::string usage;    ///< full usage text
  std::function<int(const std::vector<std::string>& args)> run;
};

/// The commands of this program, by name.
STRATA_EXPORT std::map<std::string, Command>& registry();

/// Registers at static-initialisation time: `static const Registration r("run", {...});`
struct STRATA_EXPORT Registration {
  Registration(const std::string& name, Command command);
};

/// Thrown for bad command-line usage; the caller prints it with the command's usage, exit 2.
struct UsageError {
  std::string message;
};

/// Minimal flag parsing: `--name value`, `--name=value`, `--flag`, and positionals.
class STRATA_EXPORT Arguments {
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

/// Runs `command` with `args` as `strata <shown_name>`: a UsageError prints its message and the
/// usage on stderr (exit 2), any other exception "strata <shown_name>: error: ..." (exit 1).
STRATA_EXPORT int run_command(const std::string& shown_name, const Command& command,
                              const std::vector<std::string>& args);

/// The whole main() of an external `strata-<name>` program that registered one Command:
/// `--help` prints its usage; errors are shown as from `strata <name>` (`strata-bench-bridge`
/// is `strata bench bridge`).
STRATA_EXPORT int run_external_command(int argc, char** argv);

/// The `strata` program, for an external command that runs other subcommands: $STRATA_CLI (set
/// by `strata` when it runs an external command), else `strata` beside this program, else
/// "strata" (found on PATH).
STRATA_EXPORT std::filesystem::path strata_program();

}  // namespace strata::cli
