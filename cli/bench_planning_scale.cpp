// `strata bench planning --scale`: plans far agent, block and conjunctive goals (and, with one
// block, the agent and the block to every room) in buildings of 4..400 rooms with AMDP and
// BASE; prints time, backups, length and reached per goal, the log-log growth slope of each
// planner's time in the number of rooms, and a PNG chart of time against rooms.
#include "bench_planning_scale.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "strata/domain/cleanup_domain.hpp"
#include "strata/evaluation/box_plot.hpp"
#include "strata/evaluation/statistics.hpp"
#include "strata/planner.hpp"
#include "strata/runtime/building_world.hpp"
#include "strata/runtime/plugin_loader.hpp"
#include "strata/runtime/world_config.hpp"
#include "strata/stopwatch.hpp"

namespace strata::cli {
namespace {

struct ScaleResult {
  int rooms = 0;
  int blocks = 0;
  std::string kind;  // agent_far, block_far, conjunction, agent_room, block_room
  std::string planner;
  std::string goal;
  double ms = 0.0;
  std::int64_t backups = 0;
  int steps = 0;
  bool reached = false;
  int lower_bound = -1;  // agent goals: breadth-first steps on the grid ignoring blocks
  std::string failure;
};

GoalAtom region_atom(const WorldMap& map, const std::string& object, const std::string& room) {
  GoalAtom atom;
  atom.predicate = object == map.agent.name ? Predicate::kAgentInRegion : Predicate::kBlockInRegion;
  atom.object = object;
  atom.region = room;
  return atom;
}

// Fewest moves of the agent alone into `room` (blocks ignored: a lower bound on any plan).
int walking_distance(const CleanupHierarchy& hierarchy, const WorldState& start, int room) {
  const WorldMap& map = hierarchy.map();
  std::vector<int> distance(static_cast<std::size_t>(map.width * map.height), -1);
  std::deque<std::pair<int, int>> frontier{{start.agent.x, start.agent.y}};
  distance[start.agent.y * map.width + start.agent.x] = 0;
  while (!frontier.empty()) {
    const auto [x, y] = frontier.front();
    frontier.pop_front();
    const int here = distance[y * map.width + x];
    if (hierarchy.room_of(x, y) == room) return here;
    const int dx[4] = {0, 0, 1, -1};
    const int dy[4] = {1, -1, 0, 0};
    for (int d = 0; d < 4; ++d) {
      const int nx = x + dx[d];
      const int ny = y + dy[d];
      if (hierarchy.is_wall(nx, ny) || distance[ny * map.width + nx] >= 0) continue;
      distance[ny * map.width + nx] = here + 1;
      frontier.emplace_back(nx, ny);
    }
  }
  return -1;
}

class ScaleBench {
 public:
  ScaleBench(int trials, bool cpu_clock) : trials_(trials), cpu_clock_(cpu_clock) {}

  void measure_building(int side, int blocks, bool every_room, bool with_base) {
    BuildingOptions options;
    options.rows = side;
    options.cols = side;
    options.blocks = blocks;
    PluginLoader loader;
    const WorldConfig config =
        parse_world_config(building_world_yaml(options), "building", &loader);
    const CleanupHierarchy hierarchy(config.map, ActionSet::kCardinal);
    const WorldState start = initial_state(config.map);
    PluginContext context;
    context.map = &config.map;
    context.make_planner = [&](const std::string& plugin,
                               const std::map<std::string, ParameterValue>& parameters) {
      return loader.instantiate_as<Planner>(PluginKind::kPlanner, plugin, parameters, context);
    };
    const auto make = [&](const std::string& id) {
      const PluginInstanceConfig& instance = config.instance(PluginKind::kPlanner, id);
      return loader.instantiate_as<Planner>(PluginKind::kPlanner, instance.plugin,
                                            require_validated(config, instance, loader), context);
    };
    const auto amdp = make("amdp");
    const auto base = make("base");
    const WorldMap& map = config.map;
    const int rooms = static_cast<int>(map.rooms.size());
    const std::string& far = map.rooms.back().name;
    std::vector<std::pair<std::string, Goal>> goals;
    if (blocks == 1) {
      goals.emplace_back("agent_far", Goal{Level::kL2, {region_atom(map, map.agent.name, far)}});
      goals.emplace_back("block_far",
                         Goal{Level::kL2, {region_atom(map, map.blocks[0].name, far)}});
    } else {
      Goal conjunction{Level::kL2, {region_atom(map, map.agent.name, far)}};
      for (int b = 0; b < blocks; ++b) {
        conjunction.atoms.push_back(
            region_atom(map, map.blocks[b].name, map.rooms[rooms - 1 - b].name));
      }
      goals.emplace_back("conjunction", conjunction);
    }
    for (const auto& [kind, goal] : goals) {
      run(hierarchy, start, *amdp, "amdp", kind, goal, rooms, blocks);
      if (with_base) run(hierarchy, start, *base, "base", kind, goal, rooms, blocks);
    }
    if (!every_room) return;
    for (int room = 0; room < rooms; ++room) {
      for (const std::string& object : {map.agent.name, map.blocks[0].name}) {
        const Goal goal{Level::kL2, {region_atom(map, object, map.rooms[room].name)}};
        const std::string kind = object == map.agent.name ? "agent_room" : "block_room";
        ScaleResult& result = run(hierarchy, start, *amdp, "amdp", kind, goal, rooms, blocks);
        if (object == map.agent.name) result.lower_bound = walking_distance(hierarchy, start, room);
      }
    }
  }

