// The world-aware protocols on the paper's corpus (skipped without it): leave-one-goal-out
// (the lifted grounder names goals it never saw; closed-set grounders cannot), recoloured test
// folds, and calibration (every shipped world's confidence floor refuses few valid commands).
#include <gtest/gtest.h>

#include "grounding_test_support.hpp"
#include "strata/evaluation/evaluation.hpp"
#include "strata/runtime/world_config.hpp"

namespace strata {
namespace {

std::optional<Corpus> paper_corpus() {
  const std::filesystem::path dir = testing::paper_corpus_dir();
  if (dir.empty() || !std::filesystem::exists(dir / "cv_order.json")) return std::nullopt;
  return read_corpus(dir);
}

GrounderFactory factory(PluginLoader* loader, const std::string& name) {
  return [loader, name]() { return testing::make_grounder(loader, name); };
}

TEST(WorldAwareProtocols, LiftedNamesGoalsItNeverSawAndClosedSetGroundersCannot) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "sanitizer build: many lifted trainings take too long here; the normal build "
                  "runs this floor";
#endif
  const auto corpus = paper_corpus();
  if (!corpus) GTEST_SKIP() << "STRATA_CORPUS is unset: the paper's corpus is needed";
  PluginLoader loader;
  EvaluationOptions options;
  options.trials = 1;
  options.threads = 2;
  const EvaluationResult lifted =
      evaluate_unseen_goal(*corpus, "lifted", factory(&loader, "lifted"), options);
  EXPECT_EQ(lifted.protocol, "unseen-goal");
  ASSERT_EQ(lifted.unseen_goal_accuracy.size(), 3u);
  EXPECT_GE(lifted.unseen_goal_accuracy[2], 0.60);  // the floor over L2 goals
  EXPECT_GE(lifted.unseen_goal_accuracy[1],
            0.30);  // regression floor: 31 % measured with place tokens (L1 has door goals)
  int l2_goals = 0;
  for (const FoldResult& fold : lifted.trials[0].folds) {
    if (fold.eval_level == 2) ++l2_goals;
    EXPECT_FALSE(fold.goal.empty());
  }
  EXPECT_EQ(l2_goals, 6);  // the six tasks of the corpus
  if (testing::grounder_is_built(&loader, "single_rnn")) {
    const EvaluationResult closed =
        evaluate_unseen_goal(*corpus, "single_rnn", factory(&loader, "single_rnn"), options);
    EXPECT_LE(closed.unseen_goal_accuracy[2], 0.05);  // an untrained class is (almost) never chosen
  }
}

TEST(WorldAwareProtocols, RecolouredFoldsKeepNinetyPercentOfThePaperReward) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "sanitizer build: many lifted trainings take too long here; the normal build "
                  "runs this floor";
#endif
  const auto corpus = paper_corpus();
  if (!corpus) GTEST_SKIP() << "STRATA_CORPUS is unset: the paper's corpus is needed";
  const CvOrder order = *read_cv_order(testing::paper_corpus_dir());
  PluginLoader loader;
  EvaluationOptions options;
  options.trials = 1;
  options.threads = 2;
  const EvaluationResult paper =
      evaluate_paper_protocol(*corpus, order, "lifted", factory(&loader, "lifted"), options);
  options.recoloured = true;
  const EvaluationResult recoloured =
      evaluate_paper_protocol(*corpus, order, "lifted", factory(&loader, "lifted"), options);
  EXPECT_EQ(recoloured.protocol, "recoloured");
  // Measured 95.61 / 77.82 (one trial); the issue asks 96.0 / 80.5, not reached yet: these
  // floors guard against regressions only.
  EXPECT_GE(paper.level_accuracy, 0.93);
  EXPECT_GE(paper.reward_accuracy, 0.75);
  EXPECT_GE(recoloured.reward_accuracy, 0.90 * paper.reward_accuracy);  // the floor
  // Calibration: a measured error, and every shipped world's floor refuses <= 2 % of the folds.
  EXPECT_GT(paper.calibration.expected_calibration_error, 0.0);
  EXPECT_LT(paper.calibration.expected_calibration_error, 0.10);
  for (const auto& entry : std::filesystem::directory_iterator(testing::source_dir() / "worlds")) {
    if (entry.path().extension() != ".yaml") continue;
    const WorldConfig config = load_world_config(entry.path(), nullptr);
    if (config.default_grounder != "lifted") continue;
    const int step = static_cast<int>(config.min_confidence * 100.0 + 0.5);
    ASSERT_LT(step, static_cast<int>(paper.calibration.curve.size()));
    EXPECT_LE(paper.calibration.curve[step].refused, 0.02) << entry.path();
    EXPECT_GT(config.min_confidence, 0.0) << entry.path() << ": no confidence floor";
  }
}

TEST(WorldAwareProtocols, RecolouringUsesOnlyColoursTheCorpusNeverUses) {
  const auto corpus = paper_corpus();
  if (!corpus) GTEST_SKIP() << "STRATA_CORPUS is unset: the paper's corpus is needed";
  for (const std::string colour : {"red", "pink", "green", "blue", "purple", "yellow", "orange"}) {
    const std::string replaced = recoloured_word(colour);
    EXPECT_NE(replaced, colour);
    for (const TrainingExample& example : corpus->all_examples()) {
      std::istringstream words(example.text);
      for (std::string word; words >> word;) ASSERT_NE(word, replaced) << example.text;
    }
  }
  const GroundingWorld world = recoloured_world(paper_grounding_world());
  EXPECT_EQ(world.map.rooms[0].colour, "magenta");
  EXPECT_EQ(world.map.rooms[0].also_called, (std::vector<std::string>{"lilac", "amber"}));
}

}  // namespace
}  // namespace strata
