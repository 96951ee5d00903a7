// `strata bench grounding`: grounding latency (p50 / p99) per grounder, training time and the
// wall time of the paper's full cross-validation; `--study`: the paper's planning-time study.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <iostream>
#include <limits>
#include <nlohmann/json.hpp>

#include "cli_command.hpp"
#include "grounder_cli.hpp"
#include "planning_time_study.hpp"
#include "strata/evaluation/statistics.hpp"
#include "strata/runtime/progress_bar.hpp"
#include "strata/stopwatch.hpp"

namespace strata::cli {

namespace {

const char* const kBenchGroundingUsage =
    "usage: strata bench grounding [--grounder NAME|all] [--corpus DIR] [--queries N]\n"
    "                              [--params k=v,...] [--clock wall|cpu] [--no-cv] [--json]\n"
    "                              [--repeat R] [--slowest N] [--quiet]\n"
    "       strata bench grounding --study [--corpus DIR] [--limit N] [--png FILE] [--json]\n"
    "\n"
    "Per grounder (default ibm2): training time on the whole corpus, ground() latency p50 / p99\n"
    "over N queries (default 2000, the corpus commands in turn, top 5), and the wall time of\n"
    "one trial of the paper's 10-fold cross-validation (skip with --no-cv).\n"
    "--clock cpu times each ground() call on the calling thread's CPU clock instead of the wall\n"
    "clock: single-thread latency without the time other processes take the core away.\n"
    "--repeat R grounds each query R times and keeps its fastest time: on a shared machine,\n"
    "the latency without the cold caches other processes leave behind (default 1).\n"
    "--slowest N lists the N slowest queries with their time (what the p99 is made of).\n"
    "--study: the paper's planning-time study: the commands Single-RNN grounds correctly under\n"
    "CV, planned with amdp, nh and base on worlds/cleanup.yaml and worlds/cleanup_large.yaml;\n"
    "time ratios, Wilcoxon signed-rank tests and a box plot (--png). --limit N uses every\n"
    "k-th correct command so that about N are planned (default 200; 0 = all).";

// The calling thread's CPU time in ms.
double thread_cpu_ms() {
  timespec now{};
  ::clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) * 1e3 + static_cast<double>(now.tv_nsec) * 1e-6;
}

nlohmann::json bench_one(PluginLoader* loader, const std::string& name, const Corpus& corpus,
                         const CvOrder& order, const std::string& params_flag, long long queries,
                         bool with_cv, bool cpu_clock, long long repeat, long long slowest,
                         bool quiet) {
  const PluginInfo info = loader->find(PluginKind::kGrounder, name);
  const std::map<std::string, ParameterValue> parameters = parse_parameter_list(info, params_flag);
  PluginPtr<Grounder> grounder =
      loader->instantiate_as<Grounder>(PluginKind::kGrounder, name, parameters, PluginContext{});
  TrainingData data;
  data.examples = corpus.all_examples();
  data.inventory = corpus.inventory();
  const auto train_start = std::chrono::steady_clock::now();
  {
    ProgressBar bar("training " + name, !quiet);
    TrainOptions options;
    options.progress = bar.callback();
    grounder->train(data, options);
  }
  const double train_ms = milliseconds_since(train_start);

  const GroundingWorld world = paper_grounding_world();
  std::vector<double> latencies_ms;
  latencies_ms.reserve(static_cast<std::size_t>(queries));
  long long refused = 0;
  std::string first_refusal;
  for (long long query = 0; query < queries; ++query) {
    const std::string& text =
        data.examples[static_cast<std::size_t>(query) % data.examples.size()].text;
    GroundingResult result;
    double fastest_ms = std::numeric_limits<double>::infinity();
    for (long long round = 0; round < repeat; ++round) {
      const auto start = std::chrono::steady_clock::now();
      const double cpu_start_ms = thread_cpu_ms();
      result = grounder->ground(text, world, 5);
      fastest_ms = std::min(fastest_ms,
                            cpu_clock ? thread_cpu_ms() - cpu_start_ms : milliseconds_since(start));
    }
    latencies_ms.push_back(fastest_ms);
    // A refusal is an answer (timed like any other); only an empty answer without one is odd.
    if (result.refused()) {
      if (refused++ == 0) first_refusal = "'" + text + "': " + result.refusal;
    } else if (result.hypotheses.empty() && !text.empty()) {
      std::cerr << "warning: " << name << " returned nothing for '" << text << "'\n";
    }
  }
  if (refused > 0) {
    std::cerr << name << " refused " << refused << " of " << queries << " queries (first "
              << first_refusal << ")\n";
  }
  nlohmann::json json = {{"grounder", name},
                         {"clock", cpu_clock ? "cpu" : "wall"},
                         {"parameters", describe_parameters(parameters)},
                         {"corpus_commands", corpus.size()},
                         {"train_s", train_ms / 1000.0},
                         {"queries", queries},
                         {"repeat", repeat},
                         {"refused", refused},
                         {"ground_p50_ms", percentile(latencies_ms, 50.0)},
                         {"ground_p99_ms", percentile(latencies_ms, 99.0)},
                         {"ground_max_ms", percentile(latencies_ms, 100.0)}};
  if (slowest > 0) {
    std::vector<std::size_t> by_time(latencies_ms.size());
    for (std::size_t i = 0; i < by_time.size(); ++i) by_time[i] = i;
    const std::size_t count = std::min(by_time.size(), static_cast<std::size_t>(slowest));
    std::partial_sort(
        by_time.begin(), by_time.begin() + static_cast<std::ptrdiff_t>(count), by_time.end(),
        [&](std::size_t a, std::size_t b) { return latencies_ms[a] > latencies_ms[b]; });
    nlohmann::json list = nlohmann::json::array();
    for (std::size_t i = 0; i < count; ++i) {
      const std::string& text = data.examples[by_time[i] % data.examples.size()].text;
      list.push_back({{"text", text}, {"ms", latencies_ms[by_time[i]]}});
    }
    json["slowest"] = list;
  }
  if (with_cv) {
    std::map<std::string, ParameterValue> cv_parameters = protocol_parameters(info, "paper");
    for (const auto& [key, value] : parameters) cv_parameters[key] = value;
    ProgressBar bar("cross-validating " + name, !quiet);
    EvaluationOptions options;
    options.trials = 1;
    options.progress = bar.callback();
    const EvaluationResult result = evaluate_paper_protocol(
        corpus, order, name, make_grounder_factory(loader, name, cv_parameters), options);
    bar.finish();
    json["cv_parameters"] = describe_parameters(cv_parameters);
    json["cv_wall_s"] = result.wall_s;
    json["cv_level_accuracy"] = result.level_accuracy * 100.0;
    json["cv_reward_accuracy"] = result.reward_accuracy * 100.0;
  }
  return json;
}

int run_bench_grounding(const std::vector<std::string>& args) {
  const Arguments arguments(args,
                            {"--grounder", "--corpus", "--queries", "--params", "--limit", "--png",
                             "--clock", "--repeat", "--slowest"},
                            {"--no-cv", "--json", "--quiet", "--study"});
  if (!arguments.positionals().empty())
    throw UsageError{"unexpected argument '" + arguments.positionals()[0] + "'"};
  const bool quiet = arguments.has("--quiet");
  const std::filesystem::path corpus_dir = resolve_corpus_dir(arguments.value("--corpus"));
  const Corpus corpus = read_corpus(corpus_dir);
  std::optional<CvOrder> order = read_cv_order(corpus_dir);
  if (!order) order = make_shuffled_cv_order(corpus, 1);

  if (arguments.has("--study")) {
    const long long limit = arguments.integer("--limit", 200);
    if (limit < 0) throw UsageError{"--limit must be >= 0"};
    return run_planning_time_study(corpus, *order, static_cast<std::size_t>(limit),
                                   arguments.value("--png"), arguments.has("--json"), quiet);
  }

  const long long queries = arguments.integer("--queries", 2000);
  const std::string clock = arguments.value("--clock", "wall");
  if (clock != "wall" && clock != "cpu")
    throw UsageError{"--clock must be wall or cpu, not '" + clock + "'"};
  if (queries < 1) throw UsageError{"--queries must be >= 1"};
  const long long repeat = arguments.integer("--repeat", 1);
  if (repeat < 1) throw UsageError{"--repeat must be >= 1"};
  const long long slowest = arguments.integer("--slowest", 0);
  if (slowest < 0) throw UsageError{"--slowest must be >= 0"};
  PluginLoader loader;
  const std::vector<std::string> names =
      resolve_grounder_names(&loader, arguments.value("--grounder", "ibm2"));
  nlohmann::json results = nlohmann::json::array();
  for (const std::string& name : names) {
    const nlohmann::json result =
        bench_one(&loader, name, corpus, *order, arguments.value("--params"), queries,
                  !arguments.has("--no-cv"), clock == "cpu", repeat, slowest, quiet);
    if (!arguments.has("--json")) {
      std::printf(
          "%-11s train %8.3f s   ground p50 %8.3f ms  p99 %8.3f ms  (%lld queries, %s clock%s)",
          name.c_str(), result["train_s"].get<double>(), result["ground_p50_ms"].get<double>(),
          result["ground_p99_ms"].get<double>(), queries, clock.c_str(),
          repeat > 1 ? (", fastest of " + std::to_string(repeat)).c_str() : "");
      if (result.contains("cv_wall_s")) {
        std::printf("   full CV (10 folds) %7.2f s  [level %.2f %%, reward %.2f %%]",
                    result["cv_wall_s"].get<double>(), result["cv_level_accuracy"].get<double>(),
                    result["cv_reward_accuracy"].get<double>());
      }
      std::printf("\n");
      if (result.contains("slowest")) {
        for (const nlohmann::json& query : result["slowest"])
          std::printf("  %8.3f ms  %s\n", query["ms"].get<double>(),
                      query["text"].get<std::string>().c_str());
      }
      std::fflush(stdout);
    }
    results.push_back(result);
  }
  if (arguments.has("--json"))
    std::cout << (results.size() == 1 ? results[0] : results).dump(2) << "\n";
  return 0;
}

const BenchRegistration bench_grounding_registration(
    "grounding", Command{"grounding latency, training and CV time; --study", kBenchGroundingUsage,
                         run_bench_grounding});

}  // namespace

}  // namespace strata::cli
