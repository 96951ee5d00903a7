// The bridge between real processes on loopback: `strata serve` in one, clients in others
// (the `strata send` program, or this test through the client library).
#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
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
/// Already true at the start of bridge_slow.yaml (the agent starts in the blue room).
constexpr const char* kTrivialGoal = "L2 agentInRegion agent0 roomIsBlue";

class BridgeProcessTest : public ServedWorldTest {
 protected:
  CallOutcome call(BridgeClient& bridge, const std::string& text, const bool is_goal,
                   const bool until_final, const std::chrono::milliseconds timeout = 20s) {
    CommandRequest request{bridge.next_id(), text, is_goal, "", ""};
    return bridge.call(request, until_final, timeout);
  }
};

TEST_F(BridgeProcessTest, StrataSendRunsAGoalToSuccessAndReportsEveryStatus) {
  serve("bridge_goals.yaml", 141);
  ChildProcess send(
      {strata_cli(), "send", kReachGoal, "--goal", "--wait", "--json", "--domain", "141"});
  const std::optional<int> exit_status = send.wait_for_exit(60s);
  ASSERT_TRUE(exit_status.has_value()) << "strata send did not finish";
  EXPECT_EQ(*exit_status, 0) << send.stdout_text() << send.stderr_text();
  const std::string out = send.stdout_text();
  for (const char* status : {"\"received\"", "\"grounded\"", "\"planning\"", "\"succeeded\""}) {
    EXPECT_NE(out.find(status), std::string::npos) << "no " << status << " in\n" << out;
  }
  EXPECT_LT(out.find("\"received\""), out.find("\"grounded\""));
  EXPECT_LT(out.find("\"grounded\""), out.find("\"succeeded\""));
  EXPECT_NE(out.find("\"grounded\":\"L2 blockInRegion block0 room1\""), std::string::npos) << out;
  // The result carries the command's goals, each with its own outcome (here a list of one).
  EXPECT_NE(out.find("\"goals\":[{"), std::string::npos) << out;
  EXPECT_NE(out.find("\"reached\":true"), std::string::npos) << out;
  EXPECT_TRUE(server_->running());
}

TEST_F(BridgeProcessTest, StrataSendExitStatusSaysRejectedAndNoServer) {
  serve("bridge_goals.yaml", 142);
  ChildProcess rejected({strata_cli(), "send", "L7 flyTo moon", "--goal", "--domain", "142"});
  EXPECT_EQ(rejected.wait_for_exit(60s).value_or(-1), 1)
      << rejected.stdout_text() << rejected.stderr_text();
  EXPECT_NE(rejected.stdout_text().find("rejected"), std::string::npos);
  ChildProcess nobody({strata_cli(), "send", "go north", "--domain", "143", "--discovery", "1"});
  EXPECT_EQ(nobody.wait_for_exit(60s).value_or(-1), 3) << nobody.stderr_text();
  EXPECT_NE(nobody.stderr_text().find("no Strata server found on DDS domain 143"),
            std::string::npos);
}

TEST_F(BridgeProcessTest, RosStringCommandIsAnsweredWithAServerChosenId) {
  serve("bridge_goals.yaml", 144);
  auto bridge = client(144);
  bridge->send_text("go north");
  std::optional<CommandResult> result;
  const auto deadline = std::chrono::steady_clock::now() + 20s;
  while (!result && std::chrono::steady_clock::now() < deadline) {
    for (const ClientEvent& event : bridge->receive(200ms)) {
      if (event.kind == ClientEvent::Kind::kResult && event.result.text == "go north")
        result = event.result;
    }
  }
  ASSERT_TRUE(result.has_value()) << "no result for a std_msgs/String command";
  EXPECT_EQ(result->id.rfind("srv", 0), 0u) << result->id;
  // This world has no grounder: natural language is refused with the reason, not dropped.
  EXPECT_EQ(result->status, CommandStatus::kRejected);
  EXPECT_NE(result->message.find("no grounder"), std::string::npos) << result->message;
}

