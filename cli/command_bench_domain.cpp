// `strata bench domain [WORLD...]`: the Cleanup World model's own speed, which bounds every
// planner: reachable L0 states, breadth-first time, and nanoseconds per outcomes() and
// upper_bound() call over all reachable states.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <unordered_set>

#include "cli_command.hpp"
#include "strata/domain/cleanup_domain.hpp"
#include "strata/runtime/world_config.hpp"
#include "strata/stopwatch.hpp"

namespace strata::cli {
namespace {

const char* kBenchDomainUsage =
    "usage: strata bench domain [WORLD...] [--goal GOAL] [--repeats N] [--json]\n"
    "  WORLD        world files (default worlds/cleanup.yaml worlds/cleanup_large.yaml)\n"
    "  --goal GOAL  grounded goal of the L0 MDP (default 'L2 blockInRegion block0 room2')\n"
    "  --repeats N  passes over the reachable states when timing calls (default 5)\n"
    "  --json       machine-readable output";

nlohmann::json bench_world(const std::string& file, const Goal& goal, int repeats) {
  const WorldConfig config = load_world_config(file, nullptr);
  const CleanupHierarchy domain(config.map, ActionSet::kCardinal);
  const auto mdp =
      domain.make_mdp(Level::kL0, goal, initial_state(config.map), Heuristic::kManhattan);

  auto start = std::chrono::steady_clock::now();
  std::vector<StateKey> reachable{mdp->initial_state()};
  std::unordered_set<StateKey> seen{mdp->initial_state()};
  std::vector<int> actions;
  std::vector<Outcome> outcomes;
  for (std::size_t i = 0; i < reachable.size(); ++i) {
    mdp->applicable_actions(reachable[i], &actions);
    for (const int action : actions) {
      mdp->outcomes(reachable[i], action, &outcomes);
      if (seen.insert(outcomes[0].next).second) reachable.push_back(outcomes[0].next);
    }
  }
  const double bfs_ms = milliseconds_since(start);

  StateKey sink = 0;
  std::int64_t calls = 0;
  start = std::chrono::steady_clock::now();
  for (int repeat = 0; repeat < repeats; ++repeat) {
    for (const StateKey state : reachable) {
      for (int action = 0; action < 4; ++action) {
        mdp->outcomes(state, action, &outcomes);
        sink ^= outcomes[0].next;
        ++calls;
      }
    }
  }
  const double outcome_ns = milliseconds_since(start) * 1e6 / static_cast<double>(calls);
  double bound_sum = 0.0;
  start = std::chrono::steady_clock::now();
  for (int repeat = 0; repeat < repeats; ++repeat) {
    for (const StateKey state : reachable) bound_sum += mdp->upper_bound(state);
  }
  const double bound_ns =
      milliseconds_since(start) * 1e6 / static_cast<double>(reachable.size() * repeats);

  return {{"world", config.map.name},
          {"file", file},
          {"goal", to_string(goal)},
          {"reachable_l0_states", reachable.size()},
          {"bfs_ms", bfs_ms},
          {"ns_per_outcomes", outcome_ns},
          {"ns_per_upper_bound", bound_ns},
          {"checksum", static_cast<double>((sink & 0xff) + bound_sum)}};
}

int run(const std::vector<std::string>& args) {
  const Arguments arguments(args, {"--goal", "--repeats"}, {"--json"});
  std::vector<std::string> worlds = arguments.positionals();
  if (worlds.empty()) worlds = {"worlds/cleanup.yaml", "worlds/cleanup_large.yaml"};
  const long long repeats = arguments.integer("--repeats", 5);
  if (repeats < 1) throw UsageError{"--repeats must be at least 1"};
  Goal goal;
  try {
    goal = parse_goal(arguments.value("--goal", "L2 blockInRegion block0 room2"));
  } catch (const GoalSyntaxError& error) {
    throw UsageError{std::string("--goal: ") + error.what()};
  }
  nlohmann::json results = nlohmann::json::array();
  for (const std::string& world : worlds) {
    const nlohmann::json result = bench_world(world, goal, static_cast<int>(repeats));
    results.push_back(result);
    if (!arguments.has("--json")) {
      std::printf(
          "%-20s %8zu reachable L0 states  BFS %8.2f ms  outcomes() %6.1f ns  upper_bound() %6.1f "
          "ns\n",
          result["world"].get<std::string>().c_str(),
          result["reachable_l0_states"].get<std::size_t>(), result["bfs_ms"].get<double>(),
          result["ns_per_outcomes"].get<double>(), result["ns_per_upper_bound"].get<double>());
    }
  }
  if (arguments.has("--json")) std::cout << results.dump(2) << "\n";
  return 0;
}

const BenchRegistration bench_domain_registration(
    "domain", Command{"Cleanup World model speed (states, ns per call)", kBenchDomainUsage, run});

}  // namespace
}  // namespace strata::cli
