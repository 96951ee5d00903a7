// The slippery grid body of the paper's world drives the session to replan, and the task is
// still completed: the domain, the grid body and the planners working together.
#include <gtest/gtest.h>

#include "domain_test_support.hpp"
#include "strata/runtime/session.hpp"

namespace strata {
namespace {

std::unique_ptr<Session> open_with_body(const std::string& body_id) {
  SessionOptions options;
  options.body_id = body_id;
  options.train_missing_model = false;
  return Session::open(testing::world_file("cleanup"), options);
}

TEST(SlipReplanningTest, ExactBodyRunsWithoutReplanning) {
  const std::unique_ptr<Session> session = open_with_body("grid");
  RunRequest request;
  request.goal = "L2 blockInRegion block0 roomIsBlue";
  const RunReport report = session->run(request);
  ASSERT_TRUE(report.reached()) << report.failure();
  EXPECT_EQ(report.replans(), 0);
  EXPECT_EQ(report.telemetry.at("slips"), 0.0);
  EXPECT_TRUE(session->hierarchy().holds(report.goals.front().grounded, report.states().back()));
}

TEST(SlipReplanningTest, SlipperyBodyForcesReplansAndStillReachesTheGoal) {
  const std::unique_ptr<Session> session = open_with_body("grid_slip");
  for (const std::string goal :
       {"L2 blockInRegion block0 roomIsBlue", "L1 agentInRegion agent0 roomIsGreen"}) {
    session->reset();
    RunRequest request;
    request.goal = goal;
    const RunReport report = session->run(request);
    ASSERT_TRUE(report.reached()) << goal << ": " << report.failure();
    EXPECT_TRUE(session->hierarchy().holds(report.goals.front().grounded, report.states().back()))
        << goal;
    // Slips are seeded (seed 3 in cleanup.yaml), so this is the same every run.
    EXPECT_GT(report.telemetry.at("slips"), 0.0) << goal;
    EXPECT_GT(report.replans(), 0) << goal;
  }
}

}  // namespace
}  // namespace strata