TEST_F(BridgeProcessTest, MalformedAndOversizedPayloadsAreRejectedAndTheServerCarriesOn) {
  serve("bridge_goals.yaml", 145);
  auto bridge = client(145, 8 * 1024 * 1024);
  const std::string megabyte(1 << 20, 'a');
  const std::vector<std::pair<std::string, std::string>> cases{
      {"", "empty"},
      {"   \t ", "empty"},
      {"go \xff\xfe north", "UTF-8"},
      {"go \xc0\xaf north", "UTF-8"},      // overlong '/'
      {"go \xed\xa0\x80 north", "UTF-8"},  // a UTF-16 surrogate
      {"go\x01north", "control character"},
      {megabyte, "bytes long"},
  };
  for (const auto& [text, expected] : cases) {
    for (const bool is_goal : {false, true}) {
      const CallOutcome outcome = call(*bridge, text, is_goal, false);
      ASSERT_TRUE(outcome.answered) << "no answer for a malformed command (" << expected << ")";
      EXPECT_EQ(outcome.result.status, CommandStatus::kRejected);
      EXPECT_NE(outcome.result.message.find(expected), std::string::npos) << outcome.result.message;
    }
  }
  // The same through the plain ROS 2 String topic (no id to match: look for the rejection).
  bridge->send_text(megabyte);
  bool rejected_plain = false;
  const auto deadline = std::chrono::steady_clock::now() + 20s;
  while (!rejected_plain && std::chrono::steady_clock::now() < deadline) {
    for (const ClientEvent& event : bridge->receive(200ms)) {
      rejected_plain |= event.kind == ClientEvent::Kind::kResult &&
                        event.result.status == CommandStatus::kRejected &&
                        event.result.message.find("1048576 bytes") != std::string::npos;
    }
  }
  EXPECT_TRUE(rejected_plain);
  // A bad request id is refused too, and answered under that id (the client matches on it;
  // the client library itself would not send it, so publish it raw).
  const CommandRequest bad_id{std::string(300, 'x'), kReachGoal, true, "", ""};
  bridge->send(bad_id);
  std::optional<CommandResult> refused_id;
  const auto id_deadline = std::chrono::steady_clock::now() + 10s;
  while (!refused_id && std::chrono::steady_clock::now() < id_deadline) {
    for (const ClientEvent& event : bridge->receive(100ms)) {
      if (event.kind == ClientEvent::Kind::kResult && event.id == bad_id.id)
        refused_id = event.result;
    }
  }
  ASSERT_TRUE(refused_id.has_value()) << "no answer under the bad id";
  EXPECT_EQ(refused_id->status, CommandStatus::kRejected);
  EXPECT_NE(refused_id->message.find("bad request id"), std::string::npos) << refused_id->message;
  // Larger than the server's max_sample_bytes: Cyclone drops it before Strata sees it.
  CommandRequest huge{bridge->next_id(), std::string(3 << 20, 'b'), false, "", ""};
  bridge->send(huge);
  std::this_thread::sleep_for(300ms);
  ASSERT_TRUE(server_->running()) << server_->stderr_text();
  const CallOutcome after = call(*bridge, kReachGoal, true, true);
  ASSERT_TRUE(after.answered);
  EXPECT_EQ(after.result.status, CommandStatus::kSucceeded) << after.result.message;
}

