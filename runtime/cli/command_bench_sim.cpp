// `strata bench sim [WORLD]`: the physics body end to end on every attested goal of the paper's
// corpus: real-time factor, wall time per task, primitive success and end-pose error, goals
// reached.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli_command.hpp"
#include "strata/runtime/session.hpp"

namespace strata::cli {
namespace {

// The 22 (level, goal) pairs attested in the paper's corpus (grounders-and-data.md §1.2), in the
// domain's vocabulary; agent-only goals are navigation, the rest move the block.
const std::vector<std::string> kAttestedGoals = {
    "L0 goNorth",
    "L0 goSouth",
    "L0 goEast",
    "L0 goWest",
    "L0 agentInRoom agent0 roomIsRed",
    "L0 agentInRoom agent0 roomIsGreen",
    "L0 blockInRoom block0 roomIsBlue",
    "L0 blockInRoom block0 roomIsGreen",
    "L0 agentInRoom agent0 roomIsGreen blockInRoom block0 roomIsBlue",
    "L0 agentInRoom agent0 roomIsBlue blockInRoom block0 roomIsGreen",
    "L1 agentInRegion agent0 roomIsRed",
    "L1 agentInRegion agent0 roomIsGreen",
    "L1 blockInRegion block0 roomIsBlue",
    "L1 blockInRegion block0 roomIsGreen",
    "L1 agentInRegion agent0 roomIsGreen blockInRegion block0 roomIsBlue",
    "L1 agentInRegion agent0 roomIsBlue blockInRegion block0 roomIsGreen",
    "L2 agentInRegion agent0 roomIsRed",
    "L2 agentInRegion agent0 roomIsGreen",
    "L2 blockInRegion block0 roomIsBlue",
    "L2 blockInRegion block0 roomIsGreen",
    "L2 agentInRegion agent0 roomIsGreen blockInRegion block0 roomIsBlue",
    "L2 agentInRegion agent0 roomIsBlue blockInRegion block0 roomIsGreen"};
const std::string kHeadlineGoal = "L2 blockInRegion block0 roomIsBlue";

const char* kUsage =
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

double percentile(std::vector<double> values, double fraction) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const double position = fraction * (values.size() - 1);
  const std::size_t below = static_cast<std::size_t>(position);
  const std::size_t above = std::min(below + 1, values.size() - 1);
  return values[below] + (position - below) * (values[above] - values[below]);
}

int run_bench_sim(const std::vector<std::string>& args) {
  const Arguments arguments(args, {"--trials", "--noise", "--planner", "--body"}, {"--json"});
  if (arguments.positionals().size() > 1) throw UsageError{"at most one world file"};
  const std::string world = arguments.positionals().empty() ? "worlds/cleanup_turtlebot.yaml"
                                                            : arguments.positionals()[0];
  const long long trials = arguments.integer("--trials", 1);
  if (trials < 1) throw UsageError{"--trials must be at least 1"};
  const bool json_output = arguments.has("--json");

  std::vector<TaskResult> results;
  std::string body_id;
  for (long long trial = 0; trial < trials; ++trial) {
    SessionOptions options;
    options.body_id = arguments.value("--body");
    options.train_missing_model = false;  // goals only: no grounder needed
    options.body_overrides["seed"] = ParameterValue(static_cast<std::int64_t>(trial));
    if (arguments.has("--noise"))
      options.body_overrides["odometry_noise"] = ParameterValue(arguments.number("--noise", 0.0));
    const std::unique_ptr<Session> session = Session::open(world, options);
    for (const std::string& goal : kAttestedGoals) {
      session->reset();
      RunRequest request;
      request.goal = goal;
      request.planner_id = arguments.value("--planner");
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
      body_id = report.body_id;
      results.push_back(result);
      if (!json_output) {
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

  double body_cpu_s = 0.0;
  double sim_s = 0.0, body_wall_s = 0.0, primitives = 0.0, within = 0.0, error_sum = 0.0,
         error_max = 0.0;
  double heading_max = 0.0, succeeded_total = 0.0;
  int navigation = 0, navigation_reached = 0, blocks = 0, blocks_reached = 0;
  std::vector<double> walls, headline_walls;
  for (const TaskResult& result : results) {
    sim_s += value_or(result.telemetry, "sim_s");
    body_wall_s += value_or(result.telemetry, "wall_s");
    body_cpu_s += value_or(result.telemetry, "cpu_s");
    const double task_primitives = value_or(result.telemetry, "primitives");
    primitives += task_primitives;
    within += value_or(result.telemetry, "primitives_within_tolerance");
    const double succeeded = task_primitives - value_or(result.telemetry, "primitive_failures");
    error_sum += value_or(result.telemetry, "end_position_error_mean_m") * succeeded;
    succeeded_total += succeeded;
    error_max = std::max(error_max, value_or(result.telemetry, "end_position_error_max_m"));
    heading_max = std::max(heading_max, value_or(result.telemetry, "end_heading_error_max_rad"));
    walls.push_back(result.wall_s);
    if (result.goal == kHeadlineGoal) headline_walls.push_back(result.wall_s);
    if (is_block_goal(result.goal)) {
      ++blocks;
      blocks_reached += result.reached ? 1 : 0;
    } else {
      ++navigation;
      navigation_reached += result.reached ? 1 : 0;
    }
  }
  const double mean_error = succeeded_total > 0.0 ? error_sum / succeeded_total : 0.0;
  const double real_time_factor = body_wall_s > 0.0 ? sim_s / body_wall_s : 0.0;
  const double primitive_rate = primitives > 0.0 ? within / primitives : 0.0;
  const double navigation_rate =
      navigation > 0 ? static_cast<double>(navigation_reached) / navigation : 0.0;
  const double block_rate = blocks > 0 ? static_cast<double>(blocks_reached) / blocks : 0.0;
  const double headline_wall = headline_walls.empty() ? 0.0 : percentile(headline_walls, 1.0);
  const bool floors_met = real_time_factor >= 100.0 && !headline_walls.empty() &&
                          headline_wall <= 5.0 && primitive_rate >= 0.99 &&
                          navigation_rate == 1.0 && block_rate >= 0.95;

  if (json_output) {
    nlohmann::json json;
    json["world"] = world;
    json["body"] = body_id;
    json["trials"] = trials;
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
    json["summary"] = {{"sim_s", sim_s},
                       {"body_wall_s", body_wall_s},
                       {"real_time_factor", real_time_factor},
                       {"body_cpu_s", body_cpu_s},
                       {"cpu_real_time_factor", body_cpu_s > 0.0 ? sim_s / body_cpu_s : 0.0},
                       {"task_wall_s_p50", percentile(walls, 0.5)},
                       {"task_wall_s_max", percentile(walls, 1.0)},
                       {"headline_goal", kHeadlineGoal},
                       {"headline_wall_s_max", headline_wall},
                       {"primitives", primitives},
                       {"primitive_within_tolerance_rate", primitive_rate},
                       {"end_position_error_mean_m", mean_error},
                       {"end_position_error_max_m", error_max},
                       {"end_heading_error_max_rad", heading_max},
                       {"navigation_reached_rate", navigation_rate},
                       {"block_reached_rate", block_rate},
                       {"floors_met", floors_met}};
    std::cout << json.dump(2) << "\n";
  } else {
    std::printf("\nbody %s, %lld trial(s) of %zu goals\n", body_id.c_str(), trials,
                kAttestedGoals.size());
    std::printf(
        "  simulated %.1f s in %.3f s of body wall time: real-time factor %.0fx   (floor >= "
        "100x)\n",
        sim_s, body_wall_s, real_time_factor);
    if (body_cpu_s > 0.0) {
      std::printf(
          "  CPU time of the body's thread %.3f s: %.0fx real time (wall time also counts other "
          "processes' load)\n",
          body_cpu_s, sim_s / body_cpu_s);
    }
    std::printf("  wall time per task (plan + execute): p50 %.3f s, max %.3f s\n",
                percentile(walls, 0.5), percentile(walls, 1.0));
    std::printf("  '%s': %.3f s wall (worst trial)   (floor <= 5 s)\n", kHeadlineGoal.c_str(),
                headline_wall);
    std::printf("  primitives within tolerance: %.0f / %.0f = %.2f %%   (floor >= 99 %%)\n", within,
                primitives, 100.0 * primitive_rate);
    std::printf("  end-pose error: mean %.4f m, max %.4f m, max heading %.4f rad\n", mean_error,
                error_max, heading_max);
    std::printf("  navigation goals reached: %d / %d = %.0f %%   (floor 100 %%)\n",
                navigation_reached, navigation, 100.0 * navigation_rate);
    std::printf("  block goals reached: %d / %d = %.1f %%   (floor >= 95 %%)\n", blocks_reached,
                blocks, 100.0 * block_rate);
    std::printf("  floors %s\n", floors_met ? "met" : "NOT met");
  }
  return floors_met ? 0 : 1;
}

const BenchRegistration registration(
    "sim", Command{"physics body: real-time factor, task wall time, primitive "
                   "success, end-pose error, goals reached",
                   kUsage, run_bench_sim});

}  // namespace
}  // namespace strata::cli
