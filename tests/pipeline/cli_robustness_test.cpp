// Issue 11: `strata run` and `strata bench` as a careless user drives them (items 5, 6, 19).
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace {

namespace fs = std::filesystem;

struct TimedCliResult {
  int status = -1;
  std::string out;  ///< stdout, and stderr too when asked
  double elapsed_s = 0.0;
};

TimedCliResult run_strata(const std::string& arguments, bool with_stderr = false) {
  const std::string command = std::string(std::getenv("STRATA_CLI")) + " " + arguments +
                              (with_stderr ? " 2>&1" : " 2>/dev/null");
  const auto start = std::chrono::steady_clock::now();
  TimedCliResult result;
  FILE* pipe = ::popen(command.c_str(), "r");
  char buffer[4096];
  std::size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) result.out.append(buffer, n);
  const int status = ::pclose(pipe);
  result.elapsed_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

fs::path source_dir() {
  return fs::path(std::getenv("STRATA_SOURCE_DIR"));
}

std::string cleanup_world() {
  return (source_dir() / "worlds" / "cleanup.yaml").string();
}

/// A copy of the paper's world whose grounder is ibm2 with its model in a fresh folder, so the
/// first command trains it from the project's corpus.
fs::path ibm2_world(const std::string& name, int iterations) {
  const fs::path folder = fs::temp_directory_path() /
                          ("strata_cli_robustness_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(folder);
  fs::create_directories(folder);
  std::ifstream in(cleanup_world());
  std::stringstream text;
  text << in.rdbuf();
  std::string yaml = text.str();
  const std::string grounder =
      "single_rnn: {plugin: single_rnn, model: ../models/cleanup_single_rnn.model}";
  const std::size_t at = yaml.find(grounder);
  EXPECT_NE(at, std::string::npos) << "worlds/cleanup.yaml no longer declares its grounder so";
  yaml.replace(at, grounder.size(),
               "single_rnn: {plugin: ibm2, model: " + (folder / "ibm2.model").string() +
                   ", ibm1_iterations: " + std::to_string(iterations) +
                   ", ibm2_iterations: " + std::to_string(iterations) + "}");
  const std::string defaults = "grounder: lifted";
  const std::size_t default_at = yaml.find(defaults);
  EXPECT_NE(default_at, std::string::npos) << "worlds/cleanup.yaml's default grounder moved";
  if (default_at != std::string::npos)
    yaml.replace(default_at, defaults.size(), "grounder: single_rnn");
  std::ofstream(folder / "world.yaml") << yaml;
  return folder / "world.yaml";
}

/// A file holding `bytes`, for the shell to read (popen's shell has no $'...').
fs::path bytes_file(const std::string& name, const std::string& bytes) {
  const fs::path file =
      fs::temp_directory_path() / ("strata_cli_bytes_" + name + "_" + std::to_string(::getpid()));
  std::ofstream(file, std::ios::binary) << bytes;
  return file;
}

std::vector<nlohmann::json> json_lines(const std::string& out) {
  std::vector<nlohmann::json> lines;
  std::istringstream in(out);
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty()) lines.push_back(nlohmann::json::parse(line));
  }
  return lines;
}

// Item 5: invalid UTF-8 in a goal must not abort the JSON output.
TEST(CliRobustness, Item5InvalidUtf8InAGoalGivesAJsonAnswerNotAnAbort) {
  const fs::path goal = bytes_file("goal", "L2 \xff\xfe");
  const TimedCliResult result =
      run_strata("run " + cleanup_world() + " --json --goal \"$(cat " + goal.string() + ")\"");
  fs::remove(goal);
  EXPECT_EQ(result.status, 3) << result.out;  // refused: nothing executed
  const std::vector<nlohmann::json> lines = json_lines(result.out);
  ASSERT_EQ(lines.size(), 1u) << result.out;
  EXPECT_FALSE(lines[0]["reached"].get<bool>());
  EXPECT_NE(lines[0]["input"].get<std::string>().find("\xEF\xBF\xBD"), std::string::npos)
      << lines[0].dump();  // U+FFFD stands for each bad byte
}