  const std::vector<ScaleResult>& results() const { return results_; }

 private:
  ScaleResult& run(const CleanupHierarchy& hierarchy, const WorldState& start, Planner& planner,
                   const std::string& id, const std::string& kind, const Goal& goal, int rooms,
                   int blocks) {
    const PlanningProblem problem{&hierarchy, goal, start, {}};
    std::vector<double> times;
    Plan plan;
    for (int trial = 0; trial < trials_; ++trial) {
      const double cpu_started = thread_cpu_seconds();
      const auto started = std::chrono::steady_clock::now();
      plan = planner.plan(problem);
      times.push_back(cpu_clock_ ? 1e3 * (thread_cpu_seconds() - cpu_started)
                                 : milliseconds_since(started));
      if (id == "base") break;  // seconds a plan on large maps: once is enough
    }
    ScaleResult result;
    result.rooms = rooms;
    result.blocks = blocks;
    result.kind = kind;
    result.planner = id;
    result.goal = to_string(goal);
    result.ms = median(times);
    result.backups = plan.stats.bellman_updates;
    result.steps = static_cast<int>(plan.steps.size());
    result.reached = plan.solved;
    if (!plan.solved) result.failure = to_string(plan.failure.kind) + ": " + plan.failure.detail;
    results_.push_back(result);
    return results_.back();
  }

  int trials_;
  bool cpu_clock_;
  std::vector<ScaleResult> results_;
};

// Least-squares slope of log(time) on log(rooms).
double log_log_slope(const std::vector<std::pair<double, double>>& rooms_and_ms) {
  if (rooms_and_ms.size() < 2) return std::nan("");
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (const auto& [rooms, ms] : rooms_and_ms) {
    const double x = std::log(rooms);
    const double y = std::log(std::max(ms, 1e-6));
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
  }
  const double n = static_cast<double>(rooms_and_ms.size());
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

std::vector<int> parse_room_counts(const std::string& text) {
  std::vector<int> sides;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ',')) {
    const int rooms = std::atoi(item.c_str());
    const int side = static_cast<int>(std::lround(std::sqrt(rooms)));
    if (rooms < 1 || side * side != rooms || side > 20) {
      throw UsageError{"--rooms takes square room counts up to 400 (4,16,...), not '" + item + "'"};
    }
    sides.push_back(side);
  }
  return sides;
}

}  // namespace

