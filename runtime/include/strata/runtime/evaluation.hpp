#pragma once
/// @file
/// The paper's evaluation protocols for grounders: 10-fold cross-validation with the exact
/// folds of cv_order.json (Fig. 5), and train-on-level-X / evaluate-on-level-Y (Fig. 4).

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "strata/export.hpp"
#include "strata/grounder.hpp"
#include "strata/parameters.hpp"
#include "strata/plugin.hpp"
#include "strata/runtime/corpus.hpp"

namespace strata {

/// One validation item's outcome (kept when EvaluationOptions::keep_predictions is set).
struct ItemPrediction {
  Level gold_level = Level::kL0;
  std::size_t row = 0;  ///< 0-based line in the level's .en/.ml files
  std::string text;
  std::string gold_label;
  Level predicted_level = Level::kL0;
  std::string predicted_label;  ///< empty when the grounder returned nothing
  double probability = 0.0;
  bool refused = false;  ///< the grounder refused the command in the evaluation world
  bool level_correct = false;
  bool reward_correct = false;  ///< exact (level, label) match
};

/// Every validation item's top-reading confidence, for calibration (always kept).
struct ItemOutcome {
  double probability = 0.0;  ///< of the top reading; 0 when refused or nothing returned
  bool refused = false;      ///< the grounder refused (names something the world lacks)
  bool reward_correct = false;
};

struct FoldResult {
  int fold = 0;
  int items = 0;
  double level_accuracy = 0.0;   ///< fraction in [0, 1]
  double reward_accuracy = 0.0;  ///< exact (level, goal) match
  double train_s = 0.0;
  double ground_s = 0.0;  ///< total time spent in ground() for this fold
  /// cross-level only: the level trained on and the level evaluated on.
  int train_level = -1;
  int eval_level = -1;
  std::vector<ItemPrediction> predictions;  ///< only with keep_predictions
  std::vector<ItemOutcome> outcomes;        ///< one per validation item
  std::string goal;  ///< unseen-goal only: the left-out goal, "L2 agentInRegion agent0 roomIsRed"
};

/// One point of the confidence curve: what a `min_confidence` of `threshold` would do.
struct CalibrationPoint {
  double threshold = 0.0;
  double refused = 0.0;            ///< fraction not executed (grounder refusals + below threshold)
  double correct_refused = 0.0;    ///< fraction below the threshold whose top reading was right
  double accepted_accuracy = 0.0;  ///< reward accuracy over the commands still executed
};

struct Calibration {
  /// |accuracy - confidence| of the top reading, weighted over 10 equal-width bins.
  double expected_calibration_error = 0.0;
  double refused_by_grounder = 0.0;     ///< fraction refused for naming something absent
  std::vector<CalibrationPoint> curve;  ///< thresholds 0.00, 0.01, ..., 0.99
  /// The largest threshold that refuses at most `kMaxDefaultRefusals` of the commands.
  double suggested_min_confidence = 0.0;
};

/// The share of valid commands a world's default confidence floor may refuse (with a margin
/// under the 2 % the issue allows).
inline constexpr double kMaxDefaultRefusals = 0.015;

STRATA_EXPORT Calibration calibration_of(const std::vector<ItemOutcome>& outcomes);

struct TrialResult {
  int trial = 0;
  std::vector<FoldResult> folds;
  double level_accuracy = 0.0;  ///< mean over folds
  double reward_accuracy = 0.0;
};

struct EvaluationResult {
  std::string grounder;
  std::string protocol;     ///< "paper" or "cross-level"
  std::string arrangement;  ///< cross-level only: "ibm2" or "single-rnn"
  std::vector<TrialResult> trials;
  double level_accuracy = 0.0;  ///< mean over trials
  double reward_accuracy = 0.0;
  double wall_s = 0.0;
  /// cross-level only: accuracy[train level][eval level], mean over trials.
  std::vector<std::vector<double>> cross_level;
  /// unseen-goal only: mean exact accuracy over the left-out goals of each level.
  std::vector<double> unseen_goal_accuracy;
  /// Over every validation item of every trial.
  Calibration calibration;
};

/// How the Fig. 4 runs split the levels (spec grounders-and-data.md §2.9): the paper arranged its
/// IBM2 and its Single-RNN runs differently.
enum class CrossLevelArrangement {
  /// Each run reshuffles the training list. Same level: train on the first 90 % of the level's
  /// order, test on the last 10 %; other levels: train on all of X, test on all of Y.
  kIbm2,
  /// Same level: a seeded shuffle of the level, split 90 / 10. Other levels: train on all of X in
  /// file order (sorted by task, never shuffled), test on the last 10 % of Y in file order.
  /// Every test set is shuffled and its last item skipped, as the paper's loop did.
  kSingleRnn,
};

struct EvaluationOptions {
  int trials = 3;
  int folds = 10;          ///< run the first `folds` of the 10 (for quick checks)
  std::uint64_t seed = 1;  ///< trial t trains with seed + t
  int threads = 0;         ///< folds run in parallel; 0 = hardware concurrency
  std::function<void(std::int64_t done, std::int64_t total)> progress;
  bool keep_predictions = false;  ///< fill FoldResult::predictions
  /// The world every command is grounded in (the corpus's own world by default).
  GroundingWorld world = paper_grounding_world();
  /// evaluate_paper_protocol only: every colour word of the validation commands (and their
  /// gold labels and the world) consistently replaced by a colour absent from the corpus.
  bool recoloured = false;
  /// evaluate_cross_level only.
  CrossLevelArrangement cross_level_arrangement = CrossLevelArrangement::kIbm2;
};

STRATA_EXPORT std::string to_string(CrossLevelArrangement arrangement);

/// Creates a fresh configured grounder; called once per fold, possibly from several threads.
using GrounderFactory = std::function<PluginPtr<Grounder>()>;

/// Fig. 5 protocol (spec grounders-and-data.md §2): per level, the cv_order permutation of the
/// file rows; fold i validates positions [i*k, (i+1)*k) of every level (k = n/10) and trains on
/// the rest (L0, then L1, then L2 lists, each in cv order); candidates = the 69 tagged classes.
STRATA_EXPORT EvaluationResult evaluate_paper_protocol(const Corpus& corpus, const CvOrder& order,
                                                       const std::string& grounder_name,
                                                       const GrounderFactory& make_grounder,
                                                       const EvaluationOptions& options);

/// The recoloured protocol's colour for a colour word of the corpus ("red" -> "magenta"), or
/// the word itself when it is no colour the corpus uses.
STRATA_EXPORT std::string recoloured_word(const std::string& word);
/// The world with every room and block colour (and also_called word) recoloured.
STRATA_EXPORT GroundingWorld recoloured_world(const GroundingWorld& world);

/// Leave-one-goal-out: for every lifted goal of the corpus (moves excepted), train without any
/// command of that goal at any level (its agentInRoom/agentInRegion forms alike) and test on
/// its commands, per level. Each fold is one (goal, level); unseen_goal_accuracy[level] is the
/// mean exact (level + goal) accuracy over that level's goals.
STRATA_EXPORT EvaluationResult evaluate_unseen_goal(const Corpus& corpus,
                                                    const std::string& grounder_name,
                                                    const GrounderFactory& make_grounder,
                                                    const EvaluationOptions& options);

/// A cross-validation order for a corpus without cv_order.json (e.g. the project's own): each
/// level's rows shuffled with a seeded generator, since corpus files are sorted by task.
STRATA_EXPORT CvOrder make_shuffled_cv_order(const Corpus& corpus, std::uint64_t seed);

/// Fig. 4 protocol (spec §2.9): L0 condensed (go* rows dropped, 15 room commands), no level
/// distinction in the candidates (the training level's inventory only), gold labels mapped to
/// the training level's predicates; the splits follow options.cross_level_arrangement. The IBM2
/// arrangement uses order.fig4_ibm2 when present, else order.fig5; the Single-RNN one the file
/// order. Result: cross_level[X][Y] = mean reward accuracy over trials; each trial has 9
/// "folds" (3 * X + Y).
STRATA_EXPORT EvaluationResult evaluate_cross_level(const Corpus& corpus, const CvOrder& order,
                                                    const std::string& grounder_name,
                                                    const GrounderFactory& make_grounder,
                                                    const EvaluationOptions& options);

}  // namespace strata