TEST_F(BridgeProcessTest, FullQueueRejectsWithAStatusAndEveryCommandIsAnswered) {
  serve("bridge_slow.yaml", 146);  // queue_depth 2, a planner that runs until preempted
  auto bridge = client(146);
  std::vector<std::string> ids;
  for (int i = 0; i < 6; ++i) {
    CommandRequest request{bridge->next_id(), kReachGoal, true, "", ""};
    ids.push_back(request.id);
    bridge->send(request);
  }
  std::map<std::string, CommandResult> first_results;
  const auto deadline = std::chrono::steady_clock::now() + 30s;
  while (first_results.size() < ids.size() && std::chrono::steady_clock::now() < deadline) {
    for (const ClientEvent& event : bridge->receive(200ms)) {
      if (event.kind == ClientEvent::Kind::kResult) first_results.emplace(event.id, event.result);
    }
  }
  ASSERT_EQ(first_results.size(), ids.size()) << "some commands got no answer";
  int grounded = 0;
  int full = 0;
  for (const std::string& id : ids) {
    const CommandResult& result = first_results.at(id);
    if (result.status == CommandStatus::kGrounded) ++grounded;
    if (result.status == CommandStatus::kRejected) {
      ++full;
      EXPECT_NE(result.message.find("queue full"), std::string::npos) << result.message;
    }
  }
  // One running plus two waiting (or two waiting if the worker had not taken the first yet).
  EXPECT_GE(grounded, 2);
  EXPECT_LE(grounded, 3);
  EXPECT_EQ(grounded + full, 6);
}

TEST_F(BridgeProcessTest, StopPreemptsTheRunningCommandOnly) {
  serve("bridge_slow.yaml", 147);
  auto bridge = client(147);
  CommandRequest slow{bridge->next_id(), kReachGoal, true, "", ""};
  CommandRequest queued{bridge->next_id(), kTrivialGoal, true, "", ""};
  bridge->send(slow);
  bool planning = false;
  const auto deadline = std::chrono::steady_clock::now() + 20s;
  while (!planning && std::chrono::steady_clock::now() < deadline) {
    for (const ClientEvent& event : bridge->receive(100ms)) {
      planning |= event.id == slow.id && event.status == CommandStatus::kPlanning;
    }
  }
  ASSERT_TRUE(planning);
  bridge->send(queued);
  std::this_thread::sleep_for(200ms);
  // Sent, not called: a call only keeps its own id's events, and the slow command's preempted
  // result may arrive before the stop's answer.
  const CommandRequest stop{bridge->next_id(), "Stop!", false, "", ""};
  bridge->send(stop);
  // The slow command ends preempted; the queued one is not cleared and then runs.
  std::map<std::string, CommandStatus> finals;
  std::string stop_message;
  const auto end = std::chrono::steady_clock::now() + 30s;
  while ((finals.count(slow.id) + finals.count(queued.id) < 2 || stop_message.empty()) &&
         std::chrono::steady_clock::now() < end) {
    for (const ClientEvent& event : bridge->receive(200ms)) {
      if (event.kind != ClientEvent::Kind::kResult || !is_terminal(event.result.status)) continue;
      if (event.id == stop.id) {
        stop_message = event.result.message;
      } else {
        finals[event.id] = event.result.status;
      }
    }
  }
  EXPECT_EQ(stop_message, "preempting " + slow.id);
  ASSERT_EQ(finals.count(slow.id), 1u);
  EXPECT_EQ(finals.at(slow.id), CommandStatus::kPreempted);
  ASSERT_EQ(finals.count(queued.id), 1u);
  EXPECT_EQ(finals.at(queued.id), CommandStatus::kSucceeded);
}

TEST_F(BridgeProcessTest, AClientKilledMidCommandDoesNotDisturbOthers) {
  serve("bridge_slow.yaml", 148);
  ChildProcess doomed({strata_cli(), "send", kReachGoal, "--goal", "--wait", "--domain", "148"});
  ASSERT_TRUE(doomed.wait_for_stdout("planning", 30s))
      << doomed.stdout_text() << doomed.stderr_text();
  doomed.kill_now();
  auto bridge = client(148);
  const CallOutcome stop = call(*bridge, "cancel", false, true);
  ASSERT_TRUE(stop.answered);
  EXPECT_EQ(stop.result.message.rfind("preempting strata-send-", 0), 0u) << stop.result.message;
  const auto start = std::chrono::steady_clock::now();
  const CallOutcome next = call(*bridge, kTrivialGoal, true, true);
  ASSERT_TRUE(next.answered);
  EXPECT_EQ(next.result.status, CommandStatus::kSucceeded) << next.result.message;
  EXPECT_LT(std::chrono::steady_clock::now() - start, 10s);
  EXPECT_TRUE(server_->running());
}

