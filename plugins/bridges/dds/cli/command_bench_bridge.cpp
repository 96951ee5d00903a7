// `strata bench bridge`: command -> result latency over DDS on loopback (grounding + binding,
// no execution) and a load run of concurrent clients, against a real `strata serve` process.
#include "cli_command.hpp"

#if STRATA_HAVE_DDS
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <thread>

#include "strata/evaluation/statistics.hpp"
#include "strata_dds/bridge_client.hpp"
#include "strata_dds/messages.hpp"

namespace strata::cli {
namespace {

constexpr const char* kUsage =
    "usage: strata bench bridge WORLD [options]\n"
    "  Starts `strata serve WORLD --ground-only` on loopback, then measures command -> result\n"
    "  round trips (grounding + binding; nothing is executed) and a load run of concurrent\n"
    "  clients. Floors: p99 <= 2 ms; every command of the load run answered, none lost.\n"
    "\n"
    "  --goal GOAL          send this formal goal (default \"L2 blockInRegion block0 "
    "roomIsBlue\")\n"
    "  --text TEXT          send natural language instead (the world needs a grounder)\n"
    "  --latency N          sequential commands for the latency figures (default 2000)\n"
    "  --clients N          concurrent clients of the load run (default 10)\n"
    "  --commands N         commands per client in the load run (default 1000)\n"
    "  --domain N           DDS domain id (default 197)\n"
    "  --json               print the figures as one JSON object\n"
    "  exit status: 0 when the floors are met, 1 when not";

/// The served process; killed and reaped when this goes away.
class ServerProcess {
 public:
  ServerProcess(const std::string& world, const int domain) {
    const std::string strata = strata_program().string();
    int pipe_ends[2];
    if (::pipe(pipe_ends) != 0) throw std::runtime_error("bench bridge: pipe() failed");
    pid_ = ::fork();
    if (pid_ < 0) throw std::runtime_error("bench bridge: fork() failed");
    if (pid_ == 0) {
      ::dup2(pipe_ends[1], STDOUT_FILENO);
      ::close(pipe_ends[0]);
      ::close(pipe_ends[1]);
      const std::string domain_text = std::to_string(domain);
      ::execlp(strata.c_str(), "strata", "serve", world.c_str(), "--ground-only", "--quiet",
               "--domain", domain_text.c_str(), static_cast<char*>(nullptr));
      std::perror("bench bridge: exec strata serve");
      ::_exit(127);
    }
    ::close(pipe_ends[1]);
    std::string seen;
    char buffer[256];
    for (;;) {
      const ssize_t got = ::read(pipe_ends[0], buffer, sizeof buffer);
      if (got <= 0) break;
      seen.append(buffer, static_cast<std::size_t>(got));
      if (seen.find("ready") != std::string::npos) break;
    }
    ::close(pipe_ends[0]);
    if (seen.find("ready") == std::string::npos) {
      throw std::runtime_error("bench bridge: `strata serve " + world +
                               "` did not start (see its errors above)");
    }
  }
  ~ServerProcess() {
    ::kill(pid_, SIGTERM);
    int status = 0;
    ::waitpid(pid_, &status, 0);
  }
  /// Resident and peak resident memory (kB) from /proc.
  std::pair<long, long> memory_kb() const {
    std::ifstream status("/proc/" + std::to_string(pid_) + "/status");
    long rss = -1;
    long peak = -1;
    for (std::string line; std::getline(status, line);) {
      if (line.rfind("VmRSS:", 0) == 0) rss = std::stol(line.substr(6));
      if (line.rfind("VmHWM:", 0) == 0) peak = std::stol(line.substr(6));
    }
    return {rss, peak};
  }

