#pragma once
// A trained IBM2 grounding model: vocabularies, the candidate classes as source sentences, the
// tables, and how to rank the candidates for a text.

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "strata/grounder.hpp"
#include "strata/text.hpp"
#include "strata_ibm2/ibm2_scoring.hpp"
#include "strata_ibm2/ibm2_tables.hpp"
#include "strata_ibm2/ibm2_training.hpp"

namespace strata::ibm2 {

/// What shapes a model when it is trained (stored in the model file).
struct ModelSettings {
  TokenizerMode tokenizer = TokenizerMode::kNormalized;
  bool level_tag = true;  ///< the level as an aligned source token ("L1 agentInRegion ...")
  std::uint32_t shuffle_seed = 21;  ///< Python-2 shuffle of the training list
  std::uint64_t sampling_seed = 1;  ///< sampled scorer
  EmSchedule schedule;
};

/// One ranked candidate.
struct RankedClass {
  int class_index = 0;
  double score = 0.0;  ///< the scorer's raw value (log for the likelihood scorer)
  double probability = 0.0;
};

class Ibm2Model {
 public:
  /// The source-vocabulary id of NULL.
  static constexpr int kNullId = 0;

  /// Trains on `data` (protocol order); arranges it as the paper did: Python-2 shuffle with
  /// settings.shuffle_seed. Throws std::invalid_argument for an empty inventory or no examples.
  static Ibm2Model train(const TrainingData& data, const ModelSettings& settings,
                         const std::function<void(std::int64_t, std::int64_t)>& progress);

  /// All candidates, best first (ties: the later candidate first, as the paper's `>=` scan),
  /// with probabilities normalised over the candidates. Empty when the text has no tokens.
  std::vector<RankedClass> rank(std::string_view text, ScorerKind scorer, int samples) const;

  const ModelSettings& settings() const { return settings_; }
  const LabelInventory& inventory() const { return inventory_; }
  const std::vector<std::string>& english_words() const { return english_words_; }
  const std::vector<std::string>& source_words() const { return source_words_; }
  const Ibm2Tables& tables() const { return tables_; }

  /// Rebuilds a model from its parts (model file); throws std::invalid_argument if inconsistent.
  static Ibm2Model from_parts(ModelSettings settings, LabelInventory inventory,
                              std::vector<std::string> english_words,
                              std::vector<std::string> source_words, Ibm2Tables tables);

  /// Sentence ids: English (-1 for unseen words) and a class's source sentence (NULL first).
  std::vector<int> english_ids(std::string_view text) const;
  const std::vector<int>& class_source(int class_index) const {
    return class_sources_[class_index];
  }

 private:
  void index_vocabularies();
  std::vector<int> source_sentence(const std::pair<Level, std::string>& tagged_class) const;

  ModelSettings settings_;
  LabelInventory inventory_;
  std::vector<std::string> english_words_;
  std::vector<std::string> source_words_;  ///< [0] = NULL
  std::unordered_map<std::string, int> english_ids_;
  std::unordered_map<std::string, int> source_ids_;
  std::vector<std::vector<int>> class_sources_;
  Ibm2Tables tables_;
};

/// Longest text ground() looks at, in tokens: longer input is cut (eta is 0 there anyway).
inline constexpr std::size_t kMaxGroundTokens = 512;

}  // namespace strata::ibm2