TEST_F(BridgeProcessTest, ResentRequestIsAnsweredAgainNotRunTwice) {
  serve("bridge_goals.yaml", 149);
  auto bridge = client(149);
  const CommandRequest request{bridge->next_id(), kReachGoal, true, "", ""};
  const CallOutcome first = bridge->call(request, true, 30s);
  ASSERT_TRUE(first.answered);
  ASSERT_EQ(first.result.status, CommandStatus::kSucceeded);
  // The same id again: the server repeats the final answer instead of executing again.
  const CallOutcome again = bridge->call(request, true, 30s);
  ASSERT_TRUE(again.answered);
  EXPECT_EQ(again.result.status, CommandStatus::kSucceeded);
  EXPECT_EQ(again.result.steps, first.result.steps);
  // A new goal runs from where the first left the robot: the block is already in the green room.
  const CallOutcome fresh = call(*bridge, kReachGoal, true, true);
  ASSERT_TRUE(fresh.answered);
  EXPECT_EQ(fresh.result.status, CommandStatus::kSucceeded);
  EXPECT_EQ(fresh.result.steps, 0);
}

// Issue 11 item 3: a reused id with other content used to get the first command's answer.
TEST_F(BridgeProcessTest, Item3AReusedIdIsRefusedUnlessItIsTheSameRequest) {
  serve("bridge_goals.yaml", 150);
  ChildProcess first(
      {strata_cli(), "send", kReachGoal, "--goal", "--id", "same1", "--wait", "--domain", "150"});
  ASSERT_EQ(first.wait_for_exit(60s).value_or(-1), 0) << first.stdout_text() << first.stderr_text();
  ChildProcess other(
      {strata_cli(), "send", kTrivialGoal, "--goal", "--id", "same1", "--wait", "--domain", "150"});
  EXPECT_EQ(other.wait_for_exit(60s).value_or(-1), 1) << other.stdout_text() << other.stderr_text();
  EXPECT_NE(other.stdout_text().find("rejected"), std::string::npos) << other.stdout_text();
  EXPECT_NE(other.stdout_text().find("already used for"), std::string::npos) << other.stdout_text();
  EXPECT_EQ(other.stdout_text().find("succeeded"), std::string::npos) << other.stdout_text();
  // The same id and the same command: the first answer again (idempotent), nothing re-run.
  ChildProcess same(
      {strata_cli(), "send", kReachGoal, "--goal", "--id", "same1", "--wait", "--domain", "150"});
  EXPECT_EQ(same.wait_for_exit(60s).value_or(-1), 0) << same.stdout_text() << same.stderr_text();
  EXPECT_NE(same.stdout_text().find("succeeded"), std::string::npos) << same.stdout_text();
  ASSERT_EQ(server_->terminate(20s).value_or(-1), 0) << server_->stderr_text();
  // Only the first command was run to its end.
  EXPECT_NE(server_->stderr_text().find("1 succeeded"), std::string::npos)
      << server_->stderr_text();
}

