#pragma once
// Runs a shell command line (e.g. the `strata` program with arguments) and collects its stdout
// and exit status, as a user at a terminal would see them.

#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace strata::testing {

struct CliResult {
  int status = -1;  ///< the exit status, -1 if killed by a signal
  std::string out;
};

inline CliResult run_command_line(const std::string& command_line) {
  CliResult result;
  FILE* pipe = ::popen(command_line.c_str(), "r");
  if (pipe == nullptr) return result;
  char buffer[4096];
  std::size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) result.out.append(buffer, n);
  const int status = ::pclose(pipe);
  result.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

}  // namespace strata::testing
