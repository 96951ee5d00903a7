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
    int pipe_ends[2];
    if (::pipe(pipe_ends) != 0) throw std::runtime_error("bench bridge: pipe() failed");
    pid_ = ::fork();
    if (pid_ < 0) throw std::runtime_error("bench bridge: fork() failed");
    if (pid_ == 0) {
      ::dup2(pipe_ends[1], STDOUT_FILENO);
      ::close(pipe_ends[0]);
      ::close(pipe_ends[1]);
      const std::string domain_text = std::to_string(domain);
      ::execl("/proc/self/exe", "strata", "serve", world.c_str(), "--ground-only", "--quiet",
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

double percentile(std::vector<double> values, const double fraction) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const std::size_t index =
      std::min(values.size() - 1,
               static_cast<std::size_t>(fraction * static_cast<double>(values.size() - 1) + 0.5));
  return values[index];
}

dds::ClientOptions client_options(const int domain, const std::string& name) {
  dds::ClientOptions options;
  options.network.domain_id = domain;
  options.name = name;
  return options;
}

int run_bench_bridge(const std::vector<std::string>& args) {
  const Arguments arguments(
      args, {"--goal", "--text", "--latency", "--clients", "--commands", "--domain"}, {"--json"});
  if (arguments.positionals().size() != 1) throw UsageError{"expected one WORLD file"};
  if (arguments.has("--goal") && arguments.has("--text"))
    throw UsageError{"give --goal or --text, not both"};
  const std::string world = arguments.positionals()[0];
  const bool is_goal = !arguments.has("--text");
  const std::string text = is_goal ? arguments.value("--goal", "L2 blockInRegion block0 roomIsBlue")
                                   : arguments.value("--text");
  const long long latency_count = arguments.integer("--latency", 2000);
  const long long clients = arguments.integer("--clients", 10);
  const long long commands = arguments.integer("--commands", 1000);
  const long long domain = arguments.integer("--domain", 197);
  if (latency_count < 1 || clients < 1 || commands < 1) throw UsageError{"counts must be positive"};
  if (domain < 0 || domain > 232) throw UsageError{"--domain must be in 0..232"};

  const ServerProcess server(world, static_cast<int>(domain));
  const auto timeout = std::chrono::seconds(10);

  // Latency: one client, one command at a time.
  std::vector<double> latencies_ms;
  std::vector<double> ground_ms;  // the server's share: grounding + binding
  int latency_resends = 0;
  int latency_unanswered = 0;
  std::string first_answer;
  {
    dds::BridgeClient client(client_options(static_cast<int>(domain), "bench-latency"));
    if (!client.wait_for_server(std::chrono::seconds(10)))
      throw std::runtime_error("bench bridge: no server found");
    for (long long i = 0; i < latency_count + 50; ++i) {
      CommandRequest request{client.next_id(), text, is_goal, "", ""};
      const auto start = std::chrono::steady_clock::now();
      const dds::CallOutcome outcome = client.call(request, false, timeout);
      const double ms =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
              .count();
      if (first_answer.empty() && outcome.answered) {
        first_answer = to_string(outcome.result.status) + " " + outcome.result.grounded +
                       outcome.result.message;
      }
      if (i < 50) continue;  // warm-up
      latency_resends += outcome.resends;
      if (!outcome.answered) ++latency_unanswered;
      latencies_ms.push_back(ms);
      ground_ms.push_back(outcome.result.ground_ms);
    }
  }
  const auto [rss_before_kb, peak_before_kb] = server.memory_kb();

  // Load: concurrent clients, each with its own participant, closed loop.
  std::atomic<long long> answered{0};
  std::atomic<long long> unanswered{0};
  std::atomic<long long> wrong{0};
  std::atomic<long long> resends{0};
  std::vector<double> load_latencies_ms;
  std::mutex load_mutex;
  const auto load_start = std::chrono::steady_clock::now();
  {
    std::vector<std::thread> threads;
    for (long long c = 0; c < clients; ++c) {
      threads.emplace_back([&, c] {
        dds::BridgeClient client(
            client_options(static_cast<int>(domain), "bench-load" + std::to_string(c)));
        if (!client.wait_for_server(std::chrono::seconds(20))) {
          unanswered += commands;
          return;
        }
        std::vector<double> mine;
        for (long long i = 0; i < commands; ++i) {
          CommandRequest request{client.next_id(), text, is_goal, "", ""};
          const auto start = std::chrono::steady_clock::now();
          const dds::CallOutcome outcome = client.call(request, false, timeout);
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
        load_latencies_ms.insert(load_latencies_ms.end(), mine.begin(), mine.end());
      });
    }
    for (std::thread& thread : threads) thread.join();
  }
  const double load_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - load_start).count();
  const auto [rss_after_kb, peak_after_kb] = server.memory_kb();

  const double p50 = percentile(latencies_ms, 0.50);
  const double p90 = percentile(latencies_ms, 0.90);
  const double p99 = percentile(latencies_ms, 0.99);
  const double max_ms = percentile(latencies_ms, 1.0);
  const long long total = clients * commands;
  const bool latency_ok = p99 <= 2.0 && latency_unanswered == 0;
  const bool load_ok = answered == total && unanswered == 0 && wrong == 0;
  if (arguments.has("--json")) {
    nlohmann::json json;
    json["world"] = world;
    json["command"] = text;
    json["first_answer"] = first_answer;
    json["latency"] = {{"commands", latency_count},
                       {"p50_ms", p50},
                       {"p90_ms", p90},
                       {"p99_ms", p99},
                       {"max_ms", max_ms},
                       {"server_ground_p50_ms", percentile(ground_ms, 0.5)},
                       {"server_ground_p99_ms", percentile(ground_ms, 0.99)},
                       {"resends", latency_resends},
                       {"unanswered", latency_unanswered},
                       {"floor_p99_ms", 2.0},
                       {"ok", latency_ok}};
    json["load"] = {{"clients", clients},
                    {"commands_per_client", commands},
                    {"answered", answered.load()},
                    {"lost", unanswered.load()},
                    {"wrong_id", wrong.load()},
                    {"resends", resends.load()},
                    {"seconds", load_s},
                    {"commands_per_s", static_cast<double>(total) / load_s},
                    {"p99_ms", percentile(load_latencies_ms, 0.99)},
                    {"server_rss_kb_before", rss_before_kb},
                    {"server_rss_kb_after", rss_after_kb},
                    {"server_peak_rss_kb", peak_after_kb},
                    {"ok", load_ok}};
    std::cout << json.dump(2) << "\n";
  } else {
    std::printf("bridge benchmark: %s, command \"%s\" (%s)\n", world.c_str(), text.c_str(),
                is_goal ? "formal goal, bound" : "grounded + bound");
    std::printf("  first answer: %s\n", first_answer.c_str());
    std::printf("latency, %lld sequential commands (command -> result, loopback, two processes)\n",
                latency_count);
    std::printf("  p50 %.3f ms  p90 %.3f ms  p99 %.3f ms  max %.3f ms  resends %d  unanswered %d\n",
                p50, p90, p99, max_ms, latency_resends, latency_unanswered);
    std::printf("  of which grounding + binding in the server: p50 %.3f ms  p99 %.3f ms\n",
                percentile(ground_ms, 0.5), percentile(ground_ms, 0.99));
    std::printf("  floor p99 <= 2 ms: %s\n", latency_ok ? "met" : "NOT MET");
    std::printf("load, %lld clients x %lld commands in %.2f s (%.0f commands/s)\n", clients,
                commands, load_s, static_cast<double>(total) / load_s);
    std::printf("  answered %lld / %lld  lost %lld  wrong id %lld  resends %lld  p99 %.3f ms\n",
                answered.load(), total, unanswered.load(), wrong.load(), resends.load(),
                percentile(load_latencies_ms, 0.99));
    std::printf("  server memory: RSS %ld kB before, %ld kB after, peak %ld kB\n", rss_before_kb,
                rss_after_kb, peak_after_kb);
    std::printf("  floor every command answered, none lost: %s\n", load_ok ? "met" : "NOT MET");
  }
  return latency_ok && load_ok ? 0 : 1;
}

const BenchRegistration registration("bridge",
                                     Command{"DDS command -> result latency and 10-client load",
                                             kUsage, run_bench_bridge});

}  // namespace
}  // namespace strata::cli
#endif