int run_bench_planning_scale(const Arguments& arguments) {
  const std::vector<int> sides = parse_room_counts(arguments.value("--rooms", "4,16,36,64,100"));
  const long long trials = arguments.integer("--trials", 5);
  if (trials < 1) throw UsageError{"--trials must be at least 1"};
  const long long max_blocks = arguments.integer("--blocks", 3);
  if (max_blocks < 1 || max_blocks > 3) throw UsageError{"--blocks must be 1, 2 or 3"};
  const std::string png_file = arguments.value("--png");
  if (!png_file.empty() && !box_plot_available()) throw UsageError{"--png needs OpenCV"};
  const bool cpu_clock = arguments.value("--clock", "wall") == "cpu";

  ScaleBench bench(static_cast<int>(trials), cpu_clock);
  for (const int side : sides) {
    const bool base_affordable = side * side <= 100;
    for (int blocks = 1; blocks <= max_blocks; ++blocks) {
      std::cerr << "planning in " << side * side << " rooms, " << blocks << " block(s)\n";
      bench.measure_building(side, blocks, blocks == 1, base_affordable);
    }
  }
  const std::vector<ScaleResult>& results = bench.results();

  // Per size: AMDP's p50/p90 over the every-room goals, its length over the walking bound.
  std::map<int, std::vector<double>> amdp_times;
  std::map<int, std::vector<double>> base_times;
  std::map<int, std::pair<double, int>> length_ratio;
  std::map<int, int> amdp_missed;
  for (const ScaleResult& r : results) {
    if (r.planner == "amdp" && r.blocks == 1) {
      amdp_times[r.rooms].push_back(r.ms);
      if (!r.reached) ++amdp_missed[r.rooms];
      if (r.reached && r.lower_bound > 0) {
        length_ratio[r.rooms].first += static_cast<double>(r.steps) / r.lower_bound;
        ++length_ratio[r.rooms].second;
      }
    }
    if (r.planner == "base" && r.blocks == 1 && r.kind == "agent_far" && r.reached) {
      base_times[r.rooms].push_back(r.ms);
    }
  }
  std::vector<std::pair<double, double>> amdp_growth;
  std::vector<std::pair<double, double>> base_growth;
  for (const auto& [rooms, times] : amdp_times) amdp_growth.emplace_back(rooms, median(times));
  for (const auto& [rooms, times] : base_times) base_growth.emplace_back(rooms, median(times));
  const double amdp_slope = log_log_slope(amdp_growth);
  const double base_slope = log_log_slope(base_growth);

  if (arguments.has("--json")) {
    nlohmann::json out;
    for (const ScaleResult& r : results) {
      out["results"].push_back({{"rooms", r.rooms},
                                {"blocks", r.blocks},
                                {"kind", r.kind},
                                {"planner", r.planner},
                                {"goal", r.goal},
                                {"ms", r.ms},
                                {"backups", r.backups},
                                {"steps", r.steps},
                                {"reached", r.reached},
                                {"walking_bound", r.lower_bound},
                                {"failure", r.failure}});
    }
    for (const auto& [rooms, times] : amdp_times) {
      out["summary"][std::to_string(rooms)] = {
          {"amdp_p50_ms", percentile(times, 50)},
          {"amdp_p90_ms", percentile(times, 90)},
          {"amdp_missed", amdp_missed[rooms]},
          {"length_over_walking_bound", length_ratio[rooms].second > 0
                                            ? length_ratio[rooms].first / length_ratio[rooms].second
                                            : 0.0}};
    }
    out["amdp_log_log_slope"] = amdp_slope;
    out["base_log_log_slope"] = base_slope;
    std::cout << out.dump(2) << "\n";
  } else {
    std::printf("%6s %6s %-12s %-5s %10s %10s %6s %-7s %s\n", "rooms", "blocks", "goal", "plan",
                "ms", "backups", "steps", "reached", "failure");
    for (const ScaleResult& r : results) {
      if (r.kind == "agent_room" || r.kind == "block_room") continue;
      std::printf("%6d %6d %-12s %-5s %10.3f %10lld %6d %-7s %s\n", r.rooms, r.blocks,
                  r.kind.c_str(), r.planner.c_str(), r.ms, static_cast<long long>(r.backups),
                  r.steps, r.reached ? "yes" : "NO", r.failure.c_str());
    }
    std::printf("\nevery agent and block goal to every room, 1 block (AMDP):\n");
    std::printf("%6s %8s %10s %10s %8s %s\n", "rooms", "goals", "p50 ms", "p90 ms", "missed",
                "length / walking bound (mean)");
    for (const auto& [rooms, times] : amdp_times) {
      const auto& [sum, count] = length_ratio[rooms];
      std::printf("%6d %8zu %10.3f %10.3f %8d %.3f\n", rooms, times.size(), percentile(times, 50),
                  percentile(times, 90), amdp_missed[rooms], count > 0 ? sum / count : 0.0);
    }
    std::printf(
        "\nlog-log slope of time in rooms: AMDP %.2f (median over every-room goals), "
        "BASE %.2f (agent to the far room)\n",
        amdp_slope, base_slope);
  }
  if (!png_file.empty()) {
    std::vector<BoxPlotSeries> series;
    for (const auto& [rooms, times] : amdp_times) {
      series.push_back({"AMDP " + std::to_string(rooms), times});
    }
    for (const auto& [rooms, times] : base_times) {
      series.push_back({"BASE " + std::to_string(rooms), times});
    }
    BoxPlotOptions options;
    options.title = "plan time against rooms (" + std::string(cpu_clock ? "CPU" : "wall") + ")";
    options.y_label = "ms (log scale)";
    options.log_scale = true;
    for (auto& s : series) {
      for (double& v : s.values) v = std::max(v, 1e-4);
    }
    write_box_plot_png(png_file, series, options);
    std::cerr << "chart: " << png_file << "\n";
  }
  int missed = 0;
  for (const ScaleResult& r : results) missed += (r.planner == "amdp" && !r.reached) ? 1 : 0;
  return missed == 0 ? 0 : 1;
}

}  // namespace strata::cli