// Item 5: on stdin, a bad line is answered and every later line is still run.
TEST(CliRobustness, Item5EveryStdinLineIsAnsweredAfterAnInvalidUtf8One) {
  const fs::path world = ibm2_world("stdin", 2);
  const TimedCliResult result = run_strata(
      "run " + world.string() + " --json --corpus " + (source_dir() / "corpus").string() + " < " +
      bytes_file("stdin",
                 "go to the red room\n\xff\xfe\x80 to the blue room\n"
                 "go to the green room\n")
          .string());
  const std::vector<nlohmann::json> lines = json_lines(result.out);
  ASSERT_EQ(lines.size(), 3u) << result.out;
  EXPECT_EQ(lines[0]["input"], "go to the red room");
  EXPECT_NE(lines[1]["input"].get<std::string>().find("\xEF\xBF\xBD"), std::string::npos);
  EXPECT_EQ(lines[2]["input"], "go to the green room");
  fs::remove_all(world.parent_path());
}

// Item 6: the flag is checked like the world's min_confidence key.
TEST(CliRobustness, Item6MinConfidenceOutsideZeroOneIsAUsageError) {
  for (const char* bad : {"nan", "-1", "1.5", "inf"}) {
    const TimedCliResult result =
        run_strata("run " + cleanup_world() +
                       " --goal 'L1 agentInRegion agent0 room1' --min-confidence " + bad,
                   true);
    EXPECT_EQ(result.status, 2) << bad << ": " << result.out;
    EXPECT_NE(result.out.find("--min-confidence: expected a probability in [0, 1]"),
              std::string::npos)
        << bad << ": " << result.out;
  }
  const TimedCliResult fine = run_strata(
      "run " + cleanup_world() + " --goal 'L1 agentInRegion agent0 room1' --min-confidence 0.5");
  EXPECT_EQ(fine.status, 0) << fine.out;
}

// Item 6: an empty command is bad usage (exit 2), said as such.
TEST(CliRobustness, Item6EmptyCommandIsAUsageError) {
  for (const char* flag : {"--command", "--goal"}) {
    const TimedCliResult result = run_strata("run " + cleanup_world() + " " + flag + " ''", true);
    EXPECT_EQ(result.status, 2) << flag << ": " << result.out;
    EXPECT_NE(result.out.find(std::string(flag) + " is empty"), std::string::npos)
        << flag << ": " << result.out;
  }
}

// Item 19: `strata bench` lists the benchmarks it says it lists.
TEST(CliRobustness, Item19BenchAloneListsTheBenchmarks) {
  const TimedCliResult result = run_strata("bench");
  EXPECT_EQ(result.status, 0) << result.out;
  for (const char* bench : {"planning", "grounding", "sim"}) {
    EXPECT_NE(result.out.find("  " + std::string(bench) + " "), std::string::npos) << bench << "\n"
                                                                                   << result.out;
  }
  const TimedCliResult unknown = run_strata("bench nosuch", true);
  EXPECT_EQ(unknown.status, 2);
  EXPECT_NE(unknown.out.find("unknown benchmark 'nosuch'"), std::string::npos) << unknown.out;
  EXPECT_NE(unknown.out.find("planning"), std::string::npos) << unknown.out;
}

// Item 19: the command's wall time is the command's, not the grounder's training.
TEST(CliRobustness, Item19WallTimeExcludesTrainingTheGrounder) {
  // 1000 EM iterations (the most the plugin takes): training takes 0.09 s on a fast host and a
  // few tenths on a slow one, the command a millisecond.
  const fs::path world = ibm2_world("wall", 1000);
  const std::string arguments = "run " + world.string() + " --json --corpus " +
                                (source_dir() / "corpus").string() +
                                " --command 'go to the red room'";
  const TimedCliResult trained = run_strata(arguments);
  ASSERT_TRUE(fs::exists(world.parent_path() / "ibm2.model")) << "the run trained nothing";
  const TimedCliResult cached = run_strata(arguments);
  const std::vector<nlohmann::json> trained_lines = json_lines(trained.out);
  const std::vector<nlohmann::json> cached_lines = json_lines(cached.out);
  ASSERT_EQ(trained_lines.size(), 1u) << trained.out;
  ASSERT_EQ(cached_lines.size(), 1u) << cached.out;
  const double trained_wall_s = trained_lines[0]["wall_s"].get<double>();
  const double cached_wall_s = cached_lines[0]["wall_s"].get<double>();
  EXPECT_GT(trained.elapsed_s - cached.elapsed_s, 0.06) << "training took no time to speak of";
  EXPECT_LT(trained_wall_s, cached_wall_s + 0.03)
      << "the command's wall time with training " << trained_wall_s << " s, without "
      << cached_wall_s << " s";
  fs::remove_all(world.parent_path());
}

}  // namespace
