// The fault and load suite (ctest label `faults`): servers killed mid-command and restarted,
// clients killed, ten clients at once, a client that never reads. Each checks that nothing is
// lost or run twice and that every client gets an answer or a clear error within a bound.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <fstream>
#include <set>
#include <sstream>
#include <thread>

#include "child_process.hpp"
#include "strata_dds/bridge_client.hpp"
#include "strata_dds/messages.hpp"

namespace strata::dds::test {
namespace {

using namespace std::chrono_literals;

constexpr const char* kReachGoal = "L2 blockInRegion block0 roomIsGreen";
constexpr const char* kTrivialGoal = "L2 agentInRegion agent0 roomIsBlue";

/// Commands per client in the load test; fewer under the sanitizers (about 10x slower).
#if STRATA_FAULTS_SANITIZED
constexpr int kCommandsPerClient = 100;
#else
constexpr int kCommandsPerClient = 1000;
#endif
constexpr int kLoadClients = 10;

/// Resident set size of a process in kB (from /proc/<pid>/status), 0 if unknown.
long resident_kb(const pid_t pid) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
  }
  return 0;
}

class FaultTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (strata_cli().empty()) GTEST_SKIP() << "STRATA_CLI is not set (run through ctest)";
  }

  std::unique_ptr<ChildProcess> serve(const std::string& world, const int domain,
                                      std::vector<std::string> extra = {}) {
    std::vector<std::string> argv{strata_cli(), "serve", test_world(world), "--domain",
                                  std::to_string(domain)};
    argv.insert(argv.end(), extra.begin(), extra.end());
    auto server = std::make_unique<ChildProcess>(argv);
    EXPECT_TRUE(server->wait_for_stdout("ready", 60s)) << server->stderr_text();
    return server;
  }

  std::unique_ptr<BridgeClient> client(const int domain, const std::string& name = "faults") {
    ClientOptions options;
    options.network.domain_id = domain;
    options.name = name;
    auto made = std::make_unique<BridgeClient>(options);
    EXPECT_TRUE(made->wait_for_server(20s)) << "no server on domain " << domain;
    return made;
  }
};

// Issue 11 item 11: `strata send --wait` said nothing for 300 s after the server was killed,
// and a restarted server ran the resent command again.
TEST_F(FaultTest, Item11AKilledServerIsNoticedAndARestartDoesNotRunTheCommandAgain) {
  auto server = serve("bridge_slow.yaml", 161);  // its planner runs until preempted
  ChildProcess waiting(
      {strata_cli(), "send", kReachGoal, "--goal", "--wait", "--id", "kill9-1", "--domain", "161"});
  ASSERT_TRUE(waiting.wait_for_stdout("planning", 30s))
      << waiting.stdout_text() << waiting.stderr_text();
  server->kill_now();
  const auto killed_at = std::chrono::steady_clock::now();
  const std::optional<int> status = waiting.wait_for_exit(15s);
  ASSERT_TRUE(status.has_value()) << "strata send did not notice the server was gone";
  EXPECT_LT(std::chrono::steady_clock::now() - killed_at, 10s);
  EXPECT_EQ(*status, 3);
  EXPECT_NE(waiting.stderr_text().find("lost the server"), std::string::npos)
      << waiting.stderr_text();

  // The restarted server remembers what the killed one accepted: at most once.
  server = serve("bridge_slow.yaml", 161);
  auto bridge = client(161);
  const CallOutcome again =
      bridge->call(CommandRequest{"kill9-1", kReachGoal, true, "", ""}, false, 10s);
  ASSERT_TRUE(again.answered) << again.problem;
  EXPECT_EQ(again.result.status, CommandStatus::kRejected);
  EXPECT_NE(again.result.message.find("already accepted by an earlier run"), std::string::npos)
      << again.result.message;
  // Asking again means a new id: that one runs.
  const CallOutcome fresh =
      bridge->call(CommandRequest{bridge->next_id(), kTrivialGoal, true, "", ""}, true, 30s);
  ASSERT_TRUE(fresh.answered) << fresh.problem;
  EXPECT_EQ(fresh.result.status, CommandStatus::kSucceeded) << fresh.result.message;
  EXPECT_EQ(server->terminate(20s).value_or(-1), 0);
  EXPECT_NE(server->stderr_text().find("2 received, 1 grounded, 1 rejected"), std::string::npos)
      << server->stderr_text();
}

// A client killed while its command runs: the command still ends, the others are answered.
TEST_F(FaultTest, AKilledClientLosesNothingForTheOthers) {
  auto server = serve("bridge_goals.yaml", 162);
  ChildProcess doomed({strata_cli(), "send", kReachGoal, "--goal", "--wait", "--domain", "162"});
  // "received" is shown even when the client's status reader missed it (the grounding result
  // lists it). A loaded machine may finish the command before the kill: either way the command
  // was taken, and what follows must still lose nothing.
  ASSERT_TRUE(doomed.wait_for_stdout("received", 30s))
      << doomed.stdout_text() << doomed.stderr_text();
  doomed.kill_now();
  auto bridge = client(162);
  for (int i = 0; i < 20; ++i) {
    const CallOutcome outcome =
        bridge->call(CommandRequest{bridge->next_id(), kReachGoal, true, "", ""}, true, 30s);
    ASSERT_TRUE(outcome.answered) << i << ": " << outcome.problem;
    EXPECT_EQ(outcome.result.status, CommandStatus::kSucceeded) << outcome.result.message;
  }
  EXPECT_EQ(server->terminate(20s).value_or(-1), 0);
  EXPECT_NE(server->stderr_text().find("21 received, 21 grounded, 0 rejected"), std::string::npos)
      << server->stderr_text();
}

