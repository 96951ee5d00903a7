// The paper's Fig. 4 protocol (train on level X, evaluate on level Y) on the paper's corpus
// (skipped without it): the splits of both arrangements, and Single-RNN's accuracy pattern.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <set>
#include <sstream>

#include "grounding_test_support.hpp"
#include "strata/evaluation/evaluation.hpp"

namespace strata {
namespace {

using testing::paper_corpus_dir;

// Rows whose label has an equivalent at every level (no single steps, no doors), in file order.
std::vector<std::size_t> rows_usable_across_levels(const CorpusLevel& level) {
  std::vector<std::size_t> rows;
  for (std::size_t row = 0; row < level.examples.size(); ++row) {
    const std::string& label = level.examples[row].label;
    if (label.rfind("go", 0) == 0 || label.find("door") != std::string::npos) continue;
    rows.push_back(row);
  }
  return rows;
}

EvaluationResult run_cross_level(const Corpus& corpus, const CvOrder& order,
                                 const std::string& grounder,
                                 std::map<std::string, ParameterValue> parameters,
                                 CrossLevelArrangement arrangement, bool keep_predictions) {
  PluginLoader loader;
  EvaluationOptions options;
  options.trials = 1;
  options.threads = 2;
  options.keep_predictions = keep_predictions;
  options.cross_level_arrangement = arrangement;
  return evaluate_cross_level(
      corpus, order, grounder,
      [&loader, grounder, parameters]() {
        return testing::make_grounder(&loader, grounder, parameters);
      },
      options);
}

const std::map<std::string, ParameterValue> kIbm2Fig4 = {{"scorer", std::string("sampled")},
                                                         {"level_tag", false},
                                                         {"tokenizer", std::string("whitespace")}};

class CrossLevelTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::filesystem::path dir = paper_corpus_dir();
    if (dir.empty() || !std::filesystem::exists(dir / "cv_order.json"))
      GTEST_SKIP() << "STRATA_CORPUS is unset (or has no cv_order.json): the paper's corpus is "
                      "needed";
    corpus_ = read_corpus(dir);
    order_ = *read_cv_order(dir);
    for (int level = 0; level < kNumLevels; ++level)
      usable_[level] = rows_usable_across_levels(corpus_.levels[level]);
  }

  Corpus corpus_;
  CvOrder order_;
  std::array<std::vector<std::size_t>, kNumLevels> usable_;
};

TEST_F(CrossLevelTest, Ibm2ArrangementTestsAllOfAnotherLevelAndATenthOfItsOwn) {
  const EvaluationResult result =
      run_cross_level(corpus_, order_, "ibm2", kIbm2Fig4, CrossLevelArrangement::kIbm2, false);
  EXPECT_EQ(result.arrangement, "ibm2");
  ASSERT_EQ(result.trials.size(), 1u);
  ASSERT_EQ(result.trials[0].folds.size(), 9u);
  for (const FoldResult& fold : result.trials[0].folds) {
    const std::size_t n = usable_[fold.eval_level].size();
    const std::size_t expected = fold.train_level == fold.eval_level ? n - n * 9 / 10 : n;
    EXPECT_EQ(static_cast<std::size_t>(fold.items), expected)
        << "train L" << fold.train_level << " eval L" << fold.eval_level;
    EXPECT_GE(fold.reward_accuracy, 0.0);
    EXPECT_LE(fold.reward_accuracy, 1.0);
  }
  // The condensed L0 keeps 15 room commands: a model trained there still finds L2 rooms.
  EXPECT_GT(result.cross_level[0][0], 0.10);
  EXPECT_GT(result.cross_level[2][2], 0.20);
}

TEST_F(CrossLevelTest, SingleRnnArrangementTestsTheLastTenthOfTheOtherLevelInFileOrder) {
  const EvaluationResult result =
      run_cross_level(corpus_, order_, "ibm2", kIbm2Fig4, CrossLevelArrangement::kSingleRnn, true);
  EXPECT_EQ(result.arrangement, "single-rnn");
  ASSERT_EQ(result.trials[0].folds.size(), 9u);
  for (const FoldResult& fold : result.trials[0].folds) {
    SCOPED_TRACE("train L" + std::to_string(fold.train_level) + " eval L" +
                 std::to_string(fold.eval_level));
    const std::vector<std::size_t>& rows = usable_[fold.eval_level];
    const std::size_t n = rows.size();
    // The paper's loop skipped the last test item.
    const std::size_t tested = (fold.train_level == fold.eval_level ? n - n * 9 / 10 : n / 10) - 1;
    EXPECT_EQ(static_cast<std::size_t>(fold.items), tested);
    ASSERT_EQ(fold.predictions.size(), tested);
    std::set<std::size_t> distinct;
    for (const ItemPrediction& prediction : fold.predictions) distinct.insert(prediction.row);
    EXPECT_EQ(distinct.size(), tested);
    if (fold.train_level != fold.eval_level) {
      // Task-sorted files: the last tenth in file order, not a sample of the level.
      const std::set<std::size_t> last_tenth(rows.end() - static_cast<std::ptrdiff_t>(n / 10),
                                             rows.end());
      for (const std::size_t row : distinct) EXPECT_EQ(last_tenth.count(row), 1u) << row;
      EXPECT_EQ(fold.predictions.front().gold_label.find("Region") != std::string::npos,
                fold.train_level != 0);
    }
  }
}

TEST_F(CrossLevelTest, SingleRnnGroundsItsOwnLevelBestAsInFigure4) {
  PluginLoader loader;
  if (!testing::grounder_is_built(&loader, "single_rnn"))
    GTEST_SKIP() << "the single_rnn plugin is not built";
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "sanitizer build: nine Single-RNN trainings take too long here; the normal "
                  "build checks this";
#endif
  const EvaluationResult result =
      run_cross_level(corpus_, order_, "single_rnn", {{"tokenizer", std::string("whitespace")}},
                      CrossLevelArrangement::kSingleRnn, false);
  double diagonal = 0.0;
  double elsewhere = 0.0;
  for (int x = 0; x < kNumLevels; ++x) {
    for (int y = 0; y < kNumLevels; ++y) {
      std::printf("train L%d eval L%d: %.2f %%\n", x, y, result.cross_level[x][y] * 100.0);
      (x == y ? diagonal : elsewhere) += result.cross_level[x][y];
    }
  }
  diagonal /= 3.0;
  elsewhere /= 6.0;
  // The paper's Fig. 4b: 77.67 / 82.99 / 87.91 on the diagonal, 41.9 on average elsewhere.
  EXPECT_GE(diagonal, 0.70);
  EXPECT_GT(diagonal, elsewhere + 0.10);
}

}  // namespace
}  // namespace strata
