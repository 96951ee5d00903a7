// `strata bench planning WORLD`: plan-only times of AMDP, NH and BASE (the world's planner IDs
// amdp, nh, base) from the start state, on every (level, goal) pair attested in the paper's
// corpus, as in the paper's planning-time study (cleanup-domain.md §8), without grounding.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <iostream>
#include <nlohmann/json.hpp>
#include <set>
#include <thread>

#include "bench_planning_scale.hpp"
#include "cli_command.hpp"
#include "strata/domain/binder.hpp"
#include "strata/domain/cleanup_domain.hpp"
#include "strata/evaluation/box_plot.hpp"
#include "strata/evaluation/corpus.hpp"
#include "strata/evaluation/statistics.hpp"
#include "strata/planner.hpp"
#include "strata/runtime/plugin_loader.hpp"
#include "strata/runtime/progress_bar.hpp"
#include "strata/runtime/world_config.hpp"
#include "strata/stopwatch.hpp"

namespace strata::cli {
namespace {

const char* kBenchPlanningUsage =
    "usage: strata bench planning WORLD [--trials N] [--base-trials N] [--corpus DIR] [--json]\n"
    "                             [--png FILE]\n"
    "  WORLD            world file; its planner IDs amdp, nh and base are timed\n"
    "  --trials N       plans of every goal per planner (default 20)\n"
    "  --base-trials N  plans per goal for BASE, which is slow on large maps (default: --trials)\n"
    "  --corpus DIR     read the attested (level, goal) pairs from this corpus (default:\n"
    "                   STRATA_CORPUS or the paper's corpus if found; else the built-in 22)\n"
    "  --json           machine-readable output on stdout\n"
    "  --png FILE       box plot of the per-goal time ratios AMDP/BASE, NH/BASE, AMDP/NH\n"
    "  --only TEXT      time only the goals whose \"level label\" contains TEXT\n"
    "  --clock wall|cpu wall-clock time (default) or the planning thread's CPU time, which a\n"
    "                   machine shared with other work disturbs much less\n"
    "Times are plan() times only (no grounding), per-goal medians over the trials; a trial is\n"
    "the mean of a batch of identical plans lasting >= 0.5 ms, so clock reads stay negligible.\n"
    "Floors: doubled map, BASE/AMDP >= 20x at the median and AMDP p90 <= 10 ms; paper's map,\n"
    "AMDP p90 <= 2 ms.\n"
    "\n"
    "usage: strata bench planning --scale [--rooms 4,16,36,64,100] [--blocks 1..3] [--trials N]\n"
    "                             [--base-rooms N] [--clock wall|cpu] [--json] [--png FILE]\n"
    "  Generated buildings (strata world building): far agent, block and conjunctive goals\n"
    "  (the agent and 2 or 3 blocks) with AMDP and BASE (BASE up to --base-rooms, default\n"
    "  100; 0: never; BASE takes seconds a goal from 16 rooms on), and with one\n"
    "  block the agent and the chair to every room with AMDP; the log-log slope of time in\n"
    "  rooms; the floors below with their measured values; --png: a log-log line chart of time\n"
    "  against rooms, one line per planner and goal kind.\n"
    "  Floors: 100 rooms, 1 block: every goal reached, AMDP p90 <= 20 ms, agent plans within\n"
    "  10 % of the breadth-first optimum on average; 36 rooms, 2 blocks: conjunction in\n"
    "  <= 200 ms; AMDP slope <= 1.5 from 4 to 100 rooms (BASE's printed beside it).";

const std::vector<std::string> kPlannerIds = {"amdp", "nh", "base"};
// Each trial lasts at least this long (a batch of identical plans), at most kMaxBatch plans.
constexpr double kTrialMs = 0.5;
constexpr int kMaxBatch = 10000;

struct GoalCase {
  Level level = Level::kL0;
  std::string label;  // lifted, without the level
  Goal grounded;
};

// The 22 pairs attested in the paper's corpus (grounders-and-data.md §1.2): domain vocabulary.
std::vector<std::pair<Level, std::string>> builtin_goals() {
  std::vector<std::pair<Level, std::string>> goals;
  for (const Level level : {Level::kL0, Level::kL1, Level::kL2}) {
    const std::string in = level == Level::kL0 ? "Room " : "Region ";
    for (const std::string& atoms :
         {"agentIn" + in + "agent0 roomIsRed", "agentIn" + in + "agent0 roomIsGreen",
          "blockIn" + in + "block0 roomIsBlue", "blockIn" + in + "block0 roomIsGreen",
          "agentIn" + in + "agent0 roomIsGreen blockIn" + in + "block0 roomIsBlue",
          "agentIn" + in + "agent0 roomIsBlue blockIn" + in + "block0 roomIsGreen"}) {
      goals.emplace_back(level, atoms);
    }
  }
  for (const char* step : {"goNorth", "goSouth", "goEast", "goWest"}) {
    goals.emplace_back(Level::kL0, step);
  }
  return goals;
}

// Distinct (level, label) pairs of a corpus, in file order.
std::vector<std::pair<Level, std::string>> corpus_goals(const Corpus& corpus) {
  std::vector<std::pair<Level, std::string>> goals;
  std::set<std::pair<int, std::string>> seen;
  for (const TrainingExample& example : corpus.all_examples()) {
    if (seen.emplace(static_cast<int>(example.level), example.label).second) {
      goals.emplace_back(example.level, example.label);
    }
  }
  return goals;
}

struct Measurement {
  std::vector<double> times_ms;        // on the selected clock
  std::vector<double> other_times_ms;  // on the other clock
  int plans_per_trial = 1;             // a trial's time is its batch's mean
  double median_ms = 0.0;
  bool solved = true;
  int steps = -1;
  std::int64_t bellman_updates = 0;
  int subtasks = 0;
  Failure failure;
};

struct RatioSummary {
  std::string name;
  std::vector<double> per_goal;
  WilcoxonSignedRank test;
};

std::string format_ms(double ms) {
  char text[32];
  std::snprintf(text, sizeof text, ms < 10 ? "%.3f" : (ms < 1000 ? "%.1f" : "%.0f"), ms);
  return text;
}

std::string format_ratio(double ratio) {
  char text[32];
  std::snprintf(text, sizeof text, ratio < 0.01 ? "%.2e" : "%.3f", ratio);
  return text;
}

std::string pad(const std::string& text, std::size_t width) {
  return text.size() >= width ? text + " " : text + std::string(width - text.size(), ' ');
}

struct PlanningBenchOptions {
  std::string world;
  long long trials = 20;
  long long base_trials = 20;
  bool json_output = false;
  std::string png_file;
  std::string clock = "wall";
  bool cpu_clock = false;
  std::string corpus;
  std::string only;
};

PlanningBenchOptions parse_options(const Arguments& arguments) {
  for (const char* flag : {"--rooms", "--blocks", "--base-rooms"}) {
    if (arguments.has(flag)) {
      throw UsageError{std::string(flag) +
                       " belongs to --scale (generated buildings); a world file is benchmarked "
                       "as it is (add --scale, without the world file)"};
    }
  }
  if (arguments.positionals().size() != 1) throw UsageError{"expected exactly one world file"};
  PlanningBenchOptions options;
  options.world = arguments.positionals()[0];
  options.trials = arguments.integer("--trials", 20);
  options.base_trials = arguments.integer("--base-trials", options.trials);
  if (options.trials < 1) throw UsageError{"--trials must be at least 1"};
  if (options.base_trials < 1) throw UsageError{"--base-trials must be at least 1"};
  options.json_output = arguments.has("--json");
  options.png_file = arguments.value("--png");
  options.clock = arguments.value("--clock", "wall");
  if (options.clock != "wall" && options.clock != "cpu")
    throw UsageError{"--clock must be wall or cpu, not '" + options.clock + "'"};
  options.cpu_clock = options.clock == "cpu";
  if (!options.png_file.empty() && !box_plot_available()) {
    throw UsageError{"--png needs a build with OpenCV"};
  }
  options.corpus = arguments.value("--corpus");
  options.only = arguments.value("--only");
  return options;
}

// The world's amdp, nh and base planner instances, in kPlannerIds order.
std::vector<PluginPtr<Planner>> make_planners(const WorldConfig& config, PluginLoader& loader) {
  PluginContext context;
  context.map = &config.map;
  context.config_dir = config.file.parent_path();
  context.make_planner = [&](const std::string& plugin,
                             const std::map<std::string, ParameterValue>& parameters) {
    return loader.instantiate_as<Planner>(PluginKind::kPlanner, plugin, parameters, context);
  };
  std::vector<PluginPtr<Planner>> planners;
  for (const std::string& id : kPlannerIds) {
    const PluginInstanceConfig& instance = config.instance(PluginKind::kPlanner, id);
    const auto parameters = require_validated(config, instance, loader);
    PluginContext instance_context = context;
    instance_context.instance_id = id;
    planners.push_back(loader.instantiate_as<Planner>(PluginKind::kPlanner, instance.plugin,
                                                      parameters, instance_context));
  }
  return planners;
}

struct BenchGoals {
  std::vector<GoalCase> goals;
  std::vector<std::string> unbound;  // "level label: why"
  std::string source;
};

// The attested goals (of the corpus, else the built-in list) that bind on this map.
BenchGoals bound_goals(const PlanningBenchOptions& options, const WorldConfig& config,
                       const WorldState& start) {
  BenchGoals result;
  std::vector<std::pair<Level, std::string>> labels;
  const std::filesystem::path corpus_dir = locate_paper_corpus(options.corpus);
  if (!corpus_dir.empty()) {
    labels = corpus_goals(read_corpus(corpus_dir));
    result.source = "corpus " + corpus_dir.string();
  } else {
    labels = builtin_goals();
    result.source = "built-in list (no corpus found: pass --corpus or set STRATA_CORPUS)";
  }
  for (const auto& [level, label] : labels) {
    if (!options.only.empty() &&
        (to_string(level) + " " + label).find(options.only) == std::string::npos)
      continue;
    try {
      result.goals.push_back(
          GoalCase{level, label, bind_goal(parse_goal_label(level, label), config.map, start)});
    } catch (const std::exception& error) {
      result.unbound.push_back(to_string(level) + " " + label + ": " + error.what());
    }
  }
  return result;
}

// Times `runs` trials of one planner on one problem. A trial times a batch of plans lasting
// >= kTrialMs so that reading the clocks (a thread-CPU read is a system call of ~1-2 us on a
// VM) stays out of microsecond plans. The first single plan sizes the batch; when it alone
// lasts long enough it is trial 0. `trial_done` is called after every counted trial.
Measurement measure_planner(Planner& planner, const PlanningProblem& problem, const long long runs,
                            const bool cpu_clock, const std::function<void()>& trial_done) {
  Measurement measurement;
  const auto time_trial = [&](int batch) {
    // The CPU interval nests inside the wall interval, so CPU time never exceeds wall time by
    // the cost of reading a clock.
    const auto started = std::chrono::steady_clock::now();
    const double cpu_started = 1e3 * thread_cpu_seconds();
    for (int repeat = 1; repeat < batch; ++repeat) planner.plan(problem);
    const Plan plan = planner.plan(problem);
    const double cpu_ms = (1e3 * thread_cpu_seconds() - cpu_started) / batch;
    const double wall_ms = milliseconds_since(started) / batch;
    measurement.times_ms.push_back(cpu_clock ? cpu_ms : wall_ms);
    measurement.other_times_ms.push_back(cpu_clock ? wall_ms : cpu_ms);
    if (!plan.solved) {
      measurement.solved = false;
      measurement.failure = plan.failure;
    }
    measurement.steps = static_cast<int>(plan.steps.size());
    measurement.bellman_updates = plan.stats.bellman_updates;
    measurement.subtasks = plan.stats.subtasks;
    return wall_ms;
  };
  const double first_ms = time_trial(1);
  const int batch = static_cast<int>(std::clamp(std::ceil(kTrialMs / std::max(first_ms, 1e-6)), 1.0,
                                                static_cast<double>(kMaxBatch)));
  measurement.plans_per_trial = batch;
  if (batch > 1) {
    // A warm-up only: too short to time alone.
    measurement.times_ms.clear();
    measurement.other_times_ms.clear();
  } else {
    trial_done();
  }
  for (long long trial = static_cast<long long>(measurement.times_ms.size()); trial < runs;
       ++trial) {
    time_trial(batch);
    trial_done();
  }
  measurement.median_ms = median(measurement.times_ms);
  return measurement;
}

struct Floor {
  std::string name;
  double value;
  double limit;
  bool pass;
};

// What the measurements say: per-planner medians, the paired ratios, failures and floors.
struct PlanningSummary {
  std::vector<std::vector<double>> medians;  // [planner][goal]
  std::vector<RatioSummary> ratios;          // AMDP/BASE, NH/BASE, AMDP/NH
  int failures = 0;
  bool large_map = false;
  std::vector<Floor> floors;
};

PlanningSummary summarise(const std::vector<std::vector<Measurement>>& results,
                          const WorldMap& map) {
  PlanningSummary summary;
  summary.medians.resize(kPlannerIds.size());
  for (std::size_t p = 0; p < kPlannerIds.size(); ++p) {
    for (const auto& row : results) summary.medians[p].push_back(row[p].median_ms);
  }
  const std::vector<std::pair<std::size_t, std::size_t>> pairs = {{0, 2}, {1, 2}, {0, 1}};
  for (const auto& [a, b] : pairs) {
    RatioSummary ratio;
    ratio.name = std::string(a == 0 ? "AMDP" : "NH") + "/" + (b == 2 ? "BASE" : "NH");
    for (std::size_t g = 0; g < results.size(); ++g) {
      ratio.per_goal.push_back(summary.medians[a][g] / summary.medians[b][g]);
    }
    ratio.test = wilcoxon_signed_rank(summary.medians[a], summary.medians[b]);
    summary.ratios.push_back(std::move(ratio));
  }
  for (const auto& row : results)
    for (const Measurement& m : row) summary.failures += m.solved ? 0 : 1;

  // The floors, for this map size (the doubled map has 17 x 17 cells).
  summary.large_map = map.width >= 17 || map.height >= 17;
  const double speedup = 1.0 / median(summary.ratios[0].per_goal);
  const double amdp_p90 = percentile(summary.medians[0], 90);
  if (summary.large_map) {
    summary.floors.push_back(
        {"BASE/AMDP speedup at the median goal >= 20x", speedup, 20.0, speedup >= 20.0});
    summary.floors.push_back({"AMDP p90 plan time <= 10 ms", amdp_p90, 10.0, amdp_p90 <= 10.0});
  } else {
    summary.floors.push_back({"AMDP p90 plan time <= 2 ms", amdp_p90, 2.0, amdp_p90 <= 2.0});
  }
  return summary;
}

// Everything measured and summarised, for the JSON and text reports.
struct PlanningRun {
  const PlanningBenchOptions& options;
  const WorldConfig& config;
  const BenchGoals& goals;
  const std::vector<std::vector<Measurement>>& results;  // [goal][planner]
  const PlanningSummary& summary;
  double load_before = -1.0;
  double load_after = -1.0;
};

void write_ratio_box_plot(const PlanningRun& run) {
  BoxPlotOptions options;
  options.title = "plan time ratios per goal, " + run.config.map.name + " (" +
                  std::to_string(run.goals.goals.size()) + " goals, medians of " +
                  std::to_string(run.options.trials) + " trials)";
  options.y_label = "ratio of plan times";
  options.reference_lines = {1.0};
  std::vector<BoxPlotSeries> series;
  for (const RatioSummary& ratio : run.summary.ratios)
    series.push_back({ratio.name, ratio.per_goal});
  write_box_plot_png(run.options.png_file, series, options);
}

nlohmann::json planning_json(const PlanningRun& run) {
  const bool cpu_clock = run.options.cpu_clock;
  const PlanningSummary& summary = run.summary;
  nlohmann::json out;
  out["world"] = run.config.file.string();
  out["map"] = {{"name", run.config.map.name},
                {"width", run.config.map.width},
                {"height", run.config.map.height}};
  out["goal_source"] = run.goals.source;
  out["trials"] = run.options.trials;
  out["base_trials"] = run.options.base_trials;
  out["clock"] = run.options.clock;
  out["load_average"] = {{"before", run.load_before}, {"after", run.load_after}};
  out["cores"] = std::thread::hardware_concurrency();
  out["unbound_goals"] = run.goals.unbound;
  for (std::size_t g = 0; g < run.goals.goals.size(); ++g) {
    const GoalCase& goal_case = run.goals.goals[g];
    nlohmann::json goal = {{"level", to_string(goal_case.level)},
                           {"label", goal_case.label},
                           {"grounded", to_string(goal_case.grounded)}};
    for (std::size_t p = 0; p < kPlannerIds.size(); ++p) {
      const Measurement& m = run.results[g][p];
      goal["planners"][kPlannerIds[p]] = {
          {"median_ms", m.median_ms},
          {"times_ms", m.times_ms},
          {"plans_per_trial", m.plans_per_trial},
          {cpu_clock ? "wall_times_ms" : "cpu_times_ms", m.other_times_ms},
          {"solved", m.solved},
          {"steps", m.steps},
          {"bellman_updates", m.bellman_updates},
          {"subtasks", m.subtasks},
          {"failure", m.failure ? nlohmann::json{{"kind", to_string(m.failure.kind)},
                                                 {"detail", m.failure.detail}}
                                : nlohmann::json()}};
    }
    for (const RatioSummary& ratio : summary.ratios) goal["ratios"][ratio.name] = ratio.per_goal[g];
    out["goals"].push_back(goal);
  }
  for (std::size_t p = 0; p < kPlannerIds.size(); ++p) {
    out["summary"][kPlannerIds[p]] = {{"p50_ms", percentile(summary.medians[p], 50)},
                                      {"p90_ms", percentile(summary.medians[p], 90)},
                                      {"max_ms", percentile(summary.medians[p], 100)}};
  }
  for (const RatioSummary& ratio : summary.ratios) {
    out["ratios"][ratio.name] = {{"median", median(ratio.per_goal)},
                                 {"p25", percentile(ratio.per_goal, 25)},
                                 {"p75", percentile(ratio.per_goal, 75)},
                                 {"min", percentile(ratio.per_goal, 0)},
                                 {"max", percentile(ratio.per_goal, 100)},
                                 {"wilcoxon_w", ratio.test.statistic},
                                 {"wilcoxon_z", ratio.test.z},
                                 {"wilcoxon_p", ratio.test.p_value}};
  }
  for (const Floor& floor : summary.floors) {
    out["floors"].push_back({{"name", floor.name},
                             {"value", floor.value},
                             {"limit", floor.limit},
                             {"pass", floor.pass}});
  }
  out["failures"] = summary.failures;
  return out;
}

void print_goal_table(const PlanningRun& run) {
  const bool cpu_clock = run.options.cpu_clock;
  const WorldConfig& config = run.config;
  std::cout << "world " << config.file.string() << " (" << config.map.width << "x"
            << config.map.height << "), " << run.goals.goals.size() << " goals from "
            << run.goals.source << "\nplan() " << (cpu_clock ? "thread CPU" : "wall-clock")
            << " times in ms, median of " << run.options.trials << " trials (BASE "
            << run.options.base_trials << "); steps = primitive plan length\n";
  std::cout << "load average " << run.load_before << " before, " << run.load_after << " after, on "
            << std::thread::hardware_concurrency() << " cores"
            << (!cpu_clock && run.load_after > std::thread::hardware_concurrency()
                    ? " -- the machine is busy: wall times are inflated, try --clock cpu"
                    : "")
            << "\n\n";
  std::cout << pad("goal", 72) << pad("AMDP", 10) << pad("NH", 10) << pad("BASE", 10)
            << pad("steps", 12) << pad("AMDP/BASE", 11) << pad("NH/BASE", 10) << "AMDP/NH\n";
  const std::vector<RatioSummary>& ratios = run.summary.ratios;
  for (std::size_t g = 0; g < run.goals.goals.size(); ++g) {
    const std::vector<Measurement>& row = run.results[g];
    std::string steps;
    for (std::size_t p = 0; p < kPlannerIds.size(); ++p) {
      steps += (p ? "/" : "") + (row[p].solved ? std::to_string(row[p].steps) : std::string("X"));
    }
    std::cout << pad(to_string(run.goals.goals[g].level) + " " + run.goals.goals[g].label, 72)
              << pad(format_ms(row[0].median_ms), 10) << pad(format_ms(row[1].median_ms), 10)
              << pad(format_ms(row[2].median_ms), 10) << pad(steps, 12)
              << pad(format_ratio(ratios[0].per_goal[g]), 11)
              << pad(format_ratio(ratios[1].per_goal[g]), 10) << format_ratio(ratios[2].per_goal[g])
              << "\n";
  }
}

void print_summary(const PlanningRun& run) {
  const PlanningSummary& summary = run.summary;
  std::cout << "\nper planner, over the per-goal medians (ms):\n";
  for (std::size_t p = 0; p < kPlannerIds.size(); ++p) {
    std::cout << "  " << pad(kPlannerIds[p], 6) << "p50 "
              << pad(format_ms(percentile(summary.medians[p], 50)), 10) << "p90 "
              << pad(format_ms(percentile(summary.medians[p], 90)), 10) << "max "
              << format_ms(percentile(summary.medians[p], 100)) << "\n";
  }
  std::cout << "\nper-goal ratios (Wilcoxon signed-rank on the paired medians, two-sided):\n";
  for (const RatioSummary& ratio : summary.ratios) {
    char line[256];
    std::snprintf(line, sizeof line,
                  "  %-10s median %-10s p25 %-10s p75 %-10s min %-10s max %-10s  W %.0f  p %.3g\n",
                  ratio.name.c_str(), format_ratio(median(ratio.per_goal)).c_str(),
                  format_ratio(percentile(ratio.per_goal, 25)).c_str(),
                  format_ratio(percentile(ratio.per_goal, 75)).c_str(),
                  format_ratio(percentile(ratio.per_goal, 0)).c_str(),
                  format_ratio(percentile(ratio.per_goal, 100)).c_str(), ratio.test.statistic,
                  ratio.test.p_value);
    std::cout << line;
  }
  std::cout << "\nfloors (" << (summary.large_map ? "doubled map" : "paper's map") << "):\n";
  for (const Floor& floor : summary.floors) {
    std::cout << "  " << (floor.pass ? "PASS " : "FAIL ") << floor.name << ": "
              << format_ms(floor.value) << "\n";
  }
  std::cout << "  (for reference: BASE p50 / AMDP p50 = "
            << format_ms(percentile(summary.medians[2], 50) / percentile(summary.medians[0], 50))
            << "x)\n";
  for (const std::string& problem : run.goals.unbound)
    std::cout << "not bound: " << problem << "\n";
  if (summary.failures > 0) {
    std::cout << "\n" << summary.failures << " (goal, planner) pairs failed:\n";
    for (std::size_t g = 0; g < run.goals.goals.size(); ++g)
      for (std::size_t p = 0; p < kPlannerIds.size(); ++p)
        if (!run.results[g][p].solved)
          std::cout << "  " << kPlannerIds[p] << " " << to_string(run.goals.goals[g].grounded)
                    << ": " << to_string(run.results[g][p].failure.kind) << ": "
                    << run.results[g][p].failure.detail << "\n";
  }
  if (!run.options.png_file.empty()) std::cout << "box plot: " << run.options.png_file << "\n";
}

int run_bench_planning(const std::vector<std::string>& args) {
  const Arguments arguments(args,
                            {"--trials", "--base-trials", "--corpus", "--png", "--only", "--clock",
                             "--rooms", "--blocks", "--base-rooms"},
                            {"--json", "--scale"});
  if (arguments.has("--scale")) {
    if (!arguments.positionals().empty())
      throw UsageError{"--scale generates its worlds: no world file"};
    return run_bench_planning_scale(arguments);
  }
  const PlanningBenchOptions options = parse_options(arguments);
  PluginLoader loader;
  const WorldConfig config = load_world_config(options.world, &loader);
  const CleanupHierarchy hierarchy(config.map, ActionSet::kCardinal);
  const WorldState start = initial_state(config.map);
  const std::vector<PluginPtr<Planner>> planners = make_planners(config, loader);
  const BenchGoals goals = bound_goals(options, config, start);
  if (goals.goals.empty()) {
    std::cerr << "strata bench planning: no goal binds in " << config.file.string() << "\n";
    for (const std::string& problem : goals.unbound) std::cerr << "  " << problem << "\n";
    return 1;
  }

  // Plan every goal with every planner; the trial loop is innermost so caches stay warm.
  std::vector<std::vector<Measurement>> results(goals.goals.size());
  const std::int64_t total =
      static_cast<std::int64_t>(goals.goals.size()) * (2 * options.trials + options.base_trials);
  std::int64_t done = 0;
  const double load_before = load_average();
  ProgressBar progress("planning " + config.map.name, true);
  for (std::size_t g = 0; g < goals.goals.size(); ++g) {
    const PlanningProblem problem{&hierarchy, goals.goals[g].grounded, start, {}};
    for (std::size_t p = 0; p < kPlannerIds.size(); ++p) {
      const long long runs = kPlannerIds[p] == "base" ? options.base_trials : options.trials;
      results[g].push_back(measure_planner(*planners[p], problem, runs, options.cpu_clock,
                                           [&] { progress.update(++done, total); }));
    }
  }
  progress.finish();
  const double load_after = load_average();

  const PlanningSummary summary = summarise(results, config.map);
  const PlanningRun run{options, config, goals, results, summary, load_before, load_after};
  if (!options.png_file.empty()) write_ratio_box_plot(run);
  if (options.json_output) {
    std::cout << planning_json(run).dump(2) << "\n";
  } else {
    print_goal_table(run);
    print_summary(run);
  }
  return summary.failures == 0 ? 0 : 1;
}

const BenchRegistration bench_planning_registration(
    "planning", Command{"plan times of AMDP, NH and BASE on the attested goals",
                        kBenchPlanningUsage, run_bench_planning});

}  // namespace
}  // namespace strata::cli
