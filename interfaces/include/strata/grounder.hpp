#pragma once
/// @file
/// Grounder plugins: natural-language text -> ranked (level, lifted goal, probability).

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "strata/export.hpp"
#include "strata/level.hpp"
#include "strata/plugin.hpp"

namespace strata {

/// One hypothesis: the level and the lifted label (no level tag), e.g.
/// (L2, "blockInRegion block0 roomIsBlue").
struct GroundingHypothesis {
  Level level = Level::kL0;
  std::string label;
  double probability = 0.0;
};

struct TrainingExample {
  std::string text;  ///< as in the corpus (whitespace tokens) or raw user text
  Level level = Level::kL0;
  std::string label;  ///< lifted label without level tag
};

/// The candidate classes a grounder chooses among, in a fixed order.
struct LabelInventory {
  std::vector<std::pair<Level, std::string>> classes;
};

/// Training data in protocol order: the L0 examples, then L1, then L2, each level in the order
/// given (for the paper's protocol: its cross-validation order). A grounder arranges them as
/// its model requires (e.g. the paper's seeded shuffle for IBM2 and Single-RNN).
struct TrainingData {
  std::vector<TrainingExample> examples;
  LabelInventory inventory;
};

struct TrainOptions {
  std::uint64_t seed = 0;  ///< 0 = the plugin's configured seed
  int threads = 0;         ///< 0 = hardware concurrency
  /// Called with (done, total) units of work; may be empty.
  std::function<void(std::int64_t done, std::int64_t total)> progress;
};

class STRATA_EXPORT Grounder : public Plugin {
 public:
  ~Grounder() override;
  virtual void train(const TrainingData& data, const TrainOptions& options) = 0;
  virtual bool trained() const = 0;
  /// Writes a model file atomically (see strata/model_file.hpp).
  virtual void save(const std::filesystem::path& file) const = 0;
  /// Reads a model file; throws ModelFileError with a clear message on any problem.
  virtual void load(const std::filesystem::path& file) = 0;
  /// The top `k` hypotheses, most probable first, probabilities in [0, 1]. Never throws for
  /// odd text (empty, unknown words, huge, invalid UTF-8): returns low-confidence guesses or
  /// an empty list. Must be safe to call concurrently once trained.
  virtual std::vector<GroundingHypothesis> ground(std::string_view text, int k) const = 0;
};

}  // namespace strata
