// The paper's 10-fold cross-validation on the paper's corpus (skipped without it): IBM2 with the
// paper's scorer reproduces Fig. 5; Single-RNN (when built) reaches the reward floor.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "grounding_test_support.hpp"
#include "strata/evaluation/evaluation.hpp"
#include "strata_testing/run_cli.hpp"
#include "strata_testing/scratch_file.hpp"

namespace strata {
namespace {

using testing::paper_corpus_dir;

struct PaperData {
  Corpus corpus;
  CvOrder order;
};

std::optional<PaperData> load_paper_data() {
  const std::filesystem::path dir = paper_corpus_dir();
  if (dir.empty() || !std::filesystem::exists(dir / "cv_order.json")) return std::nullopt;
  return PaperData{read_corpus(dir), *read_cv_order(dir)};
}

GrounderFactory factory(PluginLoader* loader, const std::string& name,
                        std::map<std::string, ParameterValue> params) {
  return [loader, name, params]() { return testing::make_grounder(loader, name, params); };
}

TEST(PaperCrossValidation, FoldsAreThePapers) {
  const auto data = load_paper_data();
  if (!data)
    GTEST_SKIP()
        << "STRATA_CORPUS is unset (or has no cv_order.json): the paper's corpus is needed";
  PluginLoader loader;
  EvaluationOptions options;
  options.trials = 1;
  options.folds = 1;
  options.keep_predictions = true;
  const EvaluationResult result = evaluate_paper_protocol(
      data->corpus, data->order, "ibm2",
      factory(&loader, "ibm2",
              {{"scorer", std::string("additive")}, {"tokenizer", std::string("whitespace")}}),
      options);
  ASSERT_EQ(result.trials.size(), 1U);
  ASSERT_EQ(result.trials[0].folds.size(), 1U);
  const FoldResult& fold = result.trials[0].folds[0];
  EXPECT_EQ(fold.items, 130 + 87 + 86);
  ASSERT_EQ(fold.predictions.size(), 303U);
  // Fold 0 validates the first 130 / 87 / 86 positions of each level's cv order.
  EXPECT_EQ(fold.predictions[0].row, data->order.fig5[0][0]);
  EXPECT_EQ(fold.predictions[130].row, data->order.fig5[1][0]);
  EXPECT_EQ(fold.predictions[130].gold_level, Level::kL1);
  EXPECT_EQ(fold.predictions[302].row, data->order.fig5[2][85]);
  // The paper's logged fold-0 accuracies (py-amdp raw_ibm_results_0): 0.7492 / 0.2475.
  EXPECT_NEAR(fold.level_accuracy, 0.7492, 0.00005);
  EXPECT_NEAR(fold.reward_accuracy, 0.2475, 0.00005);
}

TEST(PaperCrossValidation, Ibm2AdditiveReproducesFigure5) {
  const auto data = load_paper_data();
  if (!data)
    GTEST_SKIP()
        << "STRATA_CORPUS is unset (or has no cv_order.json): the paper's corpus is needed";
  PluginLoader loader;
  EvaluationOptions options;
  options.trials = 1;  // IBM2 is deterministic: the paper's 3 trials are identical
  options.threads = 2;
  const EvaluationResult result = evaluate_paper_protocol(
      data->corpus, data->order, "ibm2",
      factory(&loader, "ibm2",
              {{"scorer", std::string("additive")}, {"tokenizer", std::string("whitespace")}}),
      options);
  EXPECT_NEAR(result.level_accuracy * 100.0, 79.87, 1.0);
  EXPECT_NEAR(result.reward_accuracy * 100.0, 27.26, 1.0);
  // The proper likelihood is the better scorer on the same tables (spec §4.3: 86.20 / 37.36).
  const EvaluationResult likelihood = evaluate_paper_protocol(
      data->corpus, data->order, "ibm2",
      factory(&loader, "ibm2",
              {{"scorer", std::string("likelihood")}, {"tokenizer", std::string("whitespace")}}),
      options);
  EXPECT_GT(likelihood.reward_accuracy, result.reward_accuracy + 0.05);
  EXPECT_NEAR(likelihood.level_accuracy * 100.0, 86.20, 1.0);
}

TEST(PaperCrossValidation, SingleRnnReachesTheRewardFloor) {
  const auto data = load_paper_data();
  if (!data)
    GTEST_SKIP()
        << "STRATA_CORPUS is unset (or has no cv_order.json): the paper's corpus is needed";
  PluginLoader loader;
  if (!testing::grounder_is_built(&loader, "single_rnn"))
    GTEST_SKIP() << "the single_rnn plugin is not built";
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "sanitizer build: 10 folds of Single-RNN training take too long here; the "
                  "accuracy floor is checked by the normal build";
#endif
  PluginInfo info = loader.find(PluginKind::kGrounder, "single_rnn");
  std::map<std::string, ParameterValue> params;
  for (const ParameterSpec& spec : info.schema) {
    if (spec.name == "tokenizer") params["tokenizer"] = std::string("whitespace");
  }
  EvaluationOptions options;
  options.trials = 1;
  options.threads = 2;
  const EvaluationResult result = evaluate_paper_protocol(
      data->corpus, data->order, "single_rnn", factory(&loader, "single_rnn", params), options);
  std::printf("single_rnn CV: level %.2f %%, reward %.2f %%, %.1f s\n",
              result.level_accuracy * 100.0, result.reward_accuracy * 100.0, result.wall_s);
  EXPECT_GE(result.reward_accuracy * 100.0, 78.0);
}

TEST(EvalCommand, JsonReportsTheKeys) {
  const auto data = load_paper_data();
  if (!data)
    GTEST_SKIP()
        << "STRATA_CORPUS is unset (or has no cv_order.json): the paper's corpus is needed";
  const char* cli = std::getenv("STRATA_CLI");
  ASSERT_NE(cli, nullptr);
  const std::string command = std::string(cli) + " eval --grounder ibm2 --corpus " +
                              paper_corpus_dir().string() +
                              " --protocol paper --trials 2 --folds 10 --json --quiet";
  const testing::CliResult run = testing::run_command_line(command);
  const std::string& output = run.out;
  ASSERT_EQ(run.status, 0) << output;
  const nlohmann::json json = nlohmann::json::parse(output);
  EXPECT_EQ(json.at("grounder"), "ibm2");
  EXPECT_EQ(json.at("trials").size(), 2U);
  EXPECT_EQ(json.at("trials")[0].at("folds").size(), 10U);
  EXPECT_NEAR(json.at("level_accuracy").get<double>(), 79.87, 0.01);
  EXPECT_NEAR(json.at("reward_accuracy").get<double>(), 27.26, 0.01);
  EXPECT_GT(json.at("wall_s").get<double>(), 0.0);
}

TEST(EvalCommand, OwnCorpusWithoutCvOrderUsesASeededShuffle) {
  const char* cli = std::getenv("STRATA_CLI");
  ASSERT_NE(cli, nullptr);
  const std::string command = std::string(cli) + " eval --grounder ibm2 --corpus " +
                              (testing::source_dir() / "corpus").string() +
                              " --trials 1 --json --quiet";
  const testing::CliResult run = testing::run_command_line(command);
  const std::string& output = run.out;
  ASSERT_EQ(run.status, 0) << output;
  const nlohmann::json json = nlohmann::json::parse(output);
  EXPECT_NE(json.at("folds_from").get<std::string>().find("seeded shuffle"), std::string::npos);
  // Better than always answering the most common class (about 1 in 10 here).
  EXPECT_GT(json.at("reward_accuracy").get<double>(), 20.0);
}

TEST(EvalCommand, MistakesFileListsExactlyTheCommandsGradedWrong) {
  const char* cli = std::getenv("STRATA_CLI");
  ASSERT_NE(cli, nullptr);
  const std::filesystem::path file = testing::scratch_file("eval_command", "mistakes.tsv");
  const std::string command = std::string(cli) + " eval --grounder ibm2 --corpus " +
                              (testing::source_dir() / "corpus").string() +
                              " --trials 1 --json --quiet --mistakes " + file.string();
  const testing::CliResult run = testing::run_command_line(command);
  const std::string& output = run.out;
  ASSERT_EQ(run.status, 0) << output;
  const nlohmann::json json = nlohmann::json::parse(output);
  int items = 0;
  for (const auto& fold : json.at("trials")[0].at("folds")) items += fold.at("items").get<int>();
  std::ifstream in(file);
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  EXPECT_EQ(line.substr(0, 14), "grounder\ttrial");
  int rows = 0;
  while (std::getline(in, line)) {
    std::vector<std::string> fields;
    std::size_t from = 0;
    for (std::size_t tab; (tab = line.find('\t', from)) != std::string::npos; from = tab + 1)
      fields.push_back(line.substr(from, tab - from));
    fields.push_back(line.substr(from));
    ASSERT_EQ(fields.size(), 11u) << line;
    // Wrong: another level, another goal, or refused.
    EXPECT_TRUE(fields[3] != fields[6] || fields[5] != fields[7] || fields[9] == "refused") << line;
    ++rows;
  }
  const double wrong = items * (1.0 - json.at("reward_accuracy").get<double>() / 100.0);
  EXPECT_NEAR(rows, wrong, 0.5) << items << " items";
  std::filesystem::remove(file);
}

TEST(EvalCommand, BadUsageIsExplained) {
  const char* cli = std::getenv("STRATA_CLI");
  ASSERT_NE(cli, nullptr);
  const std::vector<std::string> bad_usages = {
      "eval --grounder ibm2 --protocol fig9", "eval --grounder ibm2 --trials zero",
      "eval --grounder no_such_grounder --corpus " + (testing::source_dir() / "corpus").string(),
      "train --grounder ibm2", "eval --grounder ibm2 --corpus /no/such/dir"};
  for (const std::string& args : bad_usages) {
    const std::string command = std::string(cli) + " " + args + " 2>&1";
    FILE* pipe = popen(command.c_str(), "r");
    ASSERT_NE(pipe, nullptr);
    std::string output;
    char buffer[4096];
    while (const std::size_t n = fread(buffer, 1, sizeof buffer, pipe)) output.append(buffer, n);
    const int status = pclose(pipe);
    EXPECT_NE(status, 0) << args;
    EXPECT_FALSE(output.empty()) << args;
    EXPECT_EQ(output.find("Segmentation"), std::string::npos) << args;
  }
}

}  // namespace
}  // namespace strata
