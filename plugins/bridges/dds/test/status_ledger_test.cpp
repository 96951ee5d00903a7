// The client's status ledger: every status of a command once, in order, before the result that
// follows it, also when the status reader missed some (the DDS first-status race).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "strata_dds/client_events.hpp"
#include "strata_dds/event_format.hpp"
#include "strata_dds/messages.hpp"

namespace strata::dds {
namespace {

ClientEvent status_numbered(const std::uint32_t sequence, const CommandStatus code) {
  ClientEvent event;
  event.kind = ClientEvent::Kind::kStatus;
  event.id = "cmd-1";
  event.status = code;
  event.sequence = sequence;
  return event;
}

ClientEvent result_listing(const CommandStatus code, const std::vector<ClientEvent>& statuses) {
  ClientEvent event;
  event.kind = ClientEvent::Kind::kResult;
  event.id = "cmd-1";
  event.status = code;
  event.result.id = "cmd-1";
  event.result.status = code;
  event.statuses = statuses;
  return event;
}

/// "received:0 grounded:1 result:grounded ..." for what the ledger shows.
std::string shown(const std::vector<ClientEvent>& events) {
  std::string text;
  for (const ClientEvent& event : events) {
    if (!text.empty()) text += " ";
    text += event.kind == ClientEvent::Kind::kResult
                ? "result:" + status_name(event.result.status)
                : status_name(event.status) + ":" + std::to_string(event.sequence);
  }
  return text;
}

std::string admit_all(StatusLedger& ledger, const std::vector<ClientEvent>& events) {
  std::vector<ClientEvent> all;
  for (const ClientEvent& event : events) {
    for (ClientEvent& out : ledger.admit(event)) all.push_back(std::move(out));
  }
  return shown(all);
}

const ClientEvent kReceived = status_numbered(0, CommandStatus::kReceived);
const ClientEvent kGrounded = status_numbered(1, CommandStatus::kGrounded);
const ClientEvent kPlanning = status_numbered(2, CommandStatus::kPlanning);
const ClientEvent kSucceeded = status_numbered(3, CommandStatus::kSucceeded);

TEST(StatusLedger, ShowsStatusesInOrderAsTheyArrive) {
  StatusLedger ledger;
  EXPECT_EQ(admit_all(ledger, {kReceived, kGrounded,
                               result_listing(CommandStatus::kGrounded, {kReceived, kGrounded})}),
            "received:0 grounded:1 result:grounded");
  EXPECT_FALSE(ledger.waiting_for_a_gap());
}

// The race: the server's status writer matched this client's reader only after "received"
// and "grounded" were sent. The grounding result lists them, and they come first.
TEST(StatusLedger, TakesTheFirstStatusesAReaderMissedFromTheResult) {
  StatusLedger ledger;
  EXPECT_EQ(admit_all(ledger, {kPlanning}), "");
  EXPECT_TRUE(ledger.waiting_for_a_gap());
  EXPECT_EQ(admit_all(ledger, {result_listing(CommandStatus::kGrounded,
                                              {kReceived, kGrounded, kPlanning})}),
            "received:0 grounded:1 planning:2 result:grounded");
  EXPECT_FALSE(ledger.waiting_for_a_gap());
  EXPECT_EQ(admit_all(ledger,
                      {kSucceeded, result_listing(CommandStatus::kSucceeded,
                                                  {kReceived, kGrounded, kPlanning, kSucceeded})}),
            "succeeded:3 result:succeeded");
}

TEST(StatusLedger, AStatusPastAGapWaitsForTheMissingOne) {
  StatusLedger ledger;
  EXPECT_EQ(admit_all(ledger, {kGrounded}), "");
  EXPECT_EQ(admit_all(ledger, {kReceived}), "received:0 grounded:1");
}

TEST(StatusLedger, DropsRepeatedStatusesAndResults) {
  // A resend's answer: the last status and the last result again.
  StatusLedger ledger;
  const ClientEvent grounding = result_listing(CommandStatus::kGrounded, {kReceived, kGrounded});
  EXPECT_EQ(admit_all(ledger, {kReceived, kGrounded, grounding, kGrounded, grounding, kReceived}),
            "received:0 grounded:1 result:grounded");
}

TEST(StatusLedger, AFinalResultShowsEverythingStillHeld) {
  // Statuses the result does not list (a server that lists none) are not waited for after it.
  StatusLedger ledger;
  EXPECT_EQ(
      admit_all(ledger, {kPlanning, kSucceeded, result_listing(CommandStatus::kSucceeded, {})}),
      "planning:2 succeeded:3 result:succeeded");
}

TEST(StatusLedger, AResultsListSkipsStatusesTheServerNoLongerHas) {
  // The server lists a command's last statuses only: those before are not waited for.
  StatusLedger ledger;
  EXPECT_EQ(admit_all(ledger, {result_listing(CommandStatus::kGrounded, {kPlanning})}),
            "planning:2 result:grounded");
  EXPECT_EQ(admit_all(ledger, {kReceived, kGrounded, kPlanning}), "");
  EXPECT_EQ(admit_all(ledger, {kSucceeded}), "succeeded:3");
}

TEST(StatusLedger, HoldsBackOnlyBoundedlyManyStatuses) {
  // A sender that numbers wildly (never 0): shown anyway once too many wait, not kept forever.
  StatusLedger ledger;
  std::size_t shown_count = 0;
  for (std::uint32_t k = 0; k < 200; ++k) {
    shown_count += ledger.admit(status_numbered(1000 + 7 * k, CommandStatus::kExecuting)).size();
  }
  EXPECT_EQ(shown_count, 195u);  // three times 65 (64 held, then one more)
  const std::vector<ClientEvent> last = ledger.admit(result_listing(CommandStatus::kFailed, {}));
  ASSERT_EQ(last.size(), 6u);  // the five still held, then the final result
  EXPECT_EQ(last.back().kind, ClientEvent::Kind::kResult);
}

TEST(ObserverLedger, ShowsStatusesAsTheyArriveAndThoseMissedBeforeTheResult) {
  ObserverLedger ledger;
  std::vector<ClientEvent> all;
  const auto admit = [&](const ClientEvent& event) {
    for (ClientEvent& out : ledger.admit(event)) all.push_back(std::move(out));
  };
  // Joined while the command ran: planning is shown at once, not held back.
  admit(kPlanning);
  EXPECT_EQ(shown(all), "planning:2");
  admit(kPlanning);  // a resend's answer
  admit(kSucceeded);
  admit(result_listing(CommandStatus::kSucceeded, {kReceived, kGrounded, kPlanning, kSucceeded}));
  admit(result_listing(CommandStatus::kSucceeded, {kReceived, kGrounded, kPlanning, kSucceeded}));
  EXPECT_EQ(shown(all), "planning:2 succeeded:3 received:0 grounded:1 result:succeeded");
}

TEST(ObserverLedger, KeepsCommandsOfSeveralRobotsApartAndForgetsTheOldest) {
  ObserverLedger ledger(2);
  ClientEvent other_robot = kReceived;
  other_robot.robot = "/robot2";
  EXPECT_EQ(shown(ledger.admit(kReceived)), "received:0");
  EXPECT_EQ(shown(ledger.admit(other_robot)), "received:0");
  EXPECT_EQ(shown(ledger.admit(kReceived)), "");
  ClientEvent third = kReceived;
  third.id = "cmd-3";
  EXPECT_EQ(shown(ledger.admit(third)), "received:0");
  // Only two commands are remembered: the first one's status is news again.
  EXPECT_EQ(shown(ledger.admit(kReceived)), "received:0");
  // A reused id's refusal (numbered 0 too) is news.
  EXPECT_EQ(shown(ledger.admit(status_numbered(0, CommandStatus::kRejected))), "rejected:0");
}

TEST(ClientEvents, AResultSampleCarriesTheCommandsStatusesInOrder) {
  CommandResult answer;
  answer.id = "cmd-1";
  answer.status = CommandStatus::kGrounded;
  const std::vector<SentStatus> sent{{0, CommandStatus::kReceived, "strata-send", now_stamp()},
                                     {1, CommandStatus::kGrounded, "room1", now_stamp()}};
  const ResultSample sample(answer, sent);
  const ClientEvent event = result_event(*sample.get());
  ASSERT_EQ(event.statuses.size(), 2u);
  EXPECT_EQ(event.statuses[0].status, CommandStatus::kReceived);
  EXPECT_EQ(event.statuses[0].message, "strata-send");
  EXPECT_EQ(event.statuses[1].sequence, 1u);
  EXPECT_EQ(event.statuses[1].id, "cmd-1");
  EXPECT_EQ(event.statuses[1].kind, ClientEvent::Kind::kStatus);

  const std::string name = status_name(CommandStatus::kPlanning);
  const SentStatus planning{2, CommandStatus::kPlanning, "room1", now_stamp()};
  const ClientEvent decoded = status_event(status_sample("cmd-1", planning, name));
  EXPECT_EQ(decoded.sequence, 2u);
  EXPECT_EQ(decoded.status, CommandStatus::kPlanning);
  EXPECT_EQ(decoded.id, "cmd-1");
}

TEST(ClientEvents, AResultSampleCarriesEachAlternativesLaterGoals) {
  // A sequence reading's later goals ("then go north twice") reach the client with it; before,
  // only each alternative's first goal did.
  CommandResult answer;
  answer.id = "cmd-2";
  answer.status = CommandStatus::kSucceeded;
  answer.alternatives = {
      {"L2", "agentInRegion agent0 roomIsRed", 0.3, {{"L0", "goNorth"}, {"L0", "goNorth"}}},
      {"L1", "agentInRegion agent0 roomIsGreen", 0.1, {}}};
  const ResultSample sample(answer);
  const ClientEvent event = result_event(*sample.get());
  ASSERT_EQ(event.result.alternatives.size(), 2u);
  EXPECT_EQ(event.result.alternatives[0].lifted, "agentInRegion agent0 roomIsRed");
  const std::vector<CommandAlternativeGoal> twice_north = {{"L0", "goNorth"}, {"L0", "goNorth"}};
  EXPECT_EQ(event.result.alternatives[0].then, twice_north);
  EXPECT_TRUE(event.result.alternatives[1].then.empty());
  const nlohmann::json json = nlohmann::json::parse(event_json(event));
  EXPECT_EQ(json["alternatives"][0]["then"],
            nlohmann::json::parse(
                R"([{"level":"L0","lifted":"goNorth"},{"level":"L0","lifted":"goNorth"}])"));
  EXPECT_FALSE(json["alternatives"][1].contains("then"));
}

}  // namespace
}  // namespace strata::dds
