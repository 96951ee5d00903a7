// The `strata` program as a user runs it: output, JSON keys, exit status, pictures.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "strata/evaluation/box_plot.hpp"
#include "strata/plugin.hpp"
#include "strata_testing/run_cli.hpp"

namespace {

namespace fs = std::filesystem;

using Result = strata::testing::CliResult;

Result run(const std::string& arguments) {
  return strata::testing::run_command_line(std::string(std::getenv("STRATA_CLI")) + " " +
                                           arguments + " 2>/dev/null");
}

std::string world(const std::string& name) {
  return (fs::path(std::getenv("STRATA_SOURCE_DIR")) / "worlds" / name).string();
}

TEST(CliRun, GoalRunPrintsJsonWithTheContractKeys) {
  const Result result =
      run("run " + world("cleanup.yaml") + " --goal 'L2 blockInRegion block0 roomIsBlue' --json");
  ASSERT_EQ(result.status, 0) << result.out;
  const nlohmann::json json = nlohmann::json::parse(result.out);
  EXPECT_EQ(json["goal"]["level"], "L2");
  EXPECT_EQ(json["goal"]["lifted"], "blockInRegion block0 roomIsBlue");
  EXPECT_EQ(json["goal"]["grounded"], "blockInRegion block0 room2");
  EXPECT_EQ(json["planner"], "amdp");
  EXPECT_TRUE(json["reached"].get<bool>());
  EXPECT_GT(json["steps"].get<int>(), 0);
  EXPECT_GE(json["plan_ms"].get<double>(), 0.0);
}

TEST(CliRun, JsonListsEveryGoalWithItsOwnResult) {
  const Result result =
      run("run " + world("cleanup.yaml") + " --goal 'L1 agentInRegion agent0 door0' --json");
  ASSERT_EQ(result.status, 0) << result.out;
  const nlohmann::json json = nlohmann::json::parse(result.out);
  EXPECT_FALSE(json["rejected"].get<bool>());
  ASSERT_EQ(json["goals"].size(), 1u) << result.out;  // a single goal is a list of one
  const nlohmann::json& goal = json["goals"][0];
  EXPECT_EQ(goal["level"], "L1");
  EXPECT_EQ(goal["lifted"], "agentInRegion agent0 door0");
  EXPECT_TRUE(goal["reached"].get<bool>());
  EXPECT_TRUE(goal["failure"].is_null());
  EXPECT_EQ(goal["steps"], json["steps"]);
  EXPECT_GE(goal["plan_ms"].get<double>(), 0.0);
}

TEST(CliRun, RefusedGoalSaysWhyInJson) {
  const Result result =
      run("run " + world("cleanup.yaml") + " --goal 'L2 agentInRegion agent0 roomIsPurple' --json");
  EXPECT_EQ(result.status, 3) << result.out;
  const nlohmann::json json = nlohmann::json::parse(result.out);
  EXPECT_TRUE(json["rejected"].get<bool>());
  EXPECT_NE(json["reason"].get<std::string>().find("roomIsPurple"), std::string::npos)
      << result.out;
  EXPECT_TRUE(json["goals"].empty());
  EXPECT_EQ(json["steps"], 0);
}

// A goal the world lacks is refused (kind rejected); one that does not parse is bad input.
TEST(CliRun, RefusedAndMalformedGoalsHaveTheirOwnFailureKinds) {
  const Result refused =
      run("run " + world("cleanup.yaml") + " --goal 'L2 agentInRegion agent0 roomIsPurple' --json");
  EXPECT_EQ(nlohmann::json::parse(refused.out)["failure"]["kind"], "rejected") << refused.out;
  const Result malformed =
      run("run " + world("cleanup.yaml") + " --goal 'L2 agentInRegion agent0' --json");
  EXPECT_EQ(malformed.status, 3) << malformed.out;
  const nlohmann::json json = nlohmann::json::parse(malformed.out);
  EXPECT_EQ(json["failure"]["kind"], "bad_input") << malformed.out;
  EXPECT_TRUE(json["rejected"].get<bool>());
}

TEST(CliRun, HumanOutputSaysWhatHappened) {
  const Result result = run("run " + world("cleanup.yaml") +
                            " --goal 'L1 blockInRegion block0 room1' --planner base");
  ASSERT_EQ(result.status, 0) << result.out;
  EXPECT_NE(result.out.find("L1 blockInRegion block0 room1"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("reached   yes"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("base"), std::string::npos) << result.out;
}

TEST(CliRun, RecolouredWorldBindsToTheOtherRoom) {
  const Result paper =
      run("run " + world("cleanup.yaml") + " --goal 'L2 agentInRegion agent0 roomIsGreen' --json");
  const Result recoloured = run("run " + world("cleanup_recoloured.yaml") +
                                " --goal 'L2 agentInRegion agent0 roomIsGreen' --json");
  ASSERT_EQ(paper.status, 0) << paper.out;
  ASSERT_EQ(recoloured.status, 0) << recoloured.out;
  EXPECT_NE(nlohmann::json::parse(paper.out)["goal"]["grounded"],
            nlohmann::json::parse(recoloured.out)["goal"]["grounded"]);
}

TEST(CliRun, BadInputExitsNonZeroWithAMessage) {
  // A goal naming a room the world lacks is refused (exit 3), not attempted.
  EXPECT_EQ(
      run("run " + world("cleanup.yaml") + " --goal 'L2 agentInRegion agent0 roomIsPurple'").status,
      3);
  EXPECT_EQ(run("run /nonexistent/world.yaml --goal 'L0 goNorth'").status, 1);
  EXPECT_EQ(run("run " + world("cleanup.yaml") + " --goal 'L0 goNorth' --planner nosuch").status,
            1);
  EXPECT_EQ(run("run " + world("cleanup.yaml") + " --frobnicate").status, 2);
  EXPECT_EQ(run("run").status, 2);
  const Result unknown =
      run("run " + world("cleanup.yaml") + " --goal 'L2 agentInRegion agent0 roomIsPurple'");
  EXPECT_NE(unknown.out.find("roomIsPurple"), std::string::npos) << unknown.out;
  EXPECT_NE(unknown.out.find("room1 green"), std::string::npos) << unknown.out;
}

TEST(CliRun, PngShowsTheRun) {
  const fs::path png =
      fs::temp_directory_path() / ("strata_cli_run_" + std::to_string(::getpid()) + ".png");
  const Result result = run("run " + world("cleanup.yaml") +
                            " --goal 'L2 blockInRegion block0 roomIsBlue' --png " + png.string());
  ASSERT_EQ(result.status, 0) << result.out;
  ASSERT_TRUE(fs::exists(png));
  std::ifstream in(png, std::ios::binary);
  char magic[8] = {};
  in.read(magic, 8);
  EXPECT_EQ(std::string(magic + 1, 3), "PNG");
  EXPECT_GT(fs::file_size(png), 5000u);
  fs::remove(png);
}

TEST(CliBenchPlanning, TimesEveryPlannerOnTheChosenClockWithTheOtherAlongside) {
  // Built-in goal list when no corpus is given is fine; --only keeps the run short.
  const Result result = run("bench planning " + world("cleanup.yaml") +
                            " --trials 3 --clock cpu --json --only 'L2 agentInRegion'");
  ASSERT_EQ(result.status, 0) << result.out;
  const nlohmann::json json = nlohmann::json::parse(result.out);
  EXPECT_EQ(json["clock"], "cpu");
  ASSERT_FALSE(json["goals"].empty());
  for (const auto& goal : json["goals"]) {
    for (const std::string id : {"amdp", "nh", "base"}) {
      SCOPED_TRACE(goal["label"].get<std::string>() + " " + id);
      const auto& planner = goal["planners"][id];
      EXPECT_TRUE(planner["solved"].get<bool>());
      const auto cpu = planner["times_ms"].get<std::vector<double>>();
      const auto wall = planner["wall_times_ms"].get<std::vector<double>>();
      ASSERT_EQ(cpu.size(), 3u);
      ASSERT_EQ(wall.size(), 3u);
      EXPECT_GE(planner["plans_per_trial"].get<int>(), 1);
      for (std::size_t t = 0; t < cpu.size(); ++t) {
        EXPECT_GT(cpu[t], 0.0);
        // One planning thread: it cannot use more CPU than the wall time that passed.
        EXPECT_LE(cpu[t], wall[t] * 1.05 + 1e-3);
      }
    }
  }
}

TEST(CliBenchPlanning, RoomsAndBlocksWithoutScaleAreAUsageError) {
  for (const char* flag : {"--rooms 36", "--blocks 2"}) {
    const Result result = strata::testing::run_command_line(
        std::string(std::getenv("STRATA_CLI")) + " bench planning " + world("cleanup.yaml") + " " +
        flag + " 2>&1");
    EXPECT_EQ(result.status, 2) << flag << ": " << result.out;
    EXPECT_NE(result.out.find("belongs to --scale"), std::string::npos)
        << flag << ": " << result.out;
  }
  const Result other = strata::testing::run_command_line(std::string(std::getenv("STRATA_CLI")) +
                                                         " bench planning --scale --only L2 2>&1");
  EXPECT_EQ(other.status, 2) << other.out;
}

// Issue 14: the scale benchmark in its smallest building, with every block count: every goal
// reached, the floors reported with their values, and the log-log line chart written.
TEST(CliBenchPlanning, ScaleReachesTheConjunctionsOfThreeBlocksAndChartsTimeAgainstRooms) {
  const fs::path png =
      fs::temp_directory_path() / ("strata_bench_scale_" + std::to_string(::getpid()) + ".png");
  // BASE left out: it takes seconds a conjunction even here (minutes under the sanitizers).
  const Result result =
      run("bench planning --scale --rooms 4,16 --blocks 3 --base-rooms 0 "
          "--trials 1 --json" +
          std::string(strata::box_plot_available() ? " --png " + png.string() : ""));
  ASSERT_EQ(result.status, 0) << result.out;
  const nlohmann::json json = nlohmann::json::parse(result.out);
  int conjunctions = 0;
  int chair_optima = 0;
  for (const auto& r : json["results"]) {
    if (r["planner"] != "amdp") continue;
    EXPECT_TRUE(r["reached"].get<bool>()) << r.dump();
    if (r["kind"] == "conjunction") ++conjunctions;
    if (r["kind"] != "block_room") continue;
    // The breadth-first optimum lies between the lower bound and AMDP's plan.
    const int optimum = r["length_optimum"].get<int>();
    EXPECT_GE(optimum, r["length_bound"].get<int>()) << r.dump();
    EXPECT_LE(optimum, r["steps"].get<int>()) << r.dump();
    ++chair_optima;
  }
  EXPECT_EQ(conjunctions, 4);   // 2 and 3 blocks in 4 and 16 rooms
  EXPECT_EQ(chair_optima, 20);  // the chair to each of 4 and 16 rooms
  ASSERT_TRUE(json.contains("floors"));
  bool slope_listed = false;
  for (const auto& floor : json["floors"]) {
    if (floor["name"].get<std::string>().find("slope") != std::string::npos) slope_listed = true;
    // 100-room floors are listed as not run here.
    if (floor["name"].get<std::string>().rfind("100 rooms", 0) == 0) {
      EXPECT_FALSE(floor["measured"].get<bool>()) << floor.dump();
    }
  }
  EXPECT_TRUE(slope_listed);
  if (!strata::box_plot_available()) return;
  ASSERT_TRUE(fs::exists(png));
  EXPECT_GT(fs::file_size(png), 5000u);
  fs::remove(png);
}

TEST(CliPlugins, ListsTheBuiltInPlugins) {
  const Result result = run("plugins --json");
  ASSERT_EQ(result.status, 0);
  const nlohmann::json json = nlohmann::json::parse(result.out);
  std::vector<std::string> names;
  for (const auto& plugin : json["plugins"]) {
    names.push_back(plugin["kind"].get<std::string>() + "/" + plugin["name"].get<std::string>());
    EXPECT_EQ(plugin["abi"], strata::kAbiVersion);
    EXPECT_TRUE(fs::exists(plugin["path"].get<std::string>()));
  }
  for (const std::string expected : {"planner/amdp", "planner/brtdp", "body/grid"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), expected), names.end()) << expected;
  }
}

// Issue 9 item 4: a plugin's schema with its docs and defaults, for a user writing a world file.
TEST(CliPlugins, ParamsPrintsAPluginsSchemaWithDefaultsRangesAndDocs) {
  const Result human = run("plugins --params grid");
  ASSERT_EQ(human.status, 0) << human.out;
  EXPECT_NE(human.out.find("grid (body"), std::string::npos) << human.out;
  for (const char* expected : {"slip", "double", "[0, 0.999999]", "probability that a move", "seed",
                               "int", "re-seeded on every reset"}) {
    EXPECT_NE(human.out.find(expected), std::string::npos) << expected << "\n" << human.out;
  }

  const Result json_result = run("plugins --params brtdp --json");
  ASSERT_EQ(json_result.status, 0) << json_result.out;
  const nlohmann::json json = nlohmann::json::parse(json_result.out);
  ASSERT_EQ(json.size(), 1u);
  EXPECT_EQ(json[0]["kind"], "planner");
  EXPECT_EQ(json[0]["name"], "brtdp");
  ASSERT_FALSE(json[0]["parameters"].empty());
  for (const auto& parameter : json[0]["parameters"]) {
    EXPECT_FALSE(parameter["name"].get<std::string>().empty());
    EXPECT_FALSE(parameter["description"].get<std::string>().empty()) << parameter.dump();
    EXPECT_TRUE(parameter["required"].get<bool>() || parameter.contains("default"))
        << parameter.dump();
  }
}

TEST(CliPlugins, ParamsOfAnUnknownPluginIsAUsageErrorNamingTheKnownOnes) {
  const std::string command =
      std::string(std::getenv("STRATA_CLI")) + " plugins --params nosuch 2>&1";
  FILE* pipe = ::popen(command.c_str(), "r");
  std::string out;
  char buffer[4096];
  std::size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) out.append(buffer, n);
  const int status = ::pclose(pipe);
  EXPECT_EQ(WEXITSTATUS(status), 2) << out;
  EXPECT_NE(out.find("no plugin named 'nosuch'"), std::string::npos) << out;
  EXPECT_NE(out.find("grid"), std::string::npos) << out;
}

}  // namespace
