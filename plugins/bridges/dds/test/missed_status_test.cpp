// The DDS first-status race: DDS matches each writer with each reader on its own, so the
// server's status writer may learn of a client's new status reader only after that client's
// request arrived, and the command's first statuses ("received", "grounded", "planning") are
// then sent before the match and lost for it (volatile). Clients must still show every status
// once and in order: each result lists its command's statuses. These tests make a client miss
// statuses for certain (its participant did not exist when they were sent) and check that it
// is told them, and run many fresh clients, each at the moment the race can happen.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <mutex>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "child_process.hpp"
#include "served_world_test.hpp"
#include "strata_dds/bridge_client.hpp"
#include "strata_dds/messages.hpp"

namespace strata::dds::test {
namespace {

using namespace std::chrono_literals;

constexpr const char* kReachGoal = "L2 blockInRegion block0 roomIsGreen";

/// "received:0" for a status (name and sequence number), "result:grounded" for a result.
std::string label(const ClientEvent& event) {
  return event.kind == ClientEvent::Kind::kResult
             ? "result:" + status_name(event.result.status)
             : status_name(event.status) + ":" + std::to_string(event.sequence);
}

/// The same labels from `strata send --json` output, line by line.
std::vector<std::string> labels_of_json_lines(const std::string& out) {
  std::vector<std::string> labels;
  std::istringstream lines(out);
  std::string line;
  while (std::getline(lines, line)) {
    const nlohmann::json event = nlohmann::json::parse(line);
    const std::string status = event.at("status");
    labels.push_back(event.at("type") == "result"
                         ? "result:" + status
                         : status + ":" + std::to_string(event.at("sequence").get<int>()));
  }
  return labels;
}

std::string joined(const std::vector<std::string>& labels) {
  std::string text;
  for (const std::string& item : labels) text += (text.empty() ? "" : " ") + item;
  return text;
}

using MissedStatusTest = ServedWorldTest;

TEST_F(MissedStatusTest, AClientThatHeardNoneOfACommandsStatusesIsToldEveryOneInOrder) {
  serve("bridge_goals.yaml", 165);
  auto first = client(165);
  const CommandRequest request{first->next_id(), kReachGoal, true, "", ""};
  std::vector<std::string> heard;
  const CallOutcome outcome = first->call(
      request, true, 30s, [&](const ClientEvent& event) { heard.push_back(label(event)); });
  ASSERT_TRUE(outcome.answered) << outcome.problem;
  ASSERT_EQ(outcome.result.status, CommandStatus::kSucceeded) << outcome.result.message;
  // Every status once, numbered from 0, each result after its own status.
  std::vector<std::string> statuses;
  for (const std::string& item : heard) {
    if (item.rfind("result:", 0) != 0) statuses.push_back(item);
  }
  ASSERT_EQ(heard.size(), statuses.size() + 2) << joined(heard);  // two results
  ASSERT_GE(statuses.size(), 4u) << joined(heard);
  EXPECT_EQ(statuses[0], "received:0") << joined(heard);
  EXPECT_EQ(statuses[1], "grounded:1") << joined(heard);
  EXPECT_EQ(statuses[2], "planning:2") << joined(heard);
  for (std::size_t i = 0; i < statuses.size(); ++i) {
    EXPECT_EQ(statuses[i].substr(statuses[i].find(':') + 1), std::to_string(i)) << joined(heard);
  }
  EXPECT_EQ(statuses.back().rfind("succeeded:", 0), 0u) << joined(heard);
  const auto at = [&](const std::string& item) {
    return std::find(heard.begin(), heard.end(), item) - heard.begin();
  };
  EXPECT_GT(at("result:grounded"), at("grounded:1")) << joined(heard);
  EXPECT_EQ(heard.back(), "result:succeeded") << joined(heard);

  // Another program asks about the same command. Its participant did not exist while the
  // statuses were sent, so DDS cannot have brought it any; the server repeats its last status
  // and result, and the result lists the rest.
  ChildProcess send({strata_cli(), "send", kReachGoal, "--goal", "--wait", "--json", "--id",
                     request.id, "--domain", "165"});
  ASSERT_EQ(send.wait_for_exit(60s).value_or(-1), 0) << send.stdout_text() << send.stderr_text();
  std::vector<std::string> expected = statuses;
  expected.push_back("result:succeeded");  // only the last result is repeated
  EXPECT_EQ(joined(labels_of_json_lines(send.stdout_text())), joined(expected))
      << send.stdout_text();
}

TEST_F(MissedStatusTest, AWatchStartedAfterACommandShowsEachOfItsStatusesOnceFromItsResult) {
  serve("bridge_goals.yaml", 169);
  auto first = client(169);
  const CommandRequest request{first->next_id(), kReachGoal, true, "", ""};
  std::vector<std::string> statuses;
  const CallOutcome outcome = first->call(request, true, 30s, [&](const ClientEvent& event) {
    if (event.kind == ClientEvent::Kind::kStatus) statuses.push_back(label(event));
  });
  ASSERT_TRUE(outcome.answered) << outcome.problem;
  ChildProcess watch({strata_cli(), "watch", "--json", "--no-pose", "--robot", "/", "--domain",
                      "169", "--timeout", "120"});
  ASSERT_TRUE(watch.wait_for_stderr("found a Strata server", 30s)) << watch.stderr_text();
  // Ask about the finished command until the watch has seen an answer (its readers may match
  // the server's writers a moment after it found the server); each time the server repeats its
  // last status and result, and nothing runs again.
  for (int attempt = 0; attempt < 10 && !watch.wait_for_stdout("\"type\":\"result\"", 1s);
       ++attempt) {
    ChildProcess send({strata_cli(), "send", kReachGoal, "--goal", "--wait", "--id", request.id,
                       "--domain", "169"});
    ASSERT_EQ(send.wait_for_exit(60s).value_or(-1), 0) << send.stdout_text() << send.stderr_text();
  }
  ASSERT_TRUE(watch.wait_for_stdout("\"type\":\"result\"", 1s)) << watch.stdout_text();
  watch.terminate(10s);
  // Each status once (a watch shows them as heard: the repeated last status may come before
  // the result that lists the others), then the result, once.
  std::vector<std::string> seen = labels_of_json_lines(watch.stdout_text());
  ASSERT_FALSE(seen.empty());
  EXPECT_EQ(seen.back(), "result:succeeded") << watch.stdout_text();
  seen.pop_back();
  std::sort(seen.begin(), seen.end());
  std::sort(statuses.begin(), statuses.end());
  EXPECT_EQ(joined(seen), joined(statuses)) << watch.stdout_text();
  ASSERT_EQ(server_->terminate(20s).value_or(-1), 0);
  EXPECT_NE(server_->stderr_text().find("stopping: 1 received, 1 grounded"), std::string::npos)
      << server_->stderr_text();
}

TEST_F(MissedStatusTest, AClientJoiningARunningCommandIsToldItsFirstStatusesBeforeItsResult) {
  serve("bridge_slow.yaml", 166);  // plans for minutes: the command is still running below
  auto first = client(166);
  const CommandRequest slow{first->next_id(), kReachGoal, true, "", ""};
  ASSERT_TRUE(first->call(slow, false, 30s).answered);
  ChildProcess send(
      {strata_cli(), "send", kReachGoal, "--goal", "--json", "--id", slow.id, "--domain", "166"});
  ASSERT_EQ(send.wait_for_exit(60s).value_or(-1), 0) << send.stdout_text() << send.stderr_text();
  const std::string trail = joined(labels_of_json_lines(send.stdout_text()));
  // "planning" too when the worker had started on it by then.
  EXPECT_TRUE(trail == "received:0 grounded:1 result:grounded" ||
              trail == "received:0 grounded:1 planning:2 result:grounded")
      << send.stdout_text();
  EXPECT_TRUE(first->call({first->next_id(), "cancel", false, "", ""}, false, 30s).answered);
}

TEST_F(MissedStatusTest, FreshClientsSeeEveryStatusOfTheirFirstCommand) {
  // A client's first request, sent the moment its readers see the server: where the race is.
  serve("bridge_goals.yaml", 167, {"--ground-only"});
  constexpr int kThreads = 10;
  constexpr int kClientsPerThread = 5;
  std::atomic<int> complete{0};
  std::mutex mutex;
  std::vector<std::string> problems;
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&] {
      for (int c = 0; c < kClientsPerThread; ++c) {
        ClientOptions options;
        options.network.domain_id = 167;
        BridgeClient fresh(options);
        std::vector<std::string> heard;
        const bool found = fresh.wait_for_server(20s);
        const CallOutcome outcome =
            found ? fresh.call({fresh.next_id(), kReachGoal, true, "", ""}, false, 20s,
                               [&](const ClientEvent& event) { heard.push_back(label(event)); })
                  : CallOutcome{};
        const std::string trail = joined(heard);
        if (outcome.answered && trail == "received:0 grounded:1 result:grounded") {
          ++complete;
        } else {
          const std::lock_guard<std::mutex> lock(mutex);
          problems.push_back(found ? trail + " (" + outcome.problem + ")" : "no server");
        }
      }
    });
  }
  for (std::thread& thread : threads) thread.join();
  EXPECT_EQ(complete.load(), kThreads * kClientsPerThread) << joined(problems);
  EXPECT_TRUE(server_->running());
}

}  // namespace
}  // namespace strata::dds::test