// Issue 11 item 12: a refused request's reason never reached the client (it was answered under
// a server id), the client resent it for 10 s, and serve's summary did not count it.
TEST_F(BridgeProcessTest, Item12ARefusedRequestIsAnsweredUnderItsIdOnceAndCounted) {
  serve("bridge_goals.yaml", 151);
  auto bridge = client(151);
  const std::string bad_id = "id-\xff\xfe";
  bridge->send(CommandRequest{bad_id, kReachGoal, true, "", ""});
  std::optional<CommandResult> answer;
  const auto start = std::chrono::steady_clock::now();
  while (!answer && std::chrono::steady_clock::now() - start < 5s) {
    for (const ClientEvent& event : bridge->receive(100ms)) {
      if (event.kind == ClientEvent::Kind::kResult && event.id == bad_id) answer = event.result;
    }
  }
  ASSERT_TRUE(answer.has_value()) << "no answer under the client's id";
  EXPECT_EQ(answer->status, CommandStatus::kRejected);
  EXPECT_NE(answer->message.find("bad request id: command is not valid UTF-8"), std::string::npos)
      << answer->message;
  // A resend is answered from memory: logged once.
  bridge->send(CommandRequest{bad_id, kReachGoal, true, "", ""});
  std::this_thread::sleep_for(500ms);
  // The client library refuses such an id before sending.
  EXPECT_THROW(bridge->call(CommandRequest{bad_id, kReachGoal, true, "", ""}, false, 1s),
               std::invalid_argument);
  ASSERT_EQ(server_->terminate(20s).value_or(-1), 0) << server_->stderr_text();
  const std::string log = server_->stderr_text();
  std::size_t logged = 0;
  for (std::size_t at = log.find("rejected: bad request id"); at != std::string::npos;
       at = log.find("rejected: bad request id", at + 1)) {
    ++logged;
  }
  EXPECT_EQ(logged, 1u) << log;
  EXPECT_NE(log.find("1 received, 0 grounded, 1 rejected"), std::string::npos) << log;
  // `strata send --ros` with text no server accepts says why at once (exit 2).
  ChildProcess ros({strata_cli(), "send", "go \xff north", "--ros", "--domain", "151"});
  EXPECT_EQ(ros.wait_for_exit(10s).value_or(-1), 2) << ros.stderr_text();
  EXPECT_NE(ros.stderr_text().find("not valid UTF-8"), std::string::npos) << ros.stderr_text();
}

// Issue 11 item 13: a grounder that cannot be made printed "ready", then rejected everything.
TEST_F(BridgeProcessTest, Item13ABadGrounderFailsAtStart) {
  ChildProcess bad({strata_cli(), "serve", test_world("bridge_goals.yaml"), "--grounder", "nosuch",
                    "--domain", "152"});
  const std::optional<int> status = bad.wait_for_exit(60s);
  ASSERT_TRUE(status.has_value()) << "serve kept running with a grounder that does not exist";
  EXPECT_NE(*status, 0);
  EXPECT_EQ(bad.stdout_text().find("ready"), std::string::npos) << bad.stdout_text();
  EXPECT_NE(bad.stderr_text().find("nosuch"), std::string::npos) << bad.stderr_text();
}

// Issue 11 item 4 and robot namespaces: a second server for the same robot refuses to start,
// naming the first; one in another namespace shares the domain.
TEST_F(BridgeProcessTest, Item4ASecondServerForTheSameNamespaceRefusesToStart) {
  serve("bridge_goals.yaml", 153);
  ChildProcess twin({strata_cli(), "serve", test_world("bridge_goals.yaml"), "--domain", "153"});
  const std::optional<int> status = twin.wait_for_exit(60s);
  ASSERT_TRUE(status.has_value()) << "a second server started on the same namespace";
  EXPECT_NE(*status, 0);
  EXPECT_EQ(twin.stdout_text().find("ready"), std::string::npos);
  EXPECT_NE(twin.stderr_text().find("pid " + std::to_string(server_->pid())), std::string::npos)
      << twin.stderr_text();
  EXPECT_NE(twin.stderr_text().find("already serves"), std::string::npos) << twin.stderr_text();

  ChildProcess robot2({strata_cli(), "serve", test_world("bridge_goals.yaml"), "--domain", "153",
                       "--set", "namespace=robot2"});
  ASSERT_TRUE(robot2.wait_for_stdout("ready", 60s)) << robot2.stderr_text();
  ChildProcess to_robot2({strata_cli(), "send", kReachGoal, "--goal", "--wait", "--robot", "robot2",
                          "--domain", "153"});
  EXPECT_EQ(to_robot2.wait_for_exit(60s).value_or(-1), 0)
      << to_robot2.stdout_text() << to_robot2.stderr_text();
  EXPECT_EQ(robot2.terminate(20s).value_or(-1), 0);
  EXPECT_NE(robot2.stderr_text().find("1 succeeded"), std::string::npos) << robot2.stderr_text();
  ASSERT_EQ(server_->terminate(20s).value_or(-1), 0);
  EXPECT_NE(server_->stderr_text().find("0 received"), std::string::npos) << server_->stderr_text();
}

