// Planning-time study: ground with Single-RNN under CV, plan the correct ones three ways.
#include "planning_time_study.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli_command.hpp"
#include "grounder_cli.hpp"
#include "strata/evaluation/box_plot.hpp"
#include "strata/evaluation/statistics.hpp"
#include "strata/runtime/progress_bar.hpp"
#include "strata/runtime/session.hpp"

namespace strata::cli {

namespace fs = std::filesystem;

namespace {

const char* const kPlanners[] = {"amdp", "nh", "base"};

fs::path find_world(const std::string& file_name) {
  std::vector<fs::path> candidates = {fs::path("worlds") / file_name,
                                      fs::path("../worlds") / file_name};
  if (const char* source = std::getenv("STRATA_SOURCE_DIR"); source != nullptr && *source != '\0') {
    candidates.push_back(fs::path(source) / "worlds" / file_name);
  }
  for (const fs::path& candidate : candidates) {
    if (fs::exists(candidate)) return candidate;
  }
  throw UsageError{"--study needs worlds/" + file_name +
                   " (run from the source tree or set STRATA_SOURCE_DIR)"};
}

struct Timings {
  std::vector<double> plan_ms[3];  ///< per planner, per command (only commands all three reached)
  int failures = 0;
};

}  // namespace

int run_planning_time_study(const Corpus& corpus, const CvOrder& order, std::size_t limit,
                            const std::string& png, bool json_output, bool quiet) {
  PluginLoader loader;
  const PluginInfo info = loader.find(PluginKind::kGrounder, "single_rnn");
  const std::map<std::string, ParameterValue> parameters = protocol_parameters(info, "paper");
  // 1. Which commands does Single-RNN ground correctly under the paper's CV?
  EvaluationOptions options;
  options.trials = 1;
  options.keep_predictions = true;
  EvaluationResult cv;
  {
    ProgressBar bar("cross-validating single_rnn", !quiet);
    options.progress = bar.callback();
    cv = evaluate_paper_protocol(corpus, order, "single_rnn",
                                 make_grounder_factory(&loader, "single_rnn", parameters), options);
  }
  std::vector<std::string> goals;
  double ground_s = 0.0;
  std::size_t grounded = 0;
  for (const FoldResult& fold : cv.trials[0].folds) {
    ground_s += fold.ground_s;
    grounded += fold.predictions.size();
    for (const ItemPrediction& prediction : fold.predictions) {
      if (prediction.reward_correct)
        goals.push_back(to_string(prediction.gold_level) + " " + prediction.gold_label);
    }
  }
  const std::size_t correct = goals.size();
  const std::size_t stride = limit == 0 || correct <= limit ? 1 : (correct + limit - 1) / limit;
  std::vector<std::string> chosen;
  for (std::size_t index = 0; index < correct; index += stride) chosen.push_back(goals[index]);
  const double ground_ms = grounded == 0 ? 0.0 : ground_s * 1000.0 / static_cast<double>(grounded);

  // 2. Plan each with the three planners on both maps.
  nlohmann::json json = {{"correctly_grounded", correct},
                         {"planned", chosen.size()},
                         {"cv_reward_accuracy", cv.reward_accuracy * 100.0},
                         {"ground_mean_ms", ground_ms}};
  std::vector<BoxPlotSeries> boxes;
  for (const char* world_name : {"cleanup.yaml", "cleanup_large.yaml"}) {
    SessionOptions session_options;
    session_options.train_missing_model = false;
    const std::unique_ptr<Session> session = Session::open(find_world(world_name), session_options);
    Timings timings;
    ProgressBar bar(std::string("planning on ") + world_name, !quiet);
    for (std::size_t index = 0; index < chosen.size(); ++index) {
      double times[3] = {0.0, 0.0, 0.0};
      bool all_reached = true;
      for (int planner = 0; planner < 3; ++planner) {
        session->reset();
        RunRequest request;
        request.goal = chosen[index];
        request.planner_id = kPlanners[planner];
        const RunReport report = session->run(request);
        all_reached = all_reached && report.reached();
        times[planner] = ground_ms + report.plan_ms();
      }
      if (all_reached) {
        for (int planner = 0; planner < 3; ++planner)
          timings.plan_ms[planner].push_back(times[planner]);
      } else {
        ++timings.failures;
      }
      bar.update(static_cast<std::int64_t>(index + 1), static_cast<std::int64_t>(chosen.size()));
    }
    bar.finish();
    nlohmann::json world = {{"world", world_name},
                            {"commands", timings.plan_ms[0].size()},
                            {"failures", timings.failures}};
    if (!timings.plan_ms[0].empty()) {
      for (int planner = 0; planner < 3; ++planner) {
        world[std::string(kPlanners[planner]) + "_median_ms"] = median(timings.plan_ms[planner]);
      }
      for (int planner = 1; planner < 3; ++planner) {
        std::vector<double> ratios;
        for (std::size_t i = 0; i < timings.plan_ms[0].size(); ++i) {
          ratios.push_back(timings.plan_ms[planner][i] / std::max(1e-6, timings.plan_ms[0][i]));
        }
        const WilcoxonSignedRank test =
            wilcoxon_signed_rank(timings.plan_ms[planner], timings.plan_ms[0]);
        const std::string key = std::string(kPlanners[planner]) + "_over_amdp";
        world[key] = {{"median_ratio", median(ratios)},
                      {"wilcoxon_z", test.z},
                      {"wilcoxon_p", test.p_value},
                      {"pairs", test.pairs}};
        const std::string map_name = std::string(world_name) == "cleanup.yaml" ? "9x9" : "17x17";
        boxes.push_back(
            BoxPlotSeries{(planner == 1 ? "NH/AMDP " : "BASE/AMDP ") + map_name, ratios});
      }
    }
    json["worlds"].push_back(world);
  }
  if (json_output) {
    std::cout << json.dump(2) << "\n";
  } else {
    std::printf(
        "Single-RNN CV: %zu commands grounded correctly (reward %.2f %%); planned %zu; mean ground "
        "%.3f ms\n",
        correct, cv.reward_accuracy * 100.0, chosen.size(), ground_ms);
    for (const nlohmann::json& world : json["worlds"]) {
      std::printf("%s: %d commands (%d not reached by all three)\n",
                  world["world"].get<std::string>().c_str(), world["commands"].get<int>(),
                  world["failures"].get<int>());
      if (!world.contains("amdp_median_ms")) continue;
      std::printf("  median ground+plan ms: amdp %.3f  nh %.3f  base %.3f\n",
                  world["amdp_median_ms"].get<double>(), world["nh_median_ms"].get<double>(),
                  world["base_median_ms"].get<double>());
      for (const char* key : {"nh_over_amdp", "base_over_amdp"}) {
        std::printf("  %-15s median ratio %.2f   Wilcoxon z %.2f  p %.3g  (%d pairs)\n", key,
                    world[key]["median_ratio"].get<double>(),
                    world[key]["wilcoxon_z"].get<double>(), world[key]["wilcoxon_p"].get<double>(),
                    world[key]["pairs"].get<int>());
      }
    }
  }
  if (!png.empty() && !boxes.empty()) {
    BoxPlotOptions plot;
    plot.title =
        "Ground + plan time relative to AMDP, per command (9x9 = paper map, 17x17 = doubled)";
    plot.y_label = "time ratio";
    plot.reference_lines = {1.0};
    write_box_plot_png(png, boxes, plot);
    if (!json_output) std::printf("wrote %s\n", png.c_str());
  }
  return 0;
}

}  // namespace strata::cli