// A participant that reads the result and status topics but never takes a sample: the
// server must not stall for everybody else.
TEST_F(FaultTest, AClientThatNeverReadsDoesNotStallTheOthers) {
  auto server = serve("bridge_goals.yaml", 163);
  // Its own process, as a real client would be: a reader with a full keep-all history stalls
  // the receive thread of the process it lives in.
  const pid_t deaf = ::fork();
  ASSERT_GE(deaf, 0);
  if (deaf == 0) {
    ::alarm(300);  // never outlive the test
    NetworkOptions network;
    network.domain_id = 163;
    Participant participant(network);
    const TopicNames names = topic_names("");
    const auto bounded = reliable_keep_all_qos(4);
    dds_create_reader(participant.handle(),
                      participant.topic(strata_msgs_msg_dds__CommandResult__desc, names.result),
                      bounded->get(), nullptr);
    dds_create_reader(participant.handle(),
                      participant.topic(strata_msgs_msg_dds__CommandStatus__desc, names.status),
                      bounded->get(), nullptr);
    for (;;) ::pause();
  }
  std::this_thread::sleep_for(2s);  // discovered by the server
  auto bridge = client(163);
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < 100; ++i) {
    const CallOutcome outcome =
        bridge->call(CommandRequest{bridge->next_id(), kReachGoal, true, "", ""}, true, 30s);
    ASSERT_TRUE(outcome.answered) << i << ": " << outcome.problem;
    EXPECT_EQ(outcome.result.status, CommandStatus::kSucceeded) << outcome.result.message;
  }
  EXPECT_LT(std::chrono::steady_clock::now() - start, 60s);
  ::kill(deaf, SIGKILL);
  ::waitpid(deaf, nullptr, 0);
  EXPECT_EQ(server->terminate(20s).value_or(-1), 0);
  EXPECT_NE(server->stderr_text().find("100 received, 100 grounded"), std::string::npos)
      << server->stderr_text();
}

// Ten clients, kCommandsPerClient goals each, over loopback: every command answered (final
// status) exactly once by one execution, and the server's memory flat (<= 10 % growth after
// the first tenth).
TEST_F(FaultTest, TenClientsTimesAThousandCommandsAreEachAnsweredOnce) {
  // Few remembered ids, so the server's bounded answer caches are full before the first
  // measurement: what grows after that would be a leak.
  auto server =
      serve("bridge_goals.yaml", 164, {"--queue-depth", "16", "--set", "remembered_ids=64"});
  std::vector<std::unique_ptr<BridgeClient>> clients;
  for (int c = 0; c < kLoadClients; ++c) clients.push_back(client(164, "load" + std::to_string(c)));
  std::atomic<int> done{0};
  std::atomic<long> warm_rss_kb{0};
  std::vector<std::string> problems(kLoadClients);
  std::vector<int> answered(kLoadClients, 0);
  std::vector<std::thread> threads;
  for (int c = 0; c < kLoadClients; ++c) {
    threads.emplace_back([&, c] {
      BridgeClient& bridge = *clients[c];
      std::set<std::string> finals;
      for (int i = 0; i < kCommandsPerClient; ++i) {
        const std::string id = bridge.next_id();
        int final_answers = 0;
        const CallOutcome outcome = bridge.call(
            CommandRequest{id, kReachGoal, true, "", ""}, true, 60s, [&](const ClientEvent& event) {
              if (event.kind == ClientEvent::Kind::kResult && is_terminal(event.result.status))
                ++final_answers;
            });
        if (!outcome.answered || outcome.result.status != CommandStatus::kSucceeded) {
          problems[c] = id + ": " + (outcome.answered ? outcome.result.message : outcome.problem);
          return;
        }
        // A resend may be answered again (the same answer, from memory); without one, once.
        if (outcome.resends == 0 && final_answers != 1) {
          problems[c] = id + ": " + std::to_string(final_answers) + " final answers";
          return;
        }
        finals.insert(id);
        if (done.fetch_add(1) + 1 == kLoadClients * kCommandsPerClient / 10) {
          warm_rss_kb = resident_kb(server->pid());
        }
      }
      answered[c] = static_cast<int>(finals.size());
    });
  }
  for (std::thread& thread : threads) thread.join();
  const long end_rss_kb = resident_kb(server->pid());
  for (int c = 0; c < kLoadClients; ++c) {
    EXPECT_EQ(problems[c], "") << "client " << c;
    EXPECT_EQ(answered[c], kCommandsPerClient) << "client " << c;
  }
  ASSERT_GT(warm_rss_kb.load(), 0);
#if !STRATA_FAULTS_SANITIZED
  // Not under ASan: its quarantine holds freed memory (up to 256 MB) on purpose, so the resident
  // set grows there without a leak; LeakSanitizer checks the server's exit instead.
  EXPECT_LE(static_cast<double>(end_rss_kb), 1.10 * static_cast<double>(warm_rss_kb.load()))
      << "server RSS " << warm_rss_kb.load() << " kB after a tenth, " << end_rss_kb
      << " kB at the end";
#endif
  std::cerr << "load: " << kLoadClients * kCommandsPerClient << " commands, server RSS "
            << warm_rss_kb.load() << " kB after a tenth, " << end_rss_kb << " kB at the end\n";
  // Every command executed exactly once: the server counted each as received and succeeded.
  const std::string total = std::to_string(kLoadClients * kCommandsPerClient);
  EXPECT_EQ(server->terminate(30s).value_or(-1), 0);
  const std::string log = server->stderr_text();
  EXPECT_NE(log.find(total + " received, " + total + " grounded, 0 rejected (0 queue full), " +
                     total + " succeeded"),
            std::string::npos)
      << log.substr(log.size() > 2000 ? log.size() - 2000 : 0);
}

}  // namespace
}  // namespace strata::dds::test
