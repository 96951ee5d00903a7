#pragma once
// A child process for the bridge tests: started with fork/exec, its output captured in files,
// always killed and reaped when the object goes away.

#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace strata::dds::test {

class ChildProcess {
 public:
  /// Starts `argv` with `extra_env` added to this process's environment.
  ChildProcess(std::vector<std::string> argv,
               const std::map<std::string, std::string>& extra_env = {});
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  pid_t pid() const { return pid_; }
  /// Waits until stdout contains `text`; false on timeout or when the child exited first.
  bool wait_for_stdout(const std::string& text, std::chrono::milliseconds timeout);
  bool wait_for_stderr(const std::string& text, std::chrono::milliseconds timeout);
  /// Waits for the exit status; nullopt on timeout (the child keeps running).
  std::optional<int> wait_for_exit(std::chrono::milliseconds timeout);
  bool running();
  void kill_now();  ///< SIGKILL and reap
  /// SIGTERM, then waits; SIGKILL if still running after `grace`.
  std::optional<int> terminate(std::chrono::milliseconds grace);
  std::string stdout_text() const;
  std::string stderr_text() const;

 private:
  pid_t pid_ = -1;
  std::optional<int> exit_status_;
  std::filesystem::path stdout_file_;
  std::filesystem::path stderr_file_;
};

/// $STRATA_CLI (the strata program), else this build's.
std::string strata_cli();
/// $STRATA_BINARY_DIR, else this build's top folder.
std::string binary_dir();
/// $STRATA_SOURCE_DIR/plugins/bridges/dds/test/worlds/<name>.
std::string test_world(const std::string& name);
/// Starts `strata serve <test world> --domain D EXTRA...`; the caller waits for "ready".
std::unique_ptr<ChildProcess> start_serve(const std::string& world, int domain,
                                          const std::vector<std::string>& extra = {});

}  // namespace strata::dds::test
