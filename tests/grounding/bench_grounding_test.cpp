// `strata bench grounding` as a user runs it: one grounder on the project corpus, JSON out.
#include <gtest/gtest.h>

#include <cstdio>
#include <nlohmann/json.hpp>

#include "grounding_test_support.hpp"

namespace strata {
namespace {

std::string run_command(const std::string& command, int* status) {
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return {};
  std::string output;
  char buffer[4096];
  while (const std::size_t n = fread(buffer, 1, sizeof buffer, pipe)) output.append(buffer, n);
  *status = pclose(pipe);
  return output;
}

TEST(BenchGrounding, ReportsLatencyTrainingAndCvTime) {
  const char* cli = std::getenv("STRATA_CLI");
  ASSERT_NE(cli, nullptr);
  int status = -1;
  const std::string output =
      run_command(std::string(cli) + " bench grounding --grounder ibm2 --corpus " +
                      (testing::source_dir() / "corpus").string() + " --queries 300 --json --quiet",
                  &status);
  ASSERT_EQ(status, 0) << output;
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
  int status = -1;
  const std::string output =
      run_command(std::string(cli) + " bench grounding --queries 0 2>&1", &status);
  EXPECT_NE(status, 0);
  EXPECT_NE(output.find("--queries"), std::string::npos) << output;
  const std::string clock =
      run_command(std::string(cli) + " bench grounding --clock sundial 2>&1", &status);
  EXPECT_NE(status, 0);
  EXPECT_NE(clock.find("--clock must be wall or cpu"), std::string::npos) << clock;
}

TEST(BenchGrounding, TimesOnTheThreadsCpuClockWhenAsked) {
  const char* cli = std::getenv("STRATA_CLI");
  ASSERT_NE(cli, nullptr);
  int status = -1;
  const std::string output =
      run_command(std::string(cli) + " bench grounding --grounder ibm2 --corpus " +
                      (testing::source_dir() / "corpus").string() +
                      " --queries 100 --clock cpu --no-cv --json --quiet",
                  &status);
  ASSERT_EQ(status, 0) << output;
  const nlohmann::json json = nlohmann::json::parse(output);
  EXPECT_EQ(json.at("clock"), "cpu");
  EXPECT_GT(json.at("ground_p99_ms").get<double>(), 0.0);
}

TEST(BenchGrounding, RepeatsQueriesAndListsTheSlowestSlowestFirst) {
  const char* cli = std::getenv("STRATA_CLI");
  ASSERT_NE(cli, nullptr);
  int status = -1;
  const std::string output =
      run_command(std::string(cli) + " bench grounding --grounder ibm2 --corpus " +
                      (testing::source_dir() / "corpus").string() +
                      " --queries 50 --repeat 2 --slowest 3 --no-cv --json --quiet",
                  &status);
  ASSERT_EQ(status, 0) << output;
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
  const std::string bad =
      run_command(std::string(cli) + " bench grounding --slowest -1 2>&1", &status);
  EXPECT_NE(status, 0);
  EXPECT_NE(bad.find("--slowest must be >= 0"), std::string::npos) << bad;
  const std::string no_rounds =
      run_command(std::string(cli) + " bench grounding --repeat 0 2>&1", &status);
  EXPECT_NE(status, 0);
  EXPECT_NE(no_rounds.find("--repeat must be >= 1"), std::string::npos) << no_rounds;
}

}  // namespace
}  // namespace strata
