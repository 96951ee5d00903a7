// `strata run WORLD`: interpret and execute a goal or commands in a world.
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli_command.hpp"
#include "scene_outputs.hpp"
#include "strata/domain/cleanup_domain.hpp"
#include "strata/runtime/map_renderer.hpp"
#include "strata/runtime/progress_bar.hpp"
#include "strata/runtime/report_json.hpp"
#include "strata/runtime/session.hpp"

namespace strata::cli {
namespace {

namespace fs = std::filesystem;

constexpr const char* kRunUsage =
    "usage: strata run WORLD [--goal GOAL | --command TEXT] [options]\n"
    "  Interprets a goal or a command in the world and executes it on the world's body.\n"
    "  With neither --goal nor --command, reads commands from standard input, one per line.\n"
    "\n"
    "  --goal GOAL          a formal goal, level first: \"L2 blockInRegion block0 roomIsBlue\",\n"
    "                       or goals run in order: \"L2 agentInRegion agent0 roomIsRed ; L0 "
    "goNorth\"\n"
    "  --command TEXT       natural language: \"take the chair to the blue room\"\n"
    "  --planner ID         a planner ID of the world (default: the world's default, e.g. amdp)\n"
    "  --body ID            a body ID of the world\n"
    "  --grounder ID        a grounder ID of the world\n"
    "  --min-confidence P   reject commands whose best reading is below P (default: the world's)\n"
    "  --corpus DIR         corpus to train a missing grounder model from\n"
    "  --json               one JSON object per goal/command on stdout\n"
    "  --png FILE           draw the map and the trajectory\n"
    "  --video FILE         record a top-down video (bodies that can: turtlebot)\n"
    "  --realtime           pace a simulated body to real time\n"
    "  --record FILE        record the run as MCAP (map, pose, plan, primitives, command log;\n"
    "                       simulated time) for Foxglove or `strata replay`\n"
    "  exit status: 0 when every goal was reached, 1 when one was not, 2 on bad usage,\n"
    "  3 when a command or goal was refused (not executed: e.g. it names something the world "
    "lacks)";

/// One JSON line; bytes that are not UTF-8 (a command is user text) become U+FFFD instead of
/// aborting the run.
std::string json_line(const nlohmann::json& json) {
  return json.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

/// --min-confidence: a probability, like the world's min_confidence key.
double confidence_flag(const Arguments& arguments) {
  const double value = arguments.number("--min-confidence", 0.0);
  if (!std::isfinite(value) || value < 0.0 || value > 1.0) {
    throw UsageError{"--min-confidence: expected a probability in [0, 1], got '" +
                     arguments.value("--min-confidence") + "'"};
  }
  return value;
}

void print_grounding(const GroundingReport& grounding) {
  if (grounding.hypotheses.empty()) {
    std::cout << "grounding none (" << grounding.message << ")\n";
    return;
  }
  std::cout << "grounding " << to_string(grounding.hypotheses.front().level) << " "
            << grounding.hypotheses.front().label << "  p=" << grounding.probability << "  ("
            << grounding.ground_ms << " ms)\n";
  for (std::size_t i = 1; i < grounding.hypotheses.size() && i < 3; ++i) {
    std::cout << "          or " << to_string(grounding.hypotheses[i].level) << " "
              << grounding.hypotheses[i].label << "  p=" << grounding.hypotheses[i].probability
              << "\n";
  }
}

void print_human(const RunReport& report, const std::string& text, double wall_s) {
  std::cout << "input     " << text << "\n";
  if (report.grounding) print_grounding(*report.grounding);
  if (report.rejected) {
    std::cout << (report.grounding ? "rejected  " : "error     ") << report.reason << "\n";
    return;
  }
  for (const GoalRun& goal : report.goals) {
    std::cout << "goal      " << to_string(goal.lifted) << "  ->  " << to_string(goal.grounded)
              << "  (" << (goal.execution.reached ? "reached" : "not reached") << ", "
              << goal.execution.steps << " steps)\n";
  }
  std::cout << "planner   " << report.planner_id << ": " << report.plan_ms() << " ms"
            << (report.replans() > 0 ? " (" + std::to_string(report.replans()) + " replans)" : "")
            << "\n";
  std::cout << "body      " << report.body_id << ": " << report.steps() << " steps";
  if (const auto it = report.telemetry.find("sim_s"); it != report.telemetry.end()) {
    std::cout << ", " << it->second << " s simulated";
  }
  std::cout << ", " << wall_s << " s wall\n";
  const std::vector<PlanStep> executed = report.executed();
  if (!executed.empty()) {
    std::cout << "actions  ";
    for (const PlanStep& step : executed) std::cout << " " << to_string(step.action);
    std::cout << "\n";
  }
  std::cout << "final     " << to_string(report.states().back()) << "\n";
  std::cout << "reached   " << (report.reached() ? "yes" : "no") << "\n";
  if (!report.reached()) std::cout << "failure   " << report.failure() << "\n";
}

int run_world(const std::vector<std::string>& args) {
  const Arguments arguments(args,
                            {"--goal", "--command", "--planner", "--body", "--grounder",
                             "--min-confidence", "--corpus", "--png", "--video", "--record"},
                            {"--json", "--realtime"});
  if (arguments.positionals().size() != 1) throw UsageError{"give exactly one world file"};
  if (arguments.has("--goal") && arguments.has("--command"))
    throw UsageError{"give --goal or --command, not both"};
  for (const char* flag : {"--goal", "--command"}) {
    if (arguments.has(flag) &&
        arguments.value(flag).find_first_not_of(" \t\r\n") == std::string::npos) {
      throw UsageError{std::string(flag) + " is empty: give the text to run"};
    }
  }
  SessionOptions options;
  options.body_id = arguments.value("--body");
  options.grounder_id = arguments.value("--grounder");
  options.corpus_dir = arguments.value("--corpus");
  if (arguments.has("--realtime")) options.body_overrides["realtime"] = true;
  std::unique_ptr<ProgressBar> progress;  // made on first use: most runs train nothing
  options.training_progress = [&](std::int64_t done, std::int64_t total) {
    if (!progress) progress = std::make_unique<ProgressBar>("training grounder");
    progress->update(done, total);
  };
  const std::unique_ptr<Session> session = Session::open(arguments.positionals()[0], options);
  if (arguments.has("--video")) {
    std::string error;
    if (!session->body().start_recording(arguments.value("--video"), &error)) {
      throw std::runtime_error("--video: " + error);
    }
  }
  SceneOutputs scene = open_scene_outputs(*session, "", arguments.value("--record"), true);
  int commands_run = 0;
  std::optional<double> min_confidence;
  if (arguments.has("--min-confidence")) min_confidence = confidence_flag(arguments);
  // Load (or train) the grounder before any command is timed: its training is not the body's.
  if (!arguments.has("--goal")) session->grounder();
  const bool json = arguments.has("--json");
  bool all_reached = true;
  bool any_rejected = false;
  std::vector<WorldState> all_states;
  std::string last_input;
  const auto run_one = [&](RunRequest request, const std::string& text) {
    request.planner_id = arguments.value("--planner");
    request.min_confidence = min_confidence;
    const std::string command_id = "run-" + std::to_string(++commands_run);
    if (scene.scene) show_run(&request, scene.scene.get(), command_id);
    const auto start = std::chrono::steady_clock::now();
    const RunReport report = session->run(request);
    if (scene.scene) {
      CommandResult result;
      result.id = command_id;
      result.text = text;
      fill_command_result(report, &result);
      scene.scene->result(result);
    }
    const double wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (json) {
      std::cout << json_line(run_report_json(report, text, wall_s)) << std::endl;
    } else {
      print_human(report, text, wall_s);
    }
    all_reached = all_reached && report.reached();
    any_rejected = any_rejected || report.rejected;
    last_input = text;
    if (!arguments.has("--png")) return;  // the states are kept only to draw them
    const std::vector<WorldState> states = report.states();
    if (all_states.empty())
      all_states = states;
    else if (states.size() > 1)
      all_states.insert(all_states.end(), states.begin() + 1, states.end());
  };
  if (arguments.has("--goal")) {
    RunRequest request;
    request.goal = arguments.value("--goal");
    run_one(request, request.goal);
  } else if (arguments.has("--command")) {
    RunRequest request;
    request.command = arguments.value("--command");
    run_one(request, request.command);
  } else {
    const bool interactive = ::isatty(STDIN_FILENO) != 0;
    if (interactive)
      std::cerr << "strata: type commands, one per line (Ctrl-D to end)\n> " << std::flush;
    std::string line;
    while (std::getline(std::cin, line)) {
      if (line.find_first_not_of(" \t\r") != std::string::npos) {
        RunRequest request;
        request.command = line;
        // Each line stands alone: one that fails to run is reported and the next one is read.
        try {
          run_one(request, line);
        } catch (const std::exception& error) {
          all_reached = false;
          if (json) {
            std::cout << json_line({{"input", line}, {"reached", false}, {"error", error.what()}})
                      << std::endl;
          } else {
            std::cout << "input     " << line << "\nerror     " << error.what() << "\n";
          }
        }
        if (!json) std::cout << "\n";
      }
      if (interactive) std::cerr << "> " << std::flush;
    }
  }
  session->body().stop_recording();
  scene.close(false);
  if (arguments.has("--png")) {
    RenderOptions render;
    render.title = fs::path(arguments.positionals()[0]).filename().string() + ": " + last_input;
    const std::vector<BodyPose> trajectory = session->body().trajectory();
    render_run_png(
        arguments.value("--png"), session->hierarchy(), all_states,
        session->body().action_set() == ActionSet::kCardinal ? std::vector<BodyPose>{} : trajectory,
        render);
  }
  if (any_rejected) return 3;
  return all_reached ? 0 : 1;
}

const Registration run_registration("run",
                                    Command{"interpret and execute a goal or commands in a world",
                                            kRunUsage, run_world});

}  // namespace
}  // namespace strata::cli
