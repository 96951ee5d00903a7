// `strata eval`: the paper's grounding evaluations (Fig. 5 cross-validation, Fig. 4 levels).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli_command.hpp"
#include "grounder_cli.hpp"
#include "strata/evaluation/eval_chart.hpp"
#include "strata/evaluation/paper_figures.hpp"
#include "strata/runtime/atomic_text_file.hpp"
#include "strata/runtime/progress_bar.hpp"
#include "strata/runtime/report_json.hpp"

namespace strata::cli {

namespace {

const char* const kEvalUsage =
    "usage: strata eval --grounder NAME|all [--corpus DIR]\n"
    "                   [--protocol paper|cross-level|unseen-goal|recoloured]\n"
    "                   [--trials N] [--folds N] [--threads N] [--seed N] [--params k=v,...]\n"
    "                   [--arrangement ibm2|single-rnn] [--json] [--png FILE] [--quiet]\n"
    "                   [--mistakes FILE]\n"
    "\n"
    "--protocol paper (default): the paper's 10-fold cross-validation with its exact folds\n"
    "  (cv_order.json; a seeded shuffle for corpora without one), level and reward (exact\n"
    "  level + goal) accuracy per fold, per trial (default 3) and their mean (Fig. 5).\n"
    "--protocol cross-level: train on level X, evaluate on level Y (Fig. 4; default 5 runs).\n"
    "  --arrangement: how the paper split the levels for its IBM2 runs (reshuffled training,\n"
    "  all of Y tested) or its Single-RNN runs (training in file order, the last 10 % of Y\n"
    "  tested); default single-rnn for the single_rnn grounder, ibm2 for the others.\n"
    "--protocol unseen-goal: leave one goal out (every level's form of it) of training, test on\n"
    "  its commands; exact accuracy per goal and the mean per level (default 1 trial). Closed-set\n"
    "  grounders cannot name a goal they never saw.\n"
    "--protocol recoloured: the paper's folds with every colour word of the test commands, their\n"
    "  gold goals and the world replaced by colours absent from the corpus (red -> magenta, ...).\n"
    "paper and recoloured also print the calibration: expected calibration error, and per\n"
    "  min_confidence how many commands would be refused, with the suggested default.\n"
    "Each grounder runs with the paper's settings for the protocol (whitespace tokens; ibm2:\n"
    "additive scorer for Fig. 5, sampled scorer without level tag for Fig. 4); --params\n"
    "overrides them. --grounder all = ibm2, multi_nn, multi_rnn, single_rnn, lifted (those\n"
    "installed).\n"
    "--json prints one object per grounder (an array for several); accuracies in percent.\n"
    "--png FILE draws a chart with the paper's numbers as markers.\n"
    "--mistakes FILE writes every command graded wrong (paper, recoloured, unseen-goal) as TSV:\n"
    "  grounder, trial, fold, level, row, gold label, read level, read label, probability,\n"
    "  refused, text; the file is written whole, then renamed into place.";

double percent(double fraction) {
  return fraction * 100.0;
}

void print_paper_result(const EvaluationResult& result) {
  for (const TrialResult& trial : result.trials) {
    std::printf("  trial %d  folds (level / reward %%):", trial.trial);
    for (std::size_t index = 0; index < trial.folds.size(); ++index) {
      std::printf("%s %.2f/%.2f", index % 5 == 0 ? "\n   " : "",
                  percent(trial.folds[index].level_accuracy),
                  percent(trial.folds[index].reward_accuracy));
    }
    std::printf("\n  trial %d  mean  level %.2f %%  reward %.2f %%\n", trial.trial,
                percent(trial.level_accuracy), percent(trial.reward_accuracy));
  }
  std::printf("  MEAN over %zu trial(s): level %.2f %%  reward %.2f %%", result.trials.size(),
              percent(result.level_accuracy), percent(result.reward_accuracy));
  if (const auto paper = paper_fig5(result.grounder); paper && result.protocol == "paper")
    std::printf("   (paper: %.2f / %.2f)", paper->level, paper->reward);
  std::printf("   wall %.2f s\n", result.wall_s);
}

void print_calibration(const EvaluationResult& result) {
  const Calibration& calibration = result.calibration;
  std::printf(
      "  calibration: expected calibration error %.2f %%; refused as naming something absent "
      "%.2f %%\n",
      percent(calibration.expected_calibration_error), percent(calibration.refused_by_grounder));
  std::printf("  min_confidence  refused %%  right-but-refused %%  accuracy of the rest %%\n");
  for (const CalibrationPoint& point : calibration.curve) {
    const int step = static_cast<int>(point.threshold * 100.0 + 0.5);
    if (step % 10 != 0 && std::abs(point.threshold - calibration.suggested_min_confidence) > 1e-9)
      continue;
    std::printf("  %14.2f  %9.2f  %19.2f  %20.2f%s\n", point.threshold, percent(point.refused),
                percent(point.correct_refused), percent(point.accepted_accuracy),
                std::abs(point.threshold - calibration.suggested_min_confidence) < 1e-9
                    ? "   <- suggested default (refuses <= 1.5 %)"
                    : "");
  }
}

void print_unseen_goal_result(const EvaluationResult& result) {
  for (const TrialResult& trial : result.trials) {
    std::printf("  trial %d, exact accuracy %% per left-out goal:\n", trial.trial);
    for (const FoldResult& fold : trial.folds)
      std::printf("    %-72s %4d cmds  %6.2f\n", fold.goal.c_str(), fold.items,
                  percent(fold.reward_accuracy));
  }
  std::printf("  MEAN over goals: L0 %.2f %%  L1 %.2f %%  L2 %.2f %%   wall %.2f s\n",
              percent(result.unseen_goal_accuracy[0]), percent(result.unseen_goal_accuracy[1]),
              percent(result.unseen_goal_accuracy[2]), result.wall_s);
}

void print_cross_level_result(const EvaluationResult& result) {
  const auto paper = paper_fig4(result.grounder);
  std::printf(
      "  reward accuracy %%, mean of %zu run(s); rows = trained on, columns = evaluated on%s\n",
      result.trials.size(), paper ? " (paper in brackets)" : "");
  std::printf("            eval L0          eval L1          eval L2\n");
  for (int row = 0; row < 3; ++row) {
    std::printf("  train L%d", row);
    for (int column = 0; column < 3; ++column) {
      if (paper) {
        std::printf("  %6.2f [%6.2f]", percent(result.cross_level[row][column]),
                    (*paper)[row][column]);
      } else {
        std::printf("  %6.2f         ", percent(result.cross_level[row][column]));
      }
    }
    std::printf("\n");
  }
  std::printf("  wall %.2f s\n", result.wall_s);
}

// One TSV row per wrongly graded item, for error analysis.
std::string mistakes_tsv(const EvaluationResult& result) {
  std::string out;
  const auto clean = [](std::string text) {
    for (char& c : text)
      if (c == '\t' || c == '\n' || c == '\r') c = ' ';
    return text;
  };
  for (const TrialResult& trial : result.trials) {
    for (const FoldResult& fold : trial.folds) {
      for (const ItemPrediction& item : fold.predictions) {
        if (item.reward_correct) continue;
        out += result.grounder + "\t" + std::to_string(trial.trial) + "\t" +
               std::to_string(fold.fold) + "\tL" +
               std::to_string(static_cast<int>(item.gold_level)) + "\t" + std::to_string(item.row) +
               "\t" + item.gold_label + "\t" +
               (item.predicted_label.empty()
                    ? std::string("-")
                    : "L" + std::to_string(static_cast<int>(item.predicted_level))) +
               "\t" + (item.predicted_label.empty() ? "-" : item.predicted_label) + "\t" +
               std::to_string(item.probability) + "\t" + (item.refused ? "refused" : "-") + "\t" +
               clean(item.text) + "\n";
      }
    }
  }
  return out;
}

int run_eval(const std::vector<std::string>& args) {
  const Arguments arguments(
      args,
      {"--grounder", "--corpus", "--protocol", "--trials", "--folds", "--threads", "--seed",
       "--params", "--png", "--arrangement", "--mistakes"},
      {"--json", "--quiet"});
  if (!arguments.positionals().empty())
    throw UsageError{"unexpected argument '" + arguments.positionals()[0] + "'"};
  const std::string protocol = arguments.value("--protocol", "paper");
  if (protocol != "paper" && protocol != "cross-level" && protocol != "unseen-goal" &&
      protocol != "recoloured") {
    throw UsageError{"--protocol must be paper, cross-level, unseen-goal or recoloured, got '" +
                     protocol + "'"};
  }
  const bool paper_folds = protocol == "paper" || protocol == "recoloured";
  const std::string arrangement = arguments.value("--arrangement");
  if (!arrangement.empty() && arrangement != "ibm2" && arrangement != "single-rnn") {
    throw UsageError{"--arrangement must be ibm2 or single-rnn, got '" + arrangement + "'"};
  }
  if (!arrangement.empty() && protocol != "cross-level") {
    throw UsageError{"--arrangement applies to --protocol cross-level only"};
  }
  EvaluationOptions options;
  options.trials = static_cast<int>(arguments.integer("--trials", paper_folds                 ? 3
                                                                  : protocol == "unseen-goal" ? 1
                                                                                              : 5));
  options.recoloured = protocol == "recoloured";
  options.folds = static_cast<int>(arguments.integer("--folds", 10));
  options.threads = static_cast<int>(arguments.integer("--threads", 0));
  const long long seed = arguments.integer("--seed", 1);
  if (options.trials < 1 || options.trials > 100) throw UsageError{"--trials must be in 1..100"};
  if (options.folds < 1 || options.folds > 10) throw UsageError{"--folds must be in 1..10"};
  if (options.threads < 0) throw UsageError{"--threads must be >= 0"};
  if (seed < 0) throw UsageError{"--seed must be >= 0"};
  options.seed = static_cast<std::uint64_t>(seed);
  const std::string mistakes_file = arguments.value("--mistakes");
  if (!mistakes_file.empty() && protocol == "cross-level")
    throw UsageError{"--mistakes applies to the paper, recoloured and unseen-goal protocols"};
  options.keep_predictions = !mistakes_file.empty();
  const bool json_output = arguments.has("--json");
  const bool quiet = arguments.has("--quiet");

  const std::filesystem::path corpus_dir = resolve_corpus_dir(arguments.value("--corpus"));
  const Corpus corpus = read_corpus(corpus_dir);
  std::optional<CvOrder> order = read_cv_order(corpus_dir);
  std::string folds_from = "cv_order.json";
  if (!order) {
    order = make_shuffled_cv_order(corpus, options.seed);
    folds_from = "seeded shuffle (seed " + std::to_string(options.seed) + ")";
    if (!quiet)
      std::cerr << "note: no cv_order.json in " << corpus_dir.string() << ": folds from a "
                << folds_from << "\n";
  }

  PluginLoader loader;
  const std::vector<std::string> names =
      resolve_grounder_names(&loader, arguments.value("--grounder"));
  std::vector<EvaluationResult> results;
  nlohmann::json json_results = nlohmann::json::array();
  for (const std::string& name : names) {
    const PluginInfo info = loader.find(PluginKind::kGrounder, name);
    std::map<std::string, ParameterValue> parameters =
        protocol_parameters(info, paper_folds || protocol == "unseen-goal" ? "paper" : protocol);
    for (const auto& [key, value] : parse_parameter_list(info, arguments.value("--params")))
      parameters[key] = value;
    // The paper split the levels one way for IBM2 and another for Single-RNN (spec §2.9).
    const bool single_rnn_split =
        arrangement.empty() ? name == "single_rnn" : arrangement == "single-rnn";
    const CrossLevelArrangement cross_level_arrangement =
        single_rnn_split ? CrossLevelArrangement::kSingleRnn : CrossLevelArrangement::kIbm2;
    if (!json_output) {
      const std::string protocol_text =
          protocol != "cross-level"
              ? protocol
              : protocol + " (" + to_string(cross_level_arrangement) + " arrangement)";
      std::printf("%s (%s): %s protocol, %d fold(s) x %d trial(s), corpus %s, folds from %s\n",
                  name.c_str(), describe_parameters(parameters).c_str(), protocol_text.c_str(),
                  paper_folds                 ? options.folds
                  : protocol == "unseen-goal" ? 0
                                              : 9,
                  options.trials, corpus_dir.string().c_str(),
                  paper_folds || !single_rnn_split ? folds_from.c_str() : "file order");
      std::fflush(stdout);
    }
    ProgressBar bar("evaluating " + name, !quiet);
    EvaluationOptions run_options = options;
    run_options.progress = bar.callback();
    run_options.cross_level_arrangement = cross_level_arrangement;
    const GrounderFactory factory = make_grounder_factory(&loader, name, parameters);
    EvaluationResult result =
        paper_folds ? evaluate_paper_protocol(corpus, *order, name, factory, run_options)
        : protocol == "unseen-goal"
            ? evaluate_unseen_goal(corpus, name, factory, run_options)
            : evaluate_cross_level(corpus, *order, name, factory, run_options);
    bar.finish();
    if (json_output) {
      json_results.push_back(evaluation_json(result, parameters, corpus_dir, folds_from));
    } else if (paper_folds) {
      print_paper_result(result);
      print_calibration(result);
    } else if (protocol == "unseen-goal") {
      print_unseen_goal_result(result);
    } else {
      print_cross_level_result(result);
    }
    results.push_back(std::move(result));
  }
  if (!mistakes_file.empty()) {
    std::string tsv =
        "grounder\ttrial\tfold\tlevel\trow\tgold\tread_level\tread\tprobability\trefused\ttext\n";
    std::size_t rows = 0;
    for (const EvaluationResult& result : results) {
      const std::string part = mistakes_tsv(result);
      rows += static_cast<std::size_t>(std::count(part.begin(), part.end(), '\n'));
      tsv += part;
    }
    write_text_file_atomically(mistakes_file, tsv);
    if (!json_output) std::cout << "wrote " << rows << " mistakes to " << mistakes_file << "\n";
  }
  if (json_output)
    std::cout << (json_results.size() == 1 ? json_results[0] : json_results).dump(2) << "\n";
  if (arguments.has("--png")) {
    write_evaluation_chart(results, arguments.value("--png"));
    if (!json_output) std::cout << "wrote " << arguments.value("--png") << "\n";
  }
  return 0;
}

const Registration eval_registration(
    "eval",
    Command{"the paper's grounding evaluations (Fig. 5 CV, Fig. 4 levels)", kEvalUsage, run_eval});

}  // namespace

}  // namespace strata::cli
