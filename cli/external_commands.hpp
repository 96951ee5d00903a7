#pragma once
// External commands, git-style: `strata NAME ARGS` runs the program `strata-NAME ARGS` when
// NAME is no built-in command (`strata bench NAME` runs `strata-bench-NAME`). Programs are
// looked up beside `strata`, then on the plugin search path, then on PATH.

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace strata::cli {

/// The folders searched for `strata-<name>` programs, in order.
std::vector<std::filesystem::path> external_command_path();

/// The program `strata-<name>`, if one is found.
std::optional<std::filesystem::path> find_external_command(const std::string& name);

/// Every `strata-<name>` program found (the first of a name wins), by <name>.
std::map<std::string, std::filesystem::path> external_commands();

/// Replaces this process by `program ARGS` with STRATA_CLI set to this `strata`; returns only
/// when that fails (exit status 127, with the reason on stderr).
int run_external(const std::filesystem::path& program, const std::vector<std::string>& args);

}  // namespace strata::cli