// Issue 11, namespaces: `strata watch` without --robot shows every robot on the domain, each
// line naming its robot; with --robot only that one.
TEST_F(BridgeProcessTest, WatchShowsEveryRobotOnTheDomain) {
  serve("bridge_goals.yaml", 157);
  ChildProcess robot2({strata_cli(), "serve", test_world("bridge_goals.yaml"), "--domain", "157",
                       "--set", "namespace=robot2"});
  ASSERT_TRUE(robot2.wait_for_stdout("ready", 60s)) << robot2.stderr_text();
  ChildProcess every(
      {strata_cli(), "watch", "--json", "--no-pose", "--domain", "157", "--timeout", "90"});
  ChildProcess only2({strata_cli(), "watch", "--json", "--no-pose", "--robot", "robot2", "--domain",
                      "157", "--timeout", "90"});
  ASSERT_TRUE(every.wait_for_stderr("found robot /robot2", 30s)) << every.stderr_text();
  ASSERT_TRUE(every.wait_for_stderr("found robot /\n", 30s)) << every.stderr_text();
  ASSERT_TRUE(only2.wait_for_stderr("found a Strata server", 30s)) << only2.stderr_text();
  std::this_thread::sleep_for(500ms);  // the servers' side of the match may lag a little
  for (const char* robot : {"", "robot2"}) {
    std::vector<std::string> argv{strata_cli(), "send",     kReachGoal, "--goal",
                                  "--wait",     "--domain", "157"};
    if (*robot != '\0') argv.insert(argv.end(), {"--robot", robot});
    ChildProcess send(argv);
    ASSERT_EQ(send.wait_for_exit(60s).value_or(-1), 0) << send.stdout_text() << send.stderr_text();
  }
  std::this_thread::sleep_for(500ms);
  every.terminate(10s);
  only2.terminate(10s);
  const auto finals = [](const std::string& seen, const std::string& robot) {
    int count = 0;
    std::istringstream lines(seen);
    for (std::string line; std::getline(lines, line);) {
      if (line.find("\"robot\":\"" + robot + "\"") != std::string::npos &&
          line.find("\"type\":\"result\"") != std::string::npos &&
          line.find("\"status\":\"succeeded\"") != std::string::npos) {
        ++count;
      }
    }
    return count;
  };
  EXPECT_EQ(finals(every.stdout_text(), "/"), 1) << every.stdout_text();
  EXPECT_EQ(finals(every.stdout_text(), "/robot2"), 1) << every.stdout_text();
  // With --robot, only that robot's results, and no robot field (one robot: nothing to tell).
  const std::string seen2 = only2.stdout_text();
  EXPECT_EQ(seen2.find("\"robot\""), std::string::npos) << seen2;
  int results2 = 0;
  std::istringstream lines2(seen2);
  for (std::string line; std::getline(lines2, line);) {
    results2 += line.find("\"type\":\"result\"") != std::string::npos &&
                line.find("\"status\":\"succeeded\"") != std::string::npos;
  }
  EXPECT_EQ(results2, 1) << seen2;
  EXPECT_EQ(robot2.terminate(20s).value_or(-1), 0);
}

struct SeenEndpoint {
  std::string type_name;
  dds_reliability_kind_t reliability = DDS_RELIABILITY_BEST_EFFORT;
  dds_durability_kind_t durability = DDS_DURABILITY_VOLATILE;
};

