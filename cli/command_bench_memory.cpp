// `strata bench memory`: the resident memory of `strata run WORLD` as it answers commands on
// standard input, after a first and a last count of commands (issue: it must stay flat).
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <thread>

#include "cli_command.hpp"
#include "strata/evaluation/corpus.hpp"

namespace strata::cli {
namespace {

constexpr const char* kBenchMemoryUsage =
    "usage: strata bench memory [WORLD] [--first N] [--last M] [--corpus DIR] [--floor PCT]\n"
    "  Runs `strata run WORLD --json` (default worlds/cleanup.yaml) on M commands from the corpus\n"
    "  (DIR, else the paper's, else corpus/; repeated) on standard input and reads its resident "
    "memory after\n"
    "  N and after M answers. Exit 1 when it grew by more than PCT percent (default 10).\n"
    "  --first N   default 10000\n"
    "  --last M    default 300000";

/// `strata run WORLD --json` with pipes to its standard input and output.
class RunProcess {
 public:
  explicit RunProcess(const std::string& world) {
    int to_child[2];
    int from_child[2];
    if (::pipe(to_child) != 0 || ::pipe(from_child) != 0)
      throw std::runtime_error("bench memory: pipe() failed");
    pid_ = ::fork();
    if (pid_ < 0) throw std::runtime_error("bench memory: fork() failed");
    if (pid_ == 0) {
      ::dup2(to_child[0], STDIN_FILENO);
      ::dup2(from_child[1], STDOUT_FILENO);
      for (const int end : {to_child[0], to_child[1], from_child[0], from_child[1]}) ::close(end);
      ::execl("/proc/self/exe", "strata", "run", world.c_str(), "--json",
              static_cast<char*>(nullptr));
      std::perror("bench memory: exec strata run");
      ::_exit(127);
    }
    ::close(to_child[0]);
    ::close(from_child[1]);
    input_ = ::fdopen(to_child[1], "w");
    output_ = ::fdopen(from_child[0], "r");
  }
  ~RunProcess() {
    close_input();
    if (output_ != nullptr) std::fclose(output_);
    ::kill(pid_, SIGTERM);
    int status = 0;
    ::waitpid(pid_, &status, 0);
  }
  FILE* input() { return input_; }
  void close_input() {
    if (input_ != nullptr) std::fclose(input_);
    input_ = nullptr;
  }
  /// Reads one answer line; false at the end of the output.
  bool read_answer() {
    int c = 0;
    bool any = false;
    while ((c = std::fgetc(output_)) != EOF) {
      any = true;
      if (c == '\n') return true;
    }
    return any;
  }
  /// Resident memory in kB (VmRSS).
  long rss_kb() const {
    std::ifstream status("/proc/" + std::to_string(pid_) + "/status");
    for (std::string line; std::getline(status, line);) {
      if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
    }
    return -1;
  }

 private:
  pid_t pid_ = -1;
  FILE* input_ = nullptr;
  FILE* output_ = nullptr;
};

std::vector<std::string> commands_from(const std::string& corpus_flag) {
  std::filesystem::path corpus = locate_paper_corpus(corpus_flag);
  if (corpus.empty()) corpus = "corpus";  // the project's, from the source tree
  std::vector<std::string> commands;
  for (const TrainingExample& example : read_corpus(corpus).all_examples()) {
    if (example.text.find('\n') == std::string::npos) commands.push_back(example.text);
  }
  if (commands.empty()) throw std::runtime_error("bench memory: no commands in " + corpus.string());
  return commands;
}

int run_bench_memory(const std::vector<std::string>& args) {
  const Arguments arguments(args, {"--first", "--last", "--corpus", "--floor"}, {});
  if (arguments.positionals().size() > 1) throw UsageError{"give at most one world file"};
  const std::string world =
      arguments.positionals().empty() ? "worlds/cleanup.yaml" : arguments.positionals()[0];
  const long long first = arguments.integer("--first", 10000);
  const long long last = arguments.integer("--last", 300000);
  const double floor_percent = arguments.number("--floor", 10.0);
  if (first < 1 || last <= first) throw UsageError{"expected 1 <= --first < --last"};
  const std::vector<std::string> commands = commands_from(arguments.value("--corpus"));

  ::signal(SIGPIPE, SIG_IGN);  // a child that dies must not kill the bench
  RunProcess process(world);
  std::thread writer([&] {
    for (long long index = 0; index < last; ++index) {
      const std::string& command = commands[static_cast<std::size_t>(index) % commands.size()];
      if (std::fputs(command.c_str(), process.input()) < 0 ||
          std::fputc('\n', process.input()) == EOF)
        break;
    }
    process.close_input();
  });
  long first_kb = -1;
  long long answered = 0;
  while (answered < last && process.read_answer()) {
    ++answered;
    if (answered == first) first_kb = process.rss_kb();
  }
  const long last_kb = process.rss_kb();
  writer.join();
  if (answered < last) {
    std::cerr << "strata bench memory: `strata run " << world << "` answered " << answered << " of "
              << last << " commands\n";
    return 1;
  }
  const double growth = 100.0 * static_cast<double>(last_kb - first_kb) / first_kb;
  std::printf(
      "strata run --stdin resident memory: %.1f MB after %lld commands, %.1f MB after %lld\n",
      first_kb / 1024.0, first, last_kb / 1024.0, last);
  std::printf("growth %.1f %% (floor <= %.0f %%): %s\n", growth, floor_percent,
              growth <= floor_percent ? "ok" : "ABOVE THE FLOOR");
  return growth <= floor_percent ? 0 : 1;
}

const BenchRegistration bench_memory_registration(
    "memory", Command{"resident memory of `strata run` on 10k vs 300k stdin commands",
                      kBenchMemoryUsage, run_bench_memory});

}  // namespace
}  // namespace strata::cli
