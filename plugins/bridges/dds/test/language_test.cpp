// Natural-language commands through the bridge (IBM2 grounder, trained from the paper's
// corpus on first use), and `strata watch` seeing the results, statuses and poses.
#include <gtest/gtest.h>

#include <cstdlib>
#include <thread>

#include "child_process.hpp"
#include "strata_dds/bridge_client.hpp"
#include "strata_dds/messages.hpp"

namespace strata::dds::test {
namespace {

using namespace std::chrono_literals;

class LanguageTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const char* corpus = std::getenv("STRATA_CORPUS");
    if (corpus == nullptr || *corpus == '\0') {
      GTEST_SKIP() << "STRATA_CORPUS is not set: the grounder is trained from the paper's corpus";
    }
  }
  static std::string world() { return binary_dir() + "/dds_worlds/bridge_ibm2.yaml"; }
};

TEST_F(LanguageTest, CommandIsGroundedBoundAndExecutedWhileWatchSeesIt) {
  ChildProcess server({strata_cli(), "serve", world(), "--domain", "154"});
  ASSERT_TRUE(server.wait_for_stdout("ready", 180s)) << server.stderr_text();
  ChildProcess watch({strata_cli(), "watch", "--json", "--domain", "154", "--timeout", "60"});
  ClientOptions options;
  options.network.domain_id = 154;
  BridgeClient client(options);
  ASSERT_TRUE(client.wait_for_server(20s));
  ASSERT_TRUE(watch.wait_for_stderr("found robot /", 30s)) << watch.stderr_text();
  std::this_thread::sleep_for(300ms);  // the server's side of the match may lag a little

  CommandRequest request{client.next_id(), "go to the green room", false, "", ""};
  CommandResult grounded;
  const CallOutcome outcome = client.call(request, true, 60s, [&](const ClientEvent& event) {
    if (event.kind == ClientEvent::Kind::kResult &&
        event.result.status == CommandStatus::kGrounded) {
      grounded = event.result;
    }
  });
  ASSERT_TRUE(outcome.answered);
  EXPECT_EQ(grounded.level, "L2");
  EXPECT_EQ(grounded.lifted, "agentInRegion agent0 roomIsGreen");
  EXPECT_EQ(grounded.grounded, "L2 agentInRegion agent0 room1");
  EXPECT_GT(grounded.probability, 0.0);
  EXPECT_LE(grounded.probability, 1.0);
  EXPECT_GT(grounded.ground_ms, 0.0);
  EXPECT_EQ(outcome.result.status, CommandStatus::kSucceeded) << outcome.result.message;
  EXPECT_GT(outcome.result.steps, 0);

  std::this_thread::sleep_for(500ms);
  watch.terminate(10s);
  const std::string seen = watch.stdout_text();
  EXPECT_NE(seen.find("\"type\":\"status\""), std::string::npos) << seen;
  EXPECT_NE(seen.find("\"status\":\"succeeded\",\"steps\""), std::string::npos) << seen;
  EXPECT_NE(seen.find("\"type\":\"pose\""), std::string::npos) << seen;
  EXPECT_NE(seen.find("\"text\":\"go to the green room\""), std::string::npos) << seen;
}

}  // namespace
}  // namespace strata::dds::test