/// Endpoints by topic name, as a ROS 2 tool would discover them.
std::map<std::string, SeenEndpoint> discovered(Participant& participant,
                                               const dds_entity_t builtin_topic,
                                               const std::size_t wanted) {
  const dds_entity_t reader =
      dds_create_reader(participant.handle(), builtin_topic, nullptr, nullptr);
  std::map<std::string, SeenEndpoint> seen;
  const auto deadline = std::chrono::steady_clock::now() + 20s;
  while (seen.size() < wanted && std::chrono::steady_clock::now() < deadline) {
    void* samples[16] = {};
    dds_sample_info_t infos[16];
    const dds_return_t count = dds_take(reader, samples, infos, 16, 16);
    for (dds_return_t i = 0; i < count; ++i) {
      if (!infos[i].valid_data) continue;
      const auto* endpoint = static_cast<const dds_builtintopic_endpoint_t*>(samples[i]);
      SeenEndpoint entry;
      entry.type_name = endpoint->type_name;
      dds_duration_t blocking = 0;
      dds_qget_reliability(endpoint->qos, &entry.reliability, &blocking);
      dds_qget_durability(endpoint->qos, &entry.durability);
      seen[endpoint->topic_name] = entry;
    }
    if (count > 0) dds_return_loan(reader, samples, count);
    std::this_thread::sleep_for(50ms);
  }
  dds_delete(reader);
  return seen;
}

TEST_F(BridgeProcessTest, Ros2ToolsSeeRosNamesTypesAndQos) {
  serve("bridge_goals.yaml", 155, {"--set", "publish_cmd_vel=true"});
  NetworkOptions network;
  network.domain_id = 155;
  Participant participant(network);
  const auto readers = discovered(participant, DDS_BUILTIN_TOPIC_DCPSSUBSCRIPTION, 2);
  const auto writers = discovered(participant, DDS_BUILTIN_TOPIC_DCPSPUBLICATION, 4);
  ASSERT_EQ(readers.count("rt/strata/command"), 1u);
  EXPECT_EQ(readers.at("rt/strata/command").type_name, "std_msgs::msg::dds_::String_");
  EXPECT_EQ(readers.at("rt/strata/command").reliability, DDS_RELIABILITY_RELIABLE);
  EXPECT_EQ(readers.at("rt/strata/command").durability, DDS_DURABILITY_VOLATILE);
  ASSERT_EQ(readers.count("rt/strata/request"), 1u);
  EXPECT_EQ(readers.at("rt/strata/request").type_name, "strata_msgs::msg::dds_::CommandRequest_");
  ASSERT_EQ(writers.count("rt/strata/result"), 1u);
  EXPECT_EQ(writers.at("rt/strata/result").type_name, "strata_msgs::msg::dds_::CommandResult_");
  EXPECT_EQ(writers.at("rt/strata/result").reliability, DDS_RELIABILITY_RELIABLE);
  EXPECT_EQ(writers.at("rt/strata/result").durability, DDS_DURABILITY_VOLATILE);
  ASSERT_EQ(writers.count("rt/strata/pose"), 1u);
  EXPECT_EQ(writers.at("rt/strata/pose").type_name, "geometry_msgs::msg::dds_::PoseStamped_");
  EXPECT_EQ(writers.at("rt/strata/pose").reliability, DDS_RELIABILITY_BEST_EFFORT);
  ASSERT_EQ(writers.count("rt/cmd_vel"), 1u);
  EXPECT_EQ(writers.at("rt/cmd_vel").type_name, "geometry_msgs::msg::dds_::Twist_");
  EXPECT_EQ(writers.at("rt/cmd_vel").reliability, DDS_RELIABILITY_RELIABLE);

  // A ROS 2-default subscriber on /cmd_vel gets the commanded velocity while a goal runs.
  const auto qos = ros_default_qos();
  const dds_entity_t cmd_vel = dds_create_reader(
      participant.handle(), participant.topic(geometry_msgs_msg_dds__Twist__desc, kCmdVelTopic),
      qos->get(), nullptr);
  ASSERT_GT(cmd_vel, 0);
  std::this_thread::sleep_for(500ms);
  auto bridge = client(155);
  ASSERT_EQ(call(*bridge, kReachGoal, true, true).result.status, CommandStatus::kSucceeded);
  int twists = 0;
  const auto deadline = std::chrono::steady_clock::now() + 10s;
  while (twists == 0 && std::chrono::steady_clock::now() < deadline) {
    void* samples[8] = {};
    dds_sample_info_t infos[8];
    const dds_return_t count = dds_take(cmd_vel, samples, infos, 8, 8);
    for (dds_return_t i = 0; i < count; ++i) twists += infos[i].valid_data ? 1 : 0;
    if (count > 0) dds_return_loan(cmd_vel, samples, count);
    std::this_thread::sleep_for(50ms);
  }
  EXPECT_GT(twists, 0);
}

