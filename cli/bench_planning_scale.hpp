#pragma once
// `strata bench planning --scale`: AMDP and BASE in generated buildings of growing size.

#include <string>
#include <vector>

#include "cli_command.hpp"

namespace strata::cli {

int run_bench_planning_scale(const Arguments& arguments);

/// The 1-minute load average, or -1 where /proc/loadavg is missing (printed beside timings).
double load_average();

/// One planned goal of the scale benchmark.
struct ScaleResult {
  int rooms = 0;
  int blocks = 0;
  std::string kind;  ///< agent_far, block_far, conjunction, agent_room, block_room
  std::string planner;
  std::string goal;
  double ms = 0.0;
  std::int64_t backups = 0;
  int steps = 0;
  bool reached = false;
  /// agent goals: the agent's breadth-first steps on the grid (the block ignored), the optimum
  /// unless the block stands in the way; block goals: steps to reach the block plus the block's
  /// own breadth-first steps, a lower bound. -1 when not computed.
  int bound = -1;
  /// block goals: the breadth-first optimum over agent x block x facing, in buildings of at
  /// most 20 M such states (100 rooms: 12.7 M); -1 when not computed.
  int optimum = -1;
  std::string failure;
};

/// Per size, the floors of issue 14 and the slopes, from the results; printed or as JSON.
struct ScaleReport {
  std::vector<ScaleResult> results;
  bool cpu_clock = false;
  double load_before = -1.0;
  double load_after = -1.0;
};

void print_scale_report(const ScaleReport& report);
void print_scale_report_json(const ScaleReport& report);
/// Time against rooms, log-log: one line per planner and goal kind, a marker per size.
void write_scale_chart(const ScaleReport& report, const std::string& png_file);

}  // namespace strata::cli
