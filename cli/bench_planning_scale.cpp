// `strata bench planning --scale`: plans far agent, block and conjunctive goals (and, with one
// block, the agent and the block to every room) in buildings of 4..400 rooms with AMDP and
// BASE. The report (floors, slopes, chart) is in bench_planning_scale_report.cpp.
#include "bench_planning_scale.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <deque>
#include <fstream>
#include <iostream>
#include <map>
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

GoalAtom region_atom(const WorldMap& map, const std::string& object, const std::string& room) {
  GoalAtom atom;
  atom.predicate = object == map.agent.name ? Predicate::kAgentInRegion : Predicate::kBlockInRegion;
  atom.object = object;
  atom.region = room;
  return atom;
}

// Breadth-first moves from (x, y) to every cell, walls only (blocks ignored); -1 = unreachable.
std::vector<int> walking_distances(const CleanupHierarchy& hierarchy, int x0, int y0) {
  const WorldMap& map = hierarchy.map();
  std::vector<int> distance(static_cast<std::size_t>(map.width * map.height), -1);
  std::deque<std::pair<int, int>> frontier{{x0, y0}};
  distance[y0 * map.width + x0] = 0;
  while (!frontier.empty()) {
    const auto [x, y] = frontier.front();
    frontier.pop_front();
    const int here = distance[y * map.width + x];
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
  return distance;
}

// The fewest of `distance` over the cells of `room`, -1 if none is reachable.
int distance_to_room(const CleanupHierarchy& hierarchy, const std::vector<int>& distance,
                     int room) {
  const WorldMap& map = hierarchy.map();
  int best = -1;
  for (int y = 0; y < map.height; ++y) {
    for (int x = 0; x < map.width; ++x) {
      const int d = distance[y * map.width + x];
      if (d >= 0 && hierarchy.room_of(x, y) == room && (best < 0 || d < best)) best = d;
    }
  }
  return best;
}

// The bounds of ScaleResult::bound for the agent and for block 0, per room.
struct LengthBounds {
  std::vector<int> agent;
  std::vector<int> block;
};

LengthBounds length_bounds(const CleanupHierarchy& hierarchy, const WorldState& start) {
  const WorldMap& map = hierarchy.map();
  const std::vector<int> from_agent = walking_distances(hierarchy, start.agent.x, start.agent.y);
  const BlockState& block = start.blocks.front();
  const std::vector<int> from_block = walking_distances(hierarchy, block.x, block.y);
  // The block moves one cell per primitive at most, and only once the agent stands next to it.
  int to_block = -1;
  const int dx[4] = {0, 0, 1, -1};
  const int dy[4] = {1, -1, 0, 0};
  for (int d = 0; d < 4; ++d) {
    const int x = block.x + dx[d];
    const int y = block.y + dy[d];
    if (hierarchy.is_wall(x, y)) continue;
    const int steps = from_agent[y * map.width + x];
    if (steps >= 0 && (to_block < 0 || steps < to_block)) to_block = steps;
  }
  LengthBounds bounds;
  for (int room = 0; room < static_cast<int>(map.rooms.size()); ++room) {
    bounds.agent.push_back(distance_to_room(hierarchy, from_agent, room));
    const int block_steps = distance_to_room(hierarchy, from_block, room);
    // A block already in the room needs no step (and the agent need not walk to it).
    bounds.block.push_back(block_steps < 0 || to_block < 0 ? -1
                           : block_steps == 0              ? 0
                                                           : to_block + block_steps);
  }
  return bounds;
}

// Up to 100 rooms (12.7 M states, ~50 MB of distances and ~50 MB of queue); 400 rooms have 205 M.
constexpr std::int64_t kMaxOptimumStates = 20'000'000;

// The optimum of "block 0 in room r" for every room: a breadth-first search over agent cell x
// block cell x facing with the hierarchy's own dynamics, ended when every room is reached.
// -1 for a room the block cannot reach; empty when the building has more than `max_states`.
std::vector<int> chair_optima(const CleanupHierarchy& hierarchy, const WorldState& start,
                              std::int64_t max_states) {
  const WorldMap& map = hierarchy.map();
  std::vector<int> cell_index(static_cast<std::size_t>(map.width * map.height), -1);
  std::vector<std::pair<int, int>> cells;
  for (int y = 0; y < map.height; ++y) {
    for (int x = 0; x < map.width; ++x) {
      if (hierarchy.is_wall(x, y)) continue;
      cell_index[y * map.width + x] = static_cast<int>(cells.size());
      cells.emplace_back(x, y);
    }
  }
  const std::int64_t n = static_cast<std::int64_t>(cells.size());
  if (n * n * 4 > max_states) return {};
  // The rooms whose goal holds with the block on each cell (holds() decides, so a door cell
  // counts wherever L2 counts it).
  const int rooms = static_cast<int>(map.rooms.size());
  std::vector<std::vector<int>> rooms_held(static_cast<std::size_t>(n));
  WorldState probe = start;
  for (int r = 0; r < rooms; ++r) {
    const Goal goal{Level::kL2, {region_atom(map, map.blocks[0].name, map.rooms[r].name)}};
    for (std::int64_t c = 0; c < n; ++c) {
      probe.blocks[0] = BlockState{cells[c].first, cells[c].second};
      if (hierarchy.holds(goal, probe)) rooms_held[c].push_back(r);
    }
  }
  const auto index_of = [&](const WorldState& state) {
    const std::int64_t agent = cell_index[state.agent.y * map.width + state.agent.x];
    const std::int64_t block = cell_index[state.blocks[0].y * map.width + state.blocks[0].x];
    return static_cast<std::uint32_t>((agent * n + block) * 4 +
                                      static_cast<int>(state.agent.facing));
  };
  constexpr std::uint16_t kUnseen = 0xFFFF;
  std::vector<std::uint16_t> distance(static_cast<std::size_t>(n * n * 4), kUnseen);
  std::vector<std::uint32_t> queue{index_of(start)};
  distance[queue.front()] = 0;
  std::vector<int> optimum(static_cast<std::size_t>(rooms), -1);
  int open = rooms;
  const std::vector<PrimitiveAction> actions = primitive_actions(hierarchy.action_set());
  WorldState state = start;
  for (std::size_t head = 0; head < queue.size() && open > 0; ++head) {
    const std::uint32_t index = queue[head];
    const auto& [agent_x, agent_y] = cells[index / 4 / n];
    const auto& [block_x, block_y] = cells[index / 4 % n];
    state.agent = AgentState{agent_x, agent_y, static_cast<Facing>(index % 4)};
    state.blocks[0] = BlockState{block_x, block_y};
    const int here = distance[index];
    for (const int r : rooms_held[index / 4 % n]) {
      if (optimum[r] < 0) {
        optimum[r] = here;
        --open;
      }
    }
    for (const PrimitiveAction action : actions) {
      const std::uint32_t next = index_of(hierarchy.step(state, action));
      if (distance[next] != kUnseen) continue;
      distance[next] = static_cast<std::uint16_t>(here + 1);
      queue.push_back(next);
    }
  }
  return optimum;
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
    const LengthBounds bounds = length_bounds(hierarchy, start);
    const std::vector<int> optima = chair_optima(hierarchy, start, kMaxOptimumStates);
    for (int room = 0; room < rooms; ++room) {
      for (const std::string& object : {map.agent.name, map.blocks[0].name}) {
        const Goal goal{Level::kL2, {region_atom(map, object, map.rooms[room].name)}};
        const bool agent = object == map.agent.name;
        ScaleResult& result = run(hierarchy, start, *amdp, "amdp",
                                  agent ? "agent_room" : "block_room", goal, rooms, blocks);
        result.bound = agent ? bounds.agent[room] : bounds.block[room];
        if (!agent && !optima.empty()) result.optimum = optima[room];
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

std::vector<int> parse_room_counts(const std::string& text) {
  std::vector<int> sides;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ',')) {
    const bool digits =
        !item.empty() && item.size() < 4 &&
        std::all_of(item.begin(), item.end(), [](char c) { return c >= '0' && c <= '9'; });
    const int rooms = digits ? std::stoi(item) : -1;
    const int side = static_cast<int>(std::lround(std::sqrt(rooms)));
    if (rooms < 1 || side * side != rooms || side > 20) {
      throw UsageError{"--rooms takes square room counts up to 400 (4,16,...), not '" + item + "'"};
    }
    sides.push_back(side);
  }
  return sides;
}

}  // namespace

// The 1-minute load average, or -1 where /proc/loadavg is missing.
double load_average() {
  std::ifstream file("/proc/loadavg");
  double load = -1.0;
  file >> load;
  return file ? load : -1.0;
}

int run_bench_planning_scale(const Arguments& arguments) {
  for (const char* flag : {"--base-trials", "--corpus", "--only"}) {
    if (arguments.has(flag)) {
      throw UsageError{std::string(flag) +
                       " is for a world file's attested goals; --scale plans its own goals in "
                       "generated buildings"};
    }
  }
  const std::vector<int> sides = parse_room_counts(arguments.value("--rooms", "4,16,36,64,100"));
  const long long trials = arguments.integer("--trials", 5);
  if (trials < 1) throw UsageError{"--trials must be at least 1"};
  const long long max_blocks = arguments.integer("--blocks", 3);
  if (max_blocks < 1 || max_blocks > 3) throw UsageError{"--blocks must be 1, 2 or 3"};
  const std::string png_file = arguments.value("--png");
  if (!png_file.empty() && !box_plot_available()) throw UsageError{"--png needs OpenCV"};
  const long long base_rooms = arguments.integer("--base-rooms", 100);
  if (base_rooms < 0) throw UsageError{"--base-rooms must be 0 (never) or more"};
  const std::string clock = arguments.value("--clock", "wall");
  if (clock != "wall" && clock != "cpu")
    throw UsageError{"--clock must be wall or cpu, not '" + clock + "'"};

  ScaleReport report;
  report.cpu_clock = clock == "cpu";
  report.load_before = load_average();
  ScaleBench bench(static_cast<int>(trials), report.cpu_clock);
  for (const int side : sides) {
    const bool base_affordable = side * side <= base_rooms;
    for (int blocks = 1; blocks <= max_blocks; ++blocks) {
      std::cerr << "planning in " << side * side << " rooms, " << blocks << " block(s)\n";
      bench.measure_building(side, blocks, blocks == 1, base_affordable);
    }
  }
  report.load_after = load_average();
  report.results = bench.results();
  if (arguments.has("--json")) {
    print_scale_report_json(report);
  } else {
    print_scale_report(report);
  }
  if (!png_file.empty()) write_scale_chart(report, png_file);
  int missed = 0;
  for (const ScaleResult& r : report.results) missed += (r.planner == "amdp" && !r.reached) ? 1 : 0;
  return missed == 0 ? 0 : 1;
}

}  // namespace strata::cli