// cmd_vel follows declared capabilities: the Turtlebot body declares it drives a base by
// velocity, the DDS bridge that it can forward that (publish_cmd_vel: auto); the grid body does
// not.
TEST_F(BridgeProcessTest, CmdVelIsPublishedForABodyThatDrivesABaseByVelocityOnly) {
  const char* plugin_path = std::getenv("STRATA_PLUGIN_PATH");
  if (plugin_path == nullptr ||
      !std::filesystem::exists(std::filesystem::path(plugin_path) / "strata_plugin_turtlebot.so"))
    GTEST_SKIP() << "built without the turtlebot body";
  NetworkOptions network;
  network.domain_id = 171;
  Participant participant(network);
  serve("bridge_turtlebot.yaml", 171, {"--ground-only"});
  const auto turtlebot_writers = discovered(participant, DDS_BUILTIN_TOPIC_DCPSPUBLICATION, 4);
  EXPECT_EQ(turtlebot_writers.count("rt/cmd_vel"), 1u);
  server_.reset();

  network.domain_id = 172;
  Participant grid_participant(network);
  serve("bridge_goals.yaml", 172, {"--ground-only"});
  const auto grid_writers = discovered(grid_participant, DDS_BUILTIN_TOPIC_DCPSPUBLICATION, 3);
  ASSERT_EQ(grid_writers.count("rt/strata/pose"), 1u);
  EXPECT_EQ(grid_writers.count("rt/cmd_vel"), 0u) << "the grid body drives no base";
  server_.reset();

  // The world (or --set) still decides: false turns it off for the Turtlebot too.
  network.domain_id = 173;
  Participant off_participant(network);
  serve("bridge_turtlebot.yaml", 173, {"--ground-only", "--set", "publish_cmd_vel=false"});
  const auto off_writers = discovered(off_participant, DDS_BUILTIN_TOPIC_DCPSPUBLICATION, 3);
  ASSERT_EQ(off_writers.count("rt/strata/pose"), 1u);
  EXPECT_EQ(off_writers.count("rt/cmd_vel"), 0u);
}

TEST_F(BridgeProcessTest, TenConcurrentClientsLoseNothing) {
  serve("bridge_goals.yaml", 156, {"--ground-only"});
  std::atomic<int> answered{0};
  std::atomic<int> wrong{0};
  std::vector<std::thread> threads;
  for (int c = 0; c < 10; ++c) {
    threads.emplace_back([&] {
      ClientOptions options;
      options.network.domain_id = 156;
      BridgeClient bridge(options);
      if (!bridge.wait_for_server(20s)) return;
      for (int i = 0; i < 100; ++i) {
        const CommandRequest request{bridge.next_id(), kReachGoal, true, "", ""};
        const CallOutcome outcome = bridge.call(request, false, 20s);
        if (!outcome.answered) continue;
        (outcome.result.id == request.id && outcome.result.status == CommandStatus::kGrounded
             ? answered
             : wrong)++;
      }
    });
  }
  for (std::thread& thread : threads) thread.join();
  EXPECT_EQ(answered.load(), 1000);
  EXPECT_EQ(wrong.load(), 0);
  EXPECT_TRUE(server_->running());
}

}  // namespace
}  // namespace strata::dds::test
