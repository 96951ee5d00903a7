// A client written in C from the IDL alone (no Strata library) drives a `strata serve`.
#include <gtest/gtest.h>

#include "child_process.hpp"
#include "strata_dds/cyclone_config.hpp"

namespace strata::dds::test {
namespace {

using namespace std::chrono_literals;

// Domain 170: its own (151 is the refused-request test's; under ctest -j2 each saw the other's
// server and refused to start).
TEST(CClient, DrivesAGoalToSuccessOverLoopback) {
  ChildProcess server({strata_cli(), "serve", test_world("bridge_goals.yaml"), "--domain", "170"});
  ASSERT_TRUE(server.wait_for_stdout("ready", 60s)) << server.stderr_text();
  // The C program reads its network setup the Cyclone way; give it the same loopback config.
  ChildProcess client({STRATA_C_CLIENT, "170", "L2 blockInRegion block0 roomIsGreen"},
                      {{"CYCLONEDDS_URI", cyclone_config_xml(NetworkOptions{})}});
  const std::optional<int> exit_status = client.wait_for_exit(90s);
  ASSERT_TRUE(exit_status.has_value()) << client.stdout_text();
  EXPECT_EQ(*exit_status, 0) << client.stdout_text() << client.stderr_text();
  const std::string out = client.stdout_text();
  // Every status once and in order, each before its result (the client takes those its reader
  // missed from the result's list).
  const std::size_t received = out.find("status received");
  const std::size_t grounded = out.find("status grounded");
  const std::size_t grounding =
      out.find("result grounded level=L2 grounded=L2 blockInRegion block0 room1");
  const std::size_t planning = out.find("status planning");
  const std::size_t succeeded = out.find("status succeeded");
  const std::size_t final_result = out.find("result succeeded");
  ASSERT_NE(received, std::string::npos) << out;
  EXPECT_LT(received, grounded) << out;
  EXPECT_LT(grounded, grounding) << out;
  EXPECT_LT(grounded, planning) << out;
  EXPECT_LT(planning, succeeded) << out;
  EXPECT_LT(succeeded, final_result) << out;
  EXPECT_NE(final_result, std::string::npos) << out;
  EXPECT_EQ(out.find("status received", received + 1), std::string::npos) << out;
}

}  // namespace
}  // namespace strata::dds::test
