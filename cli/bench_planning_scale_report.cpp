// The report of `strata bench planning --scale`: the per-goal table, per-size AMDP figures over
// the every-room goals, the log-log growth slopes, issue 14's floors with their measured
// values, as text or JSON, and the time-against-rooms chart.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>

#include "bench_planning_scale.hpp"
#include "strata/evaluation/line_chart.hpp"
#include "strata/evaluation/statistics.hpp"

namespace strata::cli {
namespace {

// AMDP over the every-room goals of one size (one block).
struct SizeFigures {
  std::vector<double> times_ms;
  int missed = 0;
  double agent_ratio_sum = 0.0;  // plan length / agent walking optimum
  int agent_ratios = 0;
  double block_ratio_sum = 0.0;  // plan length / block lower bound
  int block_ratios = 0;
  double block_optimum_ratio_sum = 0.0;  // plan length / block breadth-first optimum
  int block_optimum_ratios = 0;
  double agent_ratio() const { return agent_ratios > 0 ? agent_ratio_sum / agent_ratios : NAN; }
  double block_ratio() const { return block_ratios > 0 ? block_ratio_sum / block_ratios : NAN; }
  double block_optimum_ratio() const {
    return block_optimum_ratios > 0 ? block_optimum_ratio_sum / block_optimum_ratios : NAN;
  }
};

struct ScaleFloor {
  std::string name;
  double value = NAN;
  std::string limit;  // e.g. "<= 20 ms"
  bool pass = false;
  bool measured = false;  // false: the sizes it needs were not benchmarked
};

struct Summary {
  std::map<int, SizeFigures> sizes;
  double amdp_slope = NAN;
  double base_slope = NAN;
  std::vector<ScaleFloor> floors;
};

// Least-squares slope of log(time) on log(rooms).
double log_log_slope(const std::vector<std::pair<double, double>>& rooms_and_ms) {
  if (rooms_and_ms.size() < 2) return NAN;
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

const ScaleResult* find_result(const std::vector<ScaleResult>& results, int rooms, int blocks,
                               const std::string& kind, const std::string& planner) {
  for (const ScaleResult& r : results) {
    if (r.rooms == rooms && r.blocks == blocks && r.kind == kind && r.planner == planner) return &r;
  }
  return nullptr;
}

void add_floors(const ScaleReport& report, Summary* summary) {
  const auto floor = [&](std::string name, bool measured, double value, std::string limit,
                         bool pass) {
    summary->floors.push_back(
        ScaleFloor{std::move(name), value, std::move(limit), measured && pass, measured});
  };
  const auto size = summary->sizes.find(100);
  const bool have_100 = size != summary->sizes.end();
  const SizeFigures figures = have_100 ? size->second : SizeFigures{};
  const double p90 = have_100 ? percentile(figures.times_ms, 90) : NAN;
  floor("100 rooms, 1 block: AMDP goals missed (agent and chair to every room)", have_100,
        figures.missed, "== 0", figures.missed == 0);
  floor("100 rooms, 1 block: AMDP p90 ms over those goals", have_100, p90, "<= 20", p90 <= 20.0);
  floor("100 rooms, 1 block: mean length / optimum, agent goals", have_100, figures.agent_ratio(),
        "<= 1.10", figures.agent_ratio() <= 1.10);
  floor("100 rooms, 1 block: mean length / optimum, chair goals", have_100,
        figures.block_optimum_ratio(), "<= 1.10", figures.block_optimum_ratio() <= 1.10);
  floor("100 rooms, 1 block: mean length / lower bound, chair goals (not a floor)", have_100,
        figures.block_ratio(), "-", true);
  for (const int blocks : {2, 3}) {
    for (const int rooms : {36, 100}) {
      const ScaleResult* r = find_result(report.results, rooms, blocks, "conjunction", "amdp");
      const std::string name = std::to_string(rooms) + " rooms, " + std::to_string(blocks) +
                               " blocks: AMDP conjunction ms (reached)";
      if (blocks == 2 && rooms == 36) {
        floor(name, r != nullptr, r ? r->ms : NAN, "<= 200", r && r->reached && r->ms <= 200.0);
      } else {
        floor(name, r != nullptr, r ? r->ms : NAN, "reached", r && r->reached);
      }
    }
  }
  const bool slope_measured = summary->sizes.count(4) > 0 && have_100;
  floor("AMDP log-log slope of time in rooms, 4..100 rooms", slope_measured, summary->amdp_slope,
        "<= 1.5", summary->amdp_slope <= 1.5);
  floor("BASE log-log slope (agent to the far room), beside it", slope_measured,
        summary->base_slope, "-", true);
}

Summary summarise(const ScaleReport& report) {
  Summary summary;
  std::vector<std::pair<double, double>> base_growth;
  for (const ScaleResult& r : report.results) {
    if (r.planner == "amdp" && r.blocks == 1) {
      SizeFigures& figures = summary.sizes[r.rooms];
      figures.times_ms.push_back(r.ms);
      if (!r.reached) ++figures.missed;
      if (r.reached && r.bound > 0 && r.kind == "agent_room") {
        figures.agent_ratio_sum += static_cast<double>(r.steps) / r.bound;
        ++figures.agent_ratios;
      }
      if (r.reached && r.bound > 0 && r.kind == "block_room") {
        figures.block_ratio_sum += static_cast<double>(r.steps) / r.bound;
        ++figures.block_ratios;
      }
      if (r.reached && r.optimum > 0 && r.kind == "block_room") {
        figures.block_optimum_ratio_sum += static_cast<double>(r.steps) / r.optimum;
        ++figures.block_optimum_ratios;
      }
    }
    const bool in_range = r.rooms >= 4 && r.rooms <= 100;
    if (r.planner == "base" && r.blocks == 1 && r.kind == "agent_far" && r.reached && in_range) {
      base_growth.emplace_back(r.rooms, r.ms);
    }
  }
  std::vector<std::pair<double, double>> amdp_growth;
  for (const auto& [rooms, figures] : summary.sizes) {
    if (rooms >= 4 && rooms <= 100) amdp_growth.emplace_back(rooms, median(figures.times_ms));
  }
  summary.amdp_slope = log_log_slope(amdp_growth);
  summary.base_slope = log_log_slope(base_growth);
  add_floors(report, &summary);
  return summary;
}

std::string chart_label(const ScaleResult& r) {
  std::string kind = r.kind == "agent_far"     ? "agent to the far room"
                     : r.kind == "block_far"   ? "chair to the far room"
                     : r.kind == "conjunction" ? "agent + " + std::to_string(r.blocks) + " blocks"
                                               : r.kind;
  return (r.planner == "amdp" ? "AMDP " : "BASE ") + kind;
}

}  // namespace

void print_scale_report(const ScaleReport& report) {
  const Summary summary = summarise(report);
  std::printf("%6s %6s %-12s %-5s %10s %10s %6s %-7s %s\n", "rooms", "blocks", "goal", "plan", "ms",
              "backups", "steps", "reached", "failure");
  for (const ScaleResult& r : report.results) {
    if (r.kind == "agent_room" || r.kind == "block_room") continue;
    std::printf("%6d %6d %-12s %-5s %10.3f %10lld %6d %-7s %s\n", r.rooms, r.blocks, r.kind.c_str(),
                r.planner.c_str(), r.ms, static_cast<long long>(r.backups), r.steps,
                r.reached ? "yes" : "NO", r.failure.c_str());
  }
  std::printf("\nevery agent and chair goal to every room, 1 block (AMDP):\n");
  std::printf("%6s %8s %10s %10s %8s %14s %14s %14s\n", "rooms", "goals", "p50 ms", "p90 ms",
              "missed", "agent/optimum", "chair/optimum", "chair/bound");
  for (const auto& [rooms, figures] : summary.sizes) {
    std::printf("%6d %8zu %10.3f %10.3f %8d %14.3f %14.3f %14.3f\n", rooms, figures.times_ms.size(),
                percentile(figures.times_ms, 50), percentile(figures.times_ms, 90), figures.missed,
                figures.agent_ratio(), figures.block_optimum_ratio(), figures.block_ratio());
  }
  std::printf(
      "(chair/optimum: the breadth-first optimum over agent x block x facing, up to 100 "
      "rooms; chair/bound: a lower bound)\n");
  std::printf(
      "\nlog-log slope of time in rooms (4..100): AMDP %.2f (median over every-room "
      "goals), BASE %.2f (agent to the far room)\n",
      summary.amdp_slope, summary.base_slope);
  std::printf("\nfloors (issue 14), %s clock, load average %.2f before, %.2f after:\n",
              report.cpu_clock ? "CPU" : "wall", report.load_before, report.load_after);
  for (const ScaleFloor& f : summary.floors) {
    const char* verdict = !f.measured ? "not run" : f.limit == "-" ? "" : f.pass ? "PASS" : "FAIL";
    std::printf("  %-72s %10.3f  %-8s %s\n", f.name.c_str(), f.value, f.limit.c_str(), verdict);
  }
}

void print_scale_report_json(const ScaleReport& report) {
  const Summary summary = summarise(report);
  nlohmann::json out;
  out["clock"] = report.cpu_clock ? "cpu" : "wall";
  out["load_average"] = {{"before", report.load_before}, {"after", report.load_after}};
  for (const ScaleResult& r : report.results) {
    out["results"].push_back({{"rooms", r.rooms},
                              {"blocks", r.blocks},
                              {"kind", r.kind},
                              {"planner", r.planner},
                              {"goal", r.goal},
                              {"ms", r.ms},
                              {"backups", r.backups},
                              {"steps", r.steps},
                              {"reached", r.reached},
                              {"length_bound", r.bound},
                              {"length_optimum", r.optimum},
                              {"failure", r.failure}});
  }
  const auto number = [](double value) -> nlohmann::json {
    return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
  };
  for (const auto& [rooms, figures] : summary.sizes) {
    out["summary"][std::to_string(rooms)] = {
        {"amdp_p50_ms", percentile(figures.times_ms, 50)},
        {"amdp_p90_ms", percentile(figures.times_ms, 90)},
        {"amdp_missed", figures.missed},
        {"agent_length_over_optimum", number(figures.agent_ratio())},
        {"chair_length_over_optimum", number(figures.block_optimum_ratio())},
        {"chair_length_over_lower_bound", number(figures.block_ratio())}};
  }
  out["amdp_log_log_slope"] = number(summary.amdp_slope);
  out["base_log_log_slope"] = number(summary.base_slope);
  for (const ScaleFloor& f : summary.floors) {
    out["floors"].push_back({{"name", f.name},
                             {"value", number(f.value)},
                             {"limit", f.limit},
                             {"measured", f.measured},
                             {"pass", f.pass}});
  }
  std::cout << out.dump(2) << "\n";
}

void write_scale_chart(const ScaleReport& report, const std::string& png_file) {
  // One line per planner and far/conjunctive goal kind, and AMDP's median over every room.
  std::map<std::string, LineChartSeries> lines;
  for (const ScaleResult& r : report.results) {
    if (!r.reached || r.kind == "agent_room" || r.kind == "block_room") continue;
    LineChartSeries& line = lines[chart_label(r)];
    line.label = chart_label(r);
    line.points.emplace_back(r.rooms, std::max(r.ms, 1e-4));
  }
  for (const auto& [rooms, figures] : summarise(report).sizes) {
    LineChartSeries& line = lines["AMDP every room (median)"];
    line.label = "AMDP every room (median)";
    line.points.emplace_back(rooms, std::max(median(figures.times_ms), 1e-4));
  }
  std::vector<LineChartSeries> series;
  for (auto& [label, line] : lines) series.push_back(std::move(line));
  LineChartOptions options;
  options.title = "plan time against building size (" +
                  std::string(report.cpu_clock ? "CPU" : "wall") + " clock)";
  options.x_label = "rooms";
  options.y_label = "ms";
  write_line_chart_png(png_file, series, options);
  std::cerr << "chart: " << png_file << "\n";
}

}  // namespace strata::cli
