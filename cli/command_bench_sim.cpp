// `strata bench sim [WORLD]`: the physics body end to end on every attested goal of the paper's
// corpus: real-time factor, wall time per task, primitive success and end-pose error, goals
// reached.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>

#include "attested_goals.hpp"
#include "cli_command.hpp"
#include "strata/evaluation/statistics.hpp"
#include "strata/runtime/session.hpp"

namespace strata::cli {
namespace {

const std::vector<std::string>& kAttestedGoals = attested_goals();
const std::string kHeadlineGoal = "L2 blockInRegion block0 roomIsBlue";

const char* kBenchSimUsage =
    "usage: strata bench sim [WORLD] [--trials N] [--noise X] [--planner ID] [--body ID] [--json]\n"
    "  WORLD         world file (default worlds/cleanup_turtlebot.yaml)\n"
    "  --trials N    runs of every goal (default 1; trial t uses body seed t)\n"
    "  --noise X     odometry noise of the body (relative std. dev. per wheel increment)\n"
    "  --planner ID  planner instance (default: the world's)\n"
    "  --body ID     body instance (default: the world's)\n"
    "  --json        machine-readable output\n"
    "Floors: real-time factor >= 100, 'L2 block0 to the blue room' <= 5 s wall, primitives >= 99 "
    "%\n"
    "within tolerance, navigation goals 100 % and block goals >= 95 % reached.";

bool is_block_goal(const std::string& goal) {
  return goal.find("block0") != std::string::npos;
}

double value_or(const std::map<std::string, double>& figures, const std::string& key) {
  const auto it = figures.find(key);
  return it == figures.end() ? 0.0 : it->second;
}

struct TaskResult {
  std::string goal;
  int trial = 0;
  bool reached = false;
  std::string failure;
  int steps = 0;
  int replans = 0;
  double wall_s = 0.0;  // plan + execute
  std::map<std::string, double> telemetry;
  BodyPose final_pose;
};

struct SimBenchOptions {
  std::string world;
  long long trials = 1;
  bool json_output = false;
  std::string body_id;
  std::string planner_id;
  std::optional<double> noise;
};

SimBenchOptions parse_options(const std::vector<std::string>& args) {
  const Arguments arguments(args, {"--trials", "--noise", "--planner", "--body"}, {"--json"});
  if (arguments.positionals().size() > 1) throw UsageError{"at most one world file"};
  SimBenchOptions options;
  options.world = arguments.positionals().empty() ? "worlds/cleanup_turtlebot.yaml"
                                                  : arguments.positionals()[0];
  options.trials = arguments.integer("--trials", 1);
  if (options.trials < 1) throw UsageError{"--trials must be at least 1"};
  options.json_output = arguments.has("--json");
  options.body_id = arguments.value("--body");
  options.planner_id = arguments.value("--planner");
  if (arguments.has("--noise")) options.noise = arguments.number("--noise", 0.0);
  return options;
}

// Runs every attested goal once per trial (trial t with body seed t); prints a line per task
// unless the output is JSON. `body_id` is set to the body instance that ran.
std::vector<TaskResult> run_tasks(const SimBenchOptions& options, std::string* body_id) {
  std::vector<TaskResult> results;
  for (long long trial = 0; trial < options.trials; ++trial) {
    SessionOptions session_options;
    session_options.body_id = options.body_id;
    session_options.train_missing_model = false;  // goals only: no grounder needed
    session_options.body_overrides["seed"] = ParameterValue(static_cast<std::int64_t>(trial));
    if (options.noise)
      session_options.body_overrides["odometry_noise"] = ParameterValue(*options.noise);
    const std::unique_ptr<Session> session = Session::open(options.world, session_options);
    for (const std::string& goal : kAttestedGoals) {
      session->reset();
      RunRequest request;
      request.goal = goal;
      request.planner_id = options.planner_id;
      const auto start = std::chrono::steady_clock::now();
      const RunReport report = session->run(request);
      TaskResult result;
      result.goal = goal;
      result.trial = static_cast<int>(trial);
      result.reached = report.reached();
      result.failure = report.failure();
      result.steps = report.steps();
      result.replans = report.replans();
      result.wall_s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      result.telemetry = report.telemetry;
      result.final_pose = report.final_pose;
      *body_id = report.body_id;
      results.push_back(result);
      if (!options.json_output) {
        std::printf("%-66s %-3s steps %3d  sim %6.1f s  wall %6.3f s  prim %3.0f/%3.0f%s%s\n",
                    goal.c_str(), result.reached ? "ok" : "NO", result.steps,
                    value_or(result.telemetry, "sim_s"), result.wall_s,
                    value_or(result.telemetry, "primitives_within_tolerance"),
                    value_or(result.telemetry, "primitives"), result.reached ? "" : "  ",
                    result.reached ? "" : result.failure.c_str());
        std::fflush(stdout);
      }
    }
  }
  return results;
}

// The figures over all tasks, and whether they meet the floors.
struct SimSummary {
  double sim_s = 0.0;
  double body_wall_s = 0.0;
  double body_cpu_s = 0.0;
  double primitives = 0.0;
  double within = 0.0;
  double mean_error = 0.0;
  double error_max = 0.0;
  double heading_max = 0.0;
  int navigation = 0;
  int navigation_reached = 0;
  int blocks = 0;
  int blocks_reached = 0;
  double task_wall_p50 = 0.0;
  double task_wall_max = 0.0;
  double headline_wall = 0.0;  // worst trial of kHeadlineGoal
  double real_time_factor = 0.0;
  double primitive_rate = 0.0;
  double navigation_rate = 0.0;
  double block_rate = 0.0;
  bool floors_met = false;
};

SimSummary summarise(const std::vector<TaskResult>& results) {
  SimSummary summary;
  double error_sum = 0.0;
  double succeeded_total = 0.0;
  std::vector<double> walls, headline_walls;
  for (const TaskResult& result : results) {
    summary.sim_s += value_or(result.telemetry, "sim_s");
    summary.body_wall_s += value_or(result.telemetry, "wall_s");
    summary.body_cpu_s += value_or(result.telemetry, "cpu_s");
    const double task_primitives = value_or(result.telemetry, "primitives");
    summary.primitives += task_primitives;
    summary.within += value_or(result.telemetry, "primitives_within_tolerance");
    const double succeeded = task_primitives - value_or(result.telemetry, "primitive_failures");
    error_sum += value_or(result.telemetry, "end_position_error_mean_m") * succeeded;
    succeeded_total += succeeded;
    summary.error_max =
        std::max(summary.error_max, value_or(result.telemetry, "end_position_error_max_m"));
    summary.heading_max =
        std::max(summary.heading_max, value_or(result.telemetry, "end_heading_error_max_rad"));
    walls.push_back(result.wall_s);
    if (result.goal == kHeadlineGoal) headline_walls.push_back(result.wall_s);
    if (is_block_goal(result.goal)) {
      ++summary.blocks;
      summary.blocks_reached += result.reached ? 1 : 0;
    } else {
      ++summary.navigation;
      summary.navigation_reached += result.reached ? 1 : 0;
    }
  }
  summary.mean_error = succeeded_total > 0.0 ? error_sum / succeeded_total : 0.0;
  summary.real_time_factor = summary.body_wall_s > 0.0 ? summary.sim_s / summary.body_wall_s : 0.0;
  summary.primitive_rate = summary.primitives > 0.0 ? summary.within / summary.primitives : 0.0;
  summary.navigation_rate =
      summary.navigation > 0 ? static_cast<double>(summary.navigation_reached) / summary.navigation
                             : 0.0;
  summary.block_rate =
      summary.blocks > 0 ? static_cast<double>(summary.blocks_reached) / summary.blocks : 0.0;
  summary.task_wall_p50 = walls.empty() ? 0.0 : percentile(walls, 50);
  summary.task_wall_max = walls.empty() ? 0.0 : percentile(walls, 100);
  summary.headline_wall = headline_walls.empty() ? 0.0 : percentile(headline_walls, 100);
  summary.floors_met = summary.real_time_factor >= 100.0 && !headline_walls.empty() &&
                       summary.headline_wall <= 5.0 && summary.primitive_rate >= 0.99 &&
                       summary.navigation_rate == 1.0 && summary.block_rate >= 0.95;
  return summary;
}

nlohmann::json sim_json(const SimBenchOptions& options, const std::string& body_id,
                        const std::vector<TaskResult>& results, const SimSummary& summary) {
  nlohmann::json json;
  json["world"] = options.world;
  json["body"] = body_id;
  json["trials"] = options.trials;
  json["tasks"] = nlohmann::json::array();
  for (const TaskResult& result : results) {
    json["tasks"].push_back({{"goal", result.goal},
                             {"trial", result.trial},
                             {"reached", result.reached},
                             {"failure", result.failure},
                             {"steps", result.steps},
                             {"replans", result.replans},
                             {"wall_s", result.wall_s},
                             {"telemetry", result.telemetry},
                             {"final_pose",
                              {{"x_m", result.final_pose.x_m},
                               {"y_m", result.final_pose.y_m},
                               {"yaw_rad", result.final_pose.yaw_rad}}}});
  }
  json["summary"] = {
      {"sim_s", summary.sim_s},
      {"body_wall_s", summary.body_wall_s},
      {"real_time_factor", summary.real_time_factor},
      {"body_cpu_s", summary.body_cpu_s},
      {"cpu_real_time_factor", summary.body_cpu_s > 0.0 ? summary.sim_s / summary.body_cpu_s : 0.0},
      {"task_wall_s_p50", summary.task_wall_p50},
      {"task_wall_s_max", summary.task_wall_max},
      {"headline_goal", kHeadlineGoal},
      {"headline_wall_s_max", summary.headline_wall},
      {"primitives", summary.primitives},
      {"primitive_within_tolerance_rate", summary.primitive_rate},
      {"end_position_error_mean_m", summary.mean_error},
      {"end_position_error_max_m", summary.error_max},
      {"end_heading_error_max_rad", summary.heading_max},
      {"navigation_reached_rate", summary.navigation_rate},
      {"block_reached_rate", summary.block_rate},
      {"floors_met", summary.floors_met}};
  return json;
}

void print_summary(const SimBenchOptions& options, const std::string& body_id,
                   const SimSummary& summary) {
  std::printf("\nbody %s, %lld trial(s) of %zu goals\n", body_id.c_str(), options.trials,
              kAttestedGoals.size());
  std::printf(
      "  simulated %.1f s in %.3f s of body wall time: real-time factor %.0fx   (floor >= "
      "100x)\n",
      summary.sim_s, summary.body_wall_s, summary.real_time_factor);
  if (summary.body_cpu_s > 0.0) {
    std::printf(
        "  CPU time of the body's thread %.3f s: %.0fx real time (wall time also counts other "
        "processes' load)\n",
        summary.body_cpu_s, summary.sim_s / summary.body_cpu_s);
  }
  std::printf("  wall time per task (plan + execute): p50 %.3f s, max %.3f s\n",
              summary.task_wall_p50, summary.task_wall_max);
  std::printf("  '%s': %.3f s wall (worst trial)   (floor <= 5 s)\n", kHeadlineGoal.c_str(),
              summary.headline_wall);
  std::printf("  primitives within tolerance: %.0f / %.0f = %.2f %%   (floor >= 99 %%)\n",
              summary.within, summary.primitives, 100.0 * summary.primitive_rate);
  std::printf("  end-pose error: mean %.4f m, max %.4f m, max heading %.4f rad\n",
              summary.mean_error, summary.error_max, summary.heading_max);
  std::printf("  navigation goals reached: %d / %d = %.0f %%   (floor 100 %%)\n",
              summary.navigation_reached, summary.navigation, 100.0 * summary.navigation_rate);
  std::printf("  block goals reached: %d / %d = %.1f %%   (floor >= 95 %%)\n",
              summary.blocks_reached, summary.blocks, 100.0 * summary.block_rate);
  std::printf("  floors %s\n", summary.floors_met ? "met" : "NOT met");
}

int run_bench_sim(const std::vector<std::string>& args) {
  const SimBenchOptions options = parse_options(args);
  std::string body_id;
  const std::vector<TaskResult> results = run_tasks(options, &body_id);
  const SimSummary summary = summarise(results);
  if (options.json_output) {
    std::cout << sim_json(options, body_id, results, summary).dump(2) << "\n";
  } else {
    print_summary(options, body_id, summary);
  }
  return summary.floors_met ? 0 : 1;
}

const BenchRegistration bench_sim_registration(
    "sim", Command{"physics body: real-time factor, task wall time, primitive "
                   "success, end-pose error, goals reached",
                   kBenchSimUsage, run_bench_sim});

}  // namespace
}  // namespace strata::cli
