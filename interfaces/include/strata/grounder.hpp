#pragma once
/// @file
/// Grounder plugins: natural-language text + the world it is said in -> ranked readings, each a
/// sequence of (level, lifted goal), or a refusal that says what the world lacks.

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
#include "strata/world.hpp"

namespace strata {

/// The world a command is grounded for: the map (rooms with their colours, doors, blocks with
/// their shapes and colours, the agent) and the state the robot is in now.
struct GroundingWorld {
  WorldMap map;
  WorldState state;
};

/// The world of a map at its start state.
STRATA_EXPORT GroundingWorld grounding_world(const WorldMap& map);

/// The world the paper's corpus was written for (worlds/cleanup.yaml): rooms red (room0), green
/// (room1), blue (room2), doors door0 and door1, one red chair block0, at its start state.
STRATA_EXPORT GroundingWorld paper_grounding_world();

/// One goal of a reading: a level and a lifted label (no level tag).
struct GroundedGoal {
  Level level = Level::kL0;
  std::string label;
  bool operator==(const GroundedGoal&) const = default;
};

/// One reading of a command: its first goal (level, lifted label, e.g. (L2, "blockInRegion
/// block0 roomIsBlue")) and, for a sequence ("..., then ..."), the goals after it, in order.
struct GroundingHypothesis {
  Level level = Level::kL0;
  std::string label;
  double probability = 0.0;
  std::vector<GroundedGoal> then;  ///< further goals in order; empty for a single goal
};

/// Every goal of a reading in order: the first, then `then`.
STRATA_EXPORT std::vector<GroundedGoal> goals_of(const GroundingHypothesis& hypothesis);

/// What ground() returns: the ranked readings, or a refusal.
struct GroundingResult {
  std::vector<GroundingHypothesis> hypotheses;  ///< most probable first
  /// Non-empty when the command names something the world lacks: why, and what the world has,
  /// e.g. "no purple room here; rooms: red, green, blue, yellow". Refused commands are not run.
  std::string refusal;
  bool refused() const { return !refusal.empty(); }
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
  /// The world the examples were said in (their lifted labels name its rooms).
  GroundingWorld world = paper_grounding_world();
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
  /// The top `k` readings of `text` said in `world`, most probable first, probabilities in
  /// [0, 1], or a refusal. Grounders may ignore the world (the paper's four do). Never throws for
  /// odd text (empty, unknown words, huge, invalid UTF-8): returns low-confidence guesses or
  /// an empty list. Must be safe to call concurrently once trained.
  virtual GroundingResult ground(std::string_view text, const GroundingWorld& world,
                                 int k) const = 0;
};

}  // namespace strata
