#include "child_process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace strata::dds::test {

namespace {

std::string read_file(const std::filesystem::path& file) {
  std::ifstream stream(file);
  std::ostringstream text;
  text << stream.rdbuf();
  return text.str();
}

std::filesystem::path output_file(const std::string& kind) {
  static std::atomic<int> counter{0};
  const std::filesystem::path folder = std::filesystem::path(binary_dir()) / "dds_test_output";
  std::filesystem::create_directories(folder);
  return folder / (std::to_string(::getpid()) + "-" + std::to_string(counter++) + "." + kind);
}

}  // namespace

ChildProcess::ChildProcess(std::vector<std::string> argv,
                           const std::map<std::string, std::string>& extra_env)
    : stdout_file_(output_file("out")), stderr_file_(output_file("err")) {
  std::vector<std::string> environment;
  for (char** entry = environ; *entry != nullptr; ++entry) {
    const std::string text = *entry;
    const std::string key = text.substr(0, text.find('='));
    if (extra_env.count(key) == 0) environment.push_back(text);
  }
  for (const auto& [key, value] : extra_env) environment.push_back(key + "=" + value);
  // Servers keep their accepted request ids under XDG_STATE_HOME: one folder per test
  // process, so a rerun never meets the ids of an earlier one (and a restart in the same
  // test does, as it should).
  if (extra_env.count("XDG_STATE_HOME") == 0) {
    std::erase_if(environment,
                  [](const std::string& entry) { return entry.rfind("XDG_STATE_HOME=", 0) == 0; });
    environment.push_back("XDG_STATE_HOME=" + binary_dir() + "/dds_test_state/" +
                          std::to_string(::getpid()));
  }
  std::vector<char*> arg_pointers;
  for (std::string& arg : argv) arg_pointers.push_back(arg.data());
  arg_pointers.push_back(nullptr);
  std::vector<char*> env_pointers;
  for (std::string& entry : environment) env_pointers.push_back(entry.data());
  env_pointers.push_back(nullptr);

  pid_ = ::fork();
  if (pid_ < 0) throw std::runtime_error("fork failed");
  if (pid_ == 0) {
    const int out = ::open(stdout_file_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = ::open(stderr_file_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(out, STDOUT_FILENO);
    ::dup2(err, STDERR_FILENO);
    ::execve(arg_pointers[0], arg_pointers.data(), env_pointers.data());
    ::_exit(127);
  }
}

ChildProcess::~ChildProcess() {
  if (!exit_status_) kill_now();
}

bool ChildProcess::running() {
  if (exit_status_) return false;
  int status = 0;
  if (::waitpid(pid_, &status, WNOHANG) == pid_) {
    exit_status_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    return false;
  }
  return true;
}

bool ChildProcess::wait_for_stdout(const std::string& text,
                                   const std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    if (stdout_text().find(text) != std::string::npos) return true;
    if (!running()) return stdout_text().find(text) != std::string::npos;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

bool ChildProcess::wait_for_stderr(const std::string& text,
                                   const std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    if (stderr_text().find(text) != std::string::npos) return true;
    if (!running()) return stderr_text().find(text) != std::string::npos;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

std::optional<int> ChildProcess::wait_for_exit(const std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (running()) {
    if (std::chrono::steady_clock::now() >= deadline) return std::nullopt;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return exit_status_;
}

void ChildProcess::kill_now() {
  if (exit_status_) return;
  ::kill(pid_, SIGKILL);
  int status = 0;
  ::waitpid(pid_, &status, 0);
  exit_status_ = 128 + SIGKILL;
}

std::optional<int> ChildProcess::terminate(const std::chrono::milliseconds grace) {
  if (running()) ::kill(pid_, SIGTERM);
  const std::optional<int> status = wait_for_exit(grace);
  if (!status) kill_now();
  return status;
}

std::string ChildProcess::stdout_text() const {
  return read_file(stdout_file_);
}
std::string ChildProcess::stderr_text() const {
  return read_file(stderr_file_);
}

// The environment wins; the build's own paths are the fallback when a runner does not set it.
std::string strata_cli() {
  const char* cli = std::getenv("STRATA_CLI");
  return cli && *cli ? cli : STRATA_DDS_TEST_CLI;
}

std::string test_world(const std::string& name) {
  const char* source = std::getenv("STRATA_SOURCE_DIR");
  return std::string(source && *source ? source : STRATA_DDS_TEST_SOURCE_DIR) +
         "/plugins/bridges/dds/test/worlds/" + name;
}

std::unique_ptr<ChildProcess> start_serve(const std::string& world, const int domain,
                                          const std::vector<std::string>& extra) {
  std::vector<std::string> argv{strata_cli(), "serve", test_world(world), "--domain",
                                std::to_string(domain)};
  argv.insert(argv.end(), extra.begin(), extra.end());
  return std::make_unique<ChildProcess>(argv);
}

std::string binary_dir() {
  const char* binary = std::getenv("STRATA_BINARY_DIR");
  return binary && *binary ? binary : STRATA_DDS_TEST_BINARY_DIR;
}

}  // namespace strata::dds::test
