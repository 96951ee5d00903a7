// `strata bench grounding` as a user runs it: one grounder on the project corpus, JSON out.
#include <gtest/gtest.h>

#include <cstdlib>
#include <nlohmann/json.hpp>

#include "grounding_test_support.hpp"
#include "strata_testing/run_cli.hpp"

namespace strata {
namespace {

/// `strata ARGS` as a user types it (stderr joined to stdout), with its exit status.
testing::CliResult strata(const std::string& args) {
  const char* cli = std::getenv("STRATA_CLI");
  return testing::run_command_line(std::string(cli != nullptr ? cli : "strata") + " " + args +
                                   " 2>&1");
}

/// `strata bench grounding` of ibm2 on the project corpus with `options`, as JSON.
testing::CliResult bench_ibm2(const std::string& options) {
  return testing::run_command_line(
      std::string(std::getenv("STRATA_CLI")) + " bench grounding --grounder ibm2 --corpus " +
      (testing::source_dir() / "corpus").string() + " " + options + " --json --quiet");
}

TEST(BenchGrounding, ReportsLatencyTrainingAndCvTime) {
  const char* cli = std::getenv("STRATA_CLI");
  ASSERT_NE(cli, nullptr);
  const testing::CliResult run = bench_ibm2("--queries 300");
  const std::string& output = run.out;
  ASSERT_EQ(run.status, 0) << output;
  const nlohmann::json json = nlohmann::json::parse(output);
  EXPECT_EQ(json.at("grounder"), "ibm2");
  EXPECT_EQ(json.at("queries"), 300);
  const double p50 = json.at("ground_p50_ms").get<double>();
  const double p99 = json.at("ground_p99_ms").get<double>();
  EXPECT_GT(p50, 0.0);
  EXPECT_GE(p99, p50);
  EXPECT_GT(json.at("train_s").get<double>(), 0.0);
  EXPECT_GT(json.at("cv_wall_s").get<double>(), 0.0);
  EXPECT_GT(json.at("cv_reward_accuracy").get<double>(), 0.0);
}

TEST(BenchGrounding, RejectsBadOptions) {
  const char* cli = std::getenv("STRATA_CLI");
  ASSERT_NE(cli, nullptr);
  const testing::CliResult output_run = strata("bench grounding --queries 0");
  const std::string& output = output_run.out;
  EXPECT_NE(output_run.status, 0);
  EXPECT_NE(output.find("--queries"), std::string::npos) << output;
  const testing::CliResult clock_run = strata("bench grounding --clock sundial");
  const std::string& clock = clock_run.out;
  EXPECT_NE(clock_run.status, 0);
  EXPECT_NE(clock.find("--clock must be wall or cpu"), std::string::npos) << clock;
}

TEST(BenchGrounding, TimesOnTheThreadsCpuClockWhenAsked) {
  const char* cli = std::getenv("STRATA_CLI");
  ASSERT_NE(cli, nullptr);
  const testing::CliResult run = bench_ibm2("--queries 100 --clock cpu --no-cv");
  const std::string& output = run.out;
  ASSERT_EQ(run.status, 0) << output;
  const nlohmann::json json = nlohmann::json::parse(output);
  EXPECT_EQ(json.at("clock"), "cpu");
  EXPECT_GT(json.at("ground_p99_ms").get<double>(), 0.0);
}

TEST(BenchGrounding, RepeatsQueriesAndListsTheSlowestSlowestFirst) {
  const char* cli = std::getenv("STRATA_CLI");
  ASSERT_NE(cli, nullptr);
  const testing::CliResult run = bench_ibm2("--queries 50 --repeat 2 --slowest 3 --no-cv");
  const std::string& output = run.out;
  ASSERT_EQ(run.status, 0) << output;
  const nlohmann::json slowest = nlohmann::json::parse(output).at("slowest");
  ASSERT_EQ(slowest.size(), 3u);
  EXPECT_EQ(nlohmann::json::parse(output).at("repeat"), 2);
  for (std::size_t i = 0; i < slowest.size(); ++i) {
    EXPECT_FALSE(slowest[i].at("text").get<std::string>().empty());
    if (i > 0) {
      EXPECT_GE(slowest[i - 1].at("ms").get<double>(), slowest[i].at("ms").get<double>());
    }
  }
  EXPECT_LE(slowest[0].at("ms").get<double>(),
            nlohmann::json::parse(output).at("ground_max_ms").get<double>() + 1e-9);
  const testing::CliResult bad_run = strata("bench grounding --slowest -1");
  const std::string& bad = bad_run.out;
  EXPECT_NE(bad_run.status, 0);
  EXPECT_NE(bad.find("--slowest must be >= 0"), std::string::npos) << bad;
  const testing::CliResult no_rounds_run = strata("bench grounding --repeat 0");
  const std::string& no_rounds = no_rounds_run.out;
  EXPECT_NE(no_rounds_run.status, 0);
  EXPECT_NE(no_rounds.find("--repeat must be >= 1"), std::string::npos) << no_rounds;
}

}  // namespace
}  // namespace strata
