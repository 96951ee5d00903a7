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

struct FoldResult {
  int fold = 0;
  int items = 0;
  double level_accuracy = 0.0;   ///< fraction in [0, 1]
  double reward_accuracy = 0.0;  ///< exact (level, goal) match
  double train_s = 0.0;
};

struct TrialResult {
  int trial = 0;
  std::vector<FoldResult> folds;
  double level_accuracy = 0.0;  ///< mean over folds
  double reward_accuracy = 0.0;
};

struct EvaluationResult {
  std::string grounder;
  std::string protocol;  ///< "paper" or "cross-level"
  std::vector<TrialResult> trials;
  double level_accuracy = 0.0;  ///< mean over trials
  double reward_accuracy = 0.0;
  double wall_s = 0.0;
  /// cross-level only: accuracy[train level][eval level], mean over trials.
  std::vector<std::vector<double>> cross_level;
};

struct EvaluationOptions {
  int trials = 3;
  int folds = 10;               ///< run the first `folds` of the 10 (for quick checks)
  std::uint64_t seed = 1;       ///< trial t trains with seed + t
  int threads = 0;              ///< folds run in parallel; 0 = hardware concurrency
  std::function<void(std::int64_t done, std::int64_t total)> progress;
};

/// Creates a fresh configured grounder; called once per fold, possibly from several threads.
using GrounderFactory = std::function<PluginPtr<Grounder>()>;

/// Fig. 5 protocol (spec grounders-and-data.md §2): per level, the cv_order permutation of the
/// file rows; fold i validates positions [i*k, (i+1)*k) of every level (k = n/10) and trains on
/// the rest (L0, then L1, then L2 lists, each in cv order); candidates = the 69 tagged classes.
STRATA_EXPORT EvaluationResult evaluate_paper_protocol(const Corpus& corpus, const CvOrder& order,
                                                       const std::string& grounder_name,
                                                       const GrounderFactory& make_grounder,
                                                       const EvaluationOptions& options);

/// Fig. 4 protocol: train on level X, evaluate on level Y (3x3 matrix, `trials` runs each).
STRATA_EXPORT EvaluationResult evaluate_cross_level(const Corpus& corpus, const CvOrder& order,
                                                    const std::string& grounder_name,
                                                    const GrounderFactory& make_grounder,
                                                    const EvaluationOptions& options);

}  // namespace strata