 private:
  pid_t pid_ = -1;
};

// A percentile of the shared convention (statistics.hpp), 0 for an empty sample (no answers).
double percentile_or_zero(const std::vector<double>& values, const double q) {
  return values.empty() ? 0.0 : percentile(values, q);
}

dds::ClientOptions client_options(const int domain, const std::string& name) {
  dds::ClientOptions options;
  options.network.domain_id = domain;
  options.name = name;
  return options;
}

struct BridgeBenchOptions {
  std::string world;
  bool is_goal = true;
  std::string text;
  long long latency_count = 2000;
  long long clients = 10;
  long long commands = 1000;
  int domain = 197;
  bool json_output = false;
};

BridgeBenchOptions parse_options(const std::vector<std::string>& args) {
  const Arguments arguments(
      args, {"--goal", "--text", "--latency", "--clients", "--commands", "--domain"}, {"--json"});
  if (arguments.positionals().size() != 1) throw UsageError{"expected one WORLD file"};
  if (arguments.has("--goal") && arguments.has("--text"))
    throw UsageError{"give --goal or --text, not both"};
  BridgeBenchOptions options;
  options.world = arguments.positionals()[0];
  options.is_goal = !arguments.has("--text");
  options.text = options.is_goal ? arguments.value("--goal", "L2 blockInRegion block0 roomIsBlue")
                                 : arguments.value("--text");
  options.latency_count = arguments.integer("--latency", 2000);
  options.clients = arguments.integer("--clients", 10);
  options.commands = arguments.integer("--commands", 1000);
  const long long domain = arguments.integer("--domain", 197);
  if (options.latency_count < 1 || options.clients < 1 || options.commands < 1)
    throw UsageError{"counts must be positive"};
  if (domain < 0 || domain > 232) throw UsageError{"--domain must be in 0..232"};
  options.domain = static_cast<int>(domain);
  options.json_output = arguments.has("--json");
  return options;
}

constexpr auto kCallTimeout = std::chrono::seconds(10);

struct LatencyRun {
  std::vector<double> latencies_ms;
  std::vector<double> ground_ms;  // the server's share: grounding + binding
  int resends = 0;
  int unanswered = 0;
  std::string first_answer;
};

// One client, one command at a time (50 warm-up commands first).
LatencyRun measure_latency(const BridgeBenchOptions& options) {
  LatencyRun run;
  dds::BridgeClient client(client_options(options.domain, "bench-latency"));
  if (!client.wait_for_server(std::chrono::seconds(10)))
    throw std::runtime_error("bench bridge: no server found");
  for (long long i = 0; i < options.latency_count + 50; ++i) {
    CommandRequest request{client.next_id(), options.text, options.is_goal, "", ""};
    const auto start = std::chrono::steady_clock::now();
    const dds::CallOutcome outcome = client.call(request, false, kCallTimeout);
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    if (run.first_answer.empty() && outcome.answered) {
      run.first_answer =
          to_string(outcome.result.status) + " " + outcome.result.grounded + outcome.result.message;
    }
    if (i < 50) continue;  // warm-up
    run.resends += outcome.resends;
    if (!outcome.answered) ++run.unanswered;
    run.latencies_ms.push_back(ms);
    run.ground_ms.push_back(outcome.result.ground_ms);
  }
  return run;
}

struct LoadRun {
  long long answered = 0;
  long long unanswered = 0;
  long long wrong = 0;
  long long resends = 0;
  std::vector<double> latencies_ms;
  double seconds = 0.0;
};

// Concurrent clients, each with its own participant, closed loop.
LoadRun measure_load(const BridgeBenchOptions& options) {
  std::atomic<long long> answered{0};
  std::atomic<long long> unanswered{0};
  std::atomic<long long> wrong{0};
  std::atomic<long long> resends{0};
  LoadRun run;
  std::mutex load_mutex;
  const auto load_start = std::chrono::steady_clock::now();
  {
    std::vector<std::thread> threads;
    for (long long c = 0; c < options.clients; ++c) {
      threads.emplace_back([&, c] {
        dds::BridgeClient client(client_options(options.domain, "bench-load" + std::to_string(c)));
        if (!client.wait_for_server(std::chrono::seconds(20))) {
          unanswered += options.commands;
          return;
        }
        std::vector<double> mine;
        for (long long i = 0; i < options.commands; ++i) {
          CommandRequest request{client.next_id(), options.text, options.is_goal, "", ""};
          const auto start = std::chrono::steady_clock::now();
          const dds::CallOutcome outcome = client.call(request, false, kCallTimeout);
          mine.push_back(
              std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                  .count());
          resends += outcome.resends;
          if (!outcome.answered) {
            ++unanswered;
          } else if (outcome.result.id != request.id) {
            ++wrong;
          } else {
            ++answered;
          }
        }
        const std::lock_guard<std::mutex> lock(load_mutex);
        run.latencies_ms.insert(run.latencies_ms.end(), mine.begin(), mine.end());
      });
    }
    for (std::thread& thread : threads) thread.join();
  }
  run.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - load_start).count();
  run.answered = answered;
  run.unanswered = unanswered;
  run.wrong = wrong;
  run.resends = resends;
  return run;
}

// The figures of both runs and the server's memory, with the floors' verdicts.
struct BridgeSummary {
  double p50 = 0.0, p90 = 0.0, p99 = 0.0, max_ms = 0.0;
  double ground_p50 = 0.0, ground_p99 = 0.0;
  double load_p99 = 0.0;
  long long total = 0;
  bool latency_ok = false;
  bool load_ok = false;
  long rss_before_kb = 0, rss_after_kb = 0, peak_after_kb = 0;
};

BridgeSummary summarise(const BridgeBenchOptions& options, const LatencyRun& latency,
                        const LoadRun& load) {
  BridgeSummary summary;
  summary.p50 = percentile_or_zero(latency.latencies_ms, 50);
  summary.p90 = percentile_or_zero(latency.latencies_ms, 90);
  summary.p99 = percentile_or_zero(latency.latencies_ms, 99);
  summary.max_ms = percentile_or_zero(latency.latencies_ms, 100);
  summary.ground_p50 = percentile_or_zero(latency.ground_ms, 50);
  summary.ground_p99 = percentile_or_zero(latency.ground_ms, 99);
  summary.load_p99 = percentile_or_zero(load.latencies_ms, 99);
  summary.total = options.clients * options.commands;
  summary.latency_ok = summary.p99 <= 2.0 && latency.unanswered == 0;
  summary.load_ok = load.answered == summary.total && load.unanswered == 0 && load.wrong == 0;
  return summary;
}

nlohmann::json bridge_json(const BridgeBenchOptions& options, const LatencyRun& latency,
                           const LoadRun& load, const BridgeSummary& summary) {
  nlohmann::json json;
  json["world"] = options.world;
  json["command"] = options.text;
  json["first_answer"] = latency.first_answer;
  json["latency"] = {{"commands", options.latency_count},
                     {"p50_ms", summary.p50},
                     {"p90_ms", summary.p90},
                     {"p99_ms", summary.p99},
                     {"max_ms", summary.max_ms},
                     {"server_ground_p50_ms", summary.ground_p50},
                     {"server_ground_p99_ms", summary.ground_p99},
                     {"resends", latency.resends},
                     {"unanswered", latency.unanswered},
                     {"floor_p99_ms", 2.0},
                     {"ok", summary.latency_ok}};
  json["load"] = {{"clients", options.clients},
                  {"commands_per_client", options.commands},
                  {"answered", load.answered},
                  {"lost", load.unanswered},
                  {"wrong_id", load.wrong},
                  {"resends", load.resends},
                  {"seconds", load.seconds},
                  {"commands_per_s", static_cast<double>(summary.total) / load.seconds},
                  {"p99_ms", summary.load_p99},
                  {"server_rss_kb_before", summary.rss_before_kb},
                  {"server_rss_kb_after", summary.rss_after_kb},
                  {"server_peak_rss_kb", summary.peak_after_kb},
                  {"ok", summary.load_ok}};
  return json;
}

void print_report(const BridgeBenchOptions& options, const LatencyRun& latency, const LoadRun& load,
                  const BridgeSummary& summary) {
  std::printf("bridge benchmark: %s, command \"%s\" (%s)\n", options.world.c_str(),
              options.text.c_str(), options.is_goal ? "formal goal, bound" : "grounded + bound");
  std::printf("  first answer: %s\n", latency.first_answer.c_str());
  std::printf("latency, %lld sequential commands (command -> result, loopback, two processes)\n",
              options.latency_count);
  std::printf("  p50 %.3f ms  p90 %.3f ms  p99 %.3f ms  max %.3f ms  resends %d  unanswered %d\n",
              summary.p50, summary.p90, summary.p99, summary.max_ms, latency.resends,
              latency.unanswered);
  std::printf("  of which grounding + binding in the server: p50 %.3f ms  p99 %.3f ms\n",
              summary.ground_p50, summary.ground_p99);
  std::printf("  floor p99 <= 2 ms: %s\n", summary.latency_ok ? "met" : "NOT MET");
  std::printf("load, %lld clients x %lld commands in %.2f s (%.0f commands/s)\n", options.clients,
              options.commands, load.seconds, static_cast<double>(summary.total) / load.seconds);
  std::printf("  answered %lld / %lld  lost %lld  wrong id %lld  resends %lld  p99 %.3f ms\n",
              load.answered, summary.total, load.unanswered, load.wrong, load.resends,
              summary.load_p99);
  std::printf("  server memory: RSS %ld kB before, %ld kB after, peak %ld kB\n",
              summary.rss_before_kb, summary.rss_after_kb, summary.peak_after_kb);
  std::printf("  floor every command answered, none lost: %s\n",
              summary.load_ok ? "met" : "NOT MET");
}

int run_bench_bridge(const std::vector<std::string>& args) {
  const BridgeBenchOptions options = parse_options(args);
  const ServerProcess server(options.world, options.domain);
  const LatencyRun latency = measure_latency(options);
  const auto [rss_before_kb, peak_before_kb] = server.memory_kb();
  const LoadRun load = measure_load(options);
  const auto [rss_after_kb, peak_after_kb] = server.memory_kb();
  BridgeSummary summary = summarise(options, latency, load);
  summary.rss_before_kb = rss_before_kb;
  summary.rss_after_kb = rss_after_kb;
  summary.peak_after_kb = peak_after_kb;
  if (options.json_output) {
    std::cout << bridge_json(options, latency, load, summary).dump(2) << "\n";
  } else {
    print_report(options, latency, load, summary);
  }
  return summary.latency_ok && summary.load_ok ? 0 : 1;
}

// An external command (`strata-bench-bridge`), so `strata bench bridge` runs it.
const Registration registration("bench-bridge",
                                Command{"DDS command -> result latency and 10-client load", kUsage,
                                        run_bench_bridge});

}  // namespace
}  // namespace strata::cli
#endif
