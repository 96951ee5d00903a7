// Vocabularies, candidate sentences and ranking for the IBM2 grounder.
#include "strata_ibm2/ibm2_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "strata/py_random.hpp"

namespace strata::ibm2 {

namespace {

std::vector<std::string> split_label(const std::string& label) {
  std::istringstream in(label);
  std::vector<std::string> tokens;
  std::string token;
  while (in >> token) tokens.push_back(token);
  return tokens;
}

std::uint64_t fnv1a(const std::vector<int>& ids, std::uint64_t seed) {
  std::uint64_t hash = 1469598103934665603ULL ^ seed;
  for (const int id : ids) {
    hash ^= static_cast<std::uint32_t>(id);
    hash *= 1099511628211ULL;
  }
  return hash;
}

// The source-side words: NULL, the level tags, then the candidates' tokens in order.
std::vector<std::string> source_vocabulary(const LabelInventory& inventory, bool level_tag) {
  std::vector<std::string> words = {"<NULL>"};
  const auto add = [&words](const std::string& word) {
    if (std::find(words.begin(), words.end(), word) == words.end()) words.push_back(word);
  };
  if (level_tag) {
    for (int level = 0; level < kNumLevels; ++level) add(to_string(static_cast<Level>(level)));
  }
  for (const auto& [level, label] : inventory.classes) {
    for (const std::string& token : split_label(label)) add(token);
  }
  return words;
}

}  // namespace

void Ibm2Model::index_vocabularies() {
  english_ids_.clear();
  source_ids_.clear();
  for (std::size_t id = 0; id < english_words_.size(); ++id)
    english_ids_.emplace(english_words_[id], static_cast<int>(id));
  for (std::size_t id = 0; id < source_words_.size(); ++id)
    source_ids_.emplace(source_words_[id], static_cast<int>(id));
  class_sources_.clear();
  for (const auto& tagged_class : inventory_.classes)
    class_sources_.push_back(source_sentence(tagged_class));
}

std::vector<int> Ibm2Model::source_sentence(
    const std::pair<Level, std::string>& tagged_class) const {
  std::vector<int> source = {kNullId};
  // A model file may name a level or token its vocabulary lacks: a clear error, not at()'s.
  const auto source_id = [&](const std::string& token) {
    const auto it = source_ids_.find(token);
    if (it == source_ids_.end())
      throw std::invalid_argument("ibm2: candidate token '" + token +
                                  "' is not in the source vocabulary");
    return it->second;
  };
  if (settings_.level_tag) source.push_back(source_id(to_string(tagged_class.first)));
  for (const std::string& token : split_label(tagged_class.second))
    source.push_back(source_id(token));
  return source;
}

std::vector<int> Ibm2Model::english_ids(std::string_view text) const {
  std::vector<int> ids;
  for (const std::string& token : tokenize(text, settings_.tokenizer, kMaxGroundTokens)) {
    const auto it = english_ids_.find(token);
    ids.push_back(it == english_ids_.end() ? -1 : it->second);
  }
  return ids;
}

Ibm2Model Ibm2Model::train(const TrainingData& data, const ModelSettings& settings,
                           const std::function<void(std::int64_t, std::int64_t)>& progress) {
  if (data.inventory.classes.empty())
    throw std::invalid_argument("ibm2: the training data has no candidate classes");
  if (data.examples.empty()) throw std::invalid_argument("ibm2: the training data has no examples");
  Ibm2Model model;
  model.settings_ = settings;
  model.inventory_ = data.inventory;
  model.source_words_ = source_vocabulary(data.inventory, settings.level_tag);
  model.index_vocabularies();

  // The paper's arrangement: the concatenated lists, then random.seed(21); random.shuffle (Py2).
  std::vector<TrainingExample> examples = data.examples;
  PythonRandom random(settings.shuffle_seed);
  random.python2_shuffle(&examples);

  std::vector<IdPair> pairs;
  pairs.reserve(examples.size());
  for (const TrainingExample& example : examples) {
    const auto tagged = std::make_pair(example.level, example.label);
    if (std::find(data.inventory.classes.begin(), data.inventory.classes.end(), tagged) ==
        data.inventory.classes.end()) {
      throw std::invalid_argument("ibm2: training label '" + to_string(example.level) + " " +
                                  example.label + "' is not one of the candidate classes");
    }
    IdPair pair;
    pair.source = model.source_sentence(tagged);
    for (const std::string& token :
         tokenize(example.text, settings.tokenizer, std::numeric_limits<std::size_t>::max())) {
      const auto [it, inserted] =
          model.english_ids_.emplace(token, static_cast<int>(model.english_words_.size()));
      if (inserted) model.english_words_.push_back(token);
      pair.english.push_back(it->second);
    }
    pairs.push_back(std::move(pair));
  }
  model.tables_ =
      train_ibm2(pairs, static_cast<int>(model.english_words_.size()),
                 static_cast<int>(model.source_words_.size()), settings.schedule, progress);
  return model;
}

Ibm2Model Ibm2Model::from_parts(ModelSettings settings, LabelInventory inventory,
                                std::vector<std::string> english_words,
                                std::vector<std::string> source_words, Ibm2Tables tables) {
  Ibm2Model model;
  model.settings_ = settings;
  model.inventory_ = std::move(inventory);
  model.english_words_ = std::move(english_words);
  model.source_words_ = std::move(source_words);
  model.tables_ = std::move(tables);
  const TranslationTable& tau = model.tables_.translation;
  if (tau.english_size != static_cast<int>(std::max<std::size_t>(1, model.english_words_.size())) ||
      tau.source_size != static_cast<int>(model.source_words_.size()) ||
      tau.values.size() != static_cast<std::size_t>(tau.english_size) * tau.source_size) {
    throw std::invalid_argument("translation table is " + std::to_string(tau.english_size) + " x " +
                                std::to_string(tau.source_size) + " but the vocabularies are " +
                                std::to_string(model.english_words_.size()) + " x " +
                                std::to_string(model.source_words_.size()));
  }
  const DistortionTable& delta = model.tables_.distortion;
  if (delta.block_offsets.size() !=
      static_cast<std::size_t>(delta.max_source_length + 1) * (delta.max_english_length + 1)) {
    throw std::invalid_argument("distortion table index has the wrong size");
  }
  for (int l = 0; l <= delta.max_source_length; ++l) {
    for (int m = 1; m <= delta.max_english_length; ++m) {
      const long long block = delta.block(l, m);
      if (block >= 0 && static_cast<std::size_t>(block) + static_cast<std::size_t>(m) * (l + 1) >
                            delta.values.size()) {
        throw std::invalid_argument("distortion block (" + std::to_string(l) + ", " +
                                    std::to_string(m) + ") is out of range");
      }
    }
  }
  const LengthTable& eta = model.tables_.length;
  if (eta.values.size() !=
      static_cast<std::size_t>(eta.max_source_length + 1) * (eta.max_english_length + 1)) {
    throw std::invalid_argument("length table has the wrong size");
  }
  if (model.source_words_.empty() || model.inventory_.classes.empty())
    throw std::invalid_argument("no candidates");
  // Every table holds probabilities: anything else makes scores NaN or negative.
  const auto check_probabilities = [](const std::vector<double>& values, const char* table) {
    for (std::size_t i = 0; i < values.size(); ++i) {
      if (!(values[i] >= 0.0 && values[i] <= 1.0)) {
        throw std::invalid_argument(std::string(table) + " table holds " +
                                    std::to_string(values[i]) + " at index " + std::to_string(i) +
                                    " (expected a probability in [0, 1])");
      }
    }
  };
  check_probabilities(tau.values, "translation");
  check_probabilities(delta.values, "distortion");
  check_probabilities(eta.values, "length");
  model.index_vocabularies();
  return model;
}

std::vector<RankedClass> Ibm2Model::rank(std::string_view text, ScorerKind scorer,
                                         int samples) const {
  const std::vector<int> english = english_ids(text);
  if (english.empty()) return {};
  const int classes = static_cast<int>(class_sources_.size());
  std::vector<RankedClass> ranked(classes);
  for (int index = 0; index < classes; ++index) {
    const std::vector<int>& source = class_sources_[index];
    double score = 0.0;
    switch (scorer) {
      case ScorerKind::kAdditive: score = additive_score(tables_, english, source); break;
      case ScorerKind::kLikelihood: score = log_likelihood_score(tables_, english, source); break;
      case ScorerKind::kSampled:
        score = sampled_score(tables_, english, source, samples,
                              fnv1a(english, settings_.sampling_seed + index));
        break;
    }
    ranked[index] = RankedClass{index, score, 0.0};
  }
  // Probabilities over the candidates: softmax of log-likelihoods, else score / sum.
  if (scorer == ScorerKind::kLikelihood) {
    double best = -std::numeric_limits<double>::infinity();
    for (const RankedClass& entry : ranked) best = std::max(best, entry.score);
    double total = 0.0;
    for (RankedClass& entry : ranked) {
      entry.probability = std::isfinite(best) ? std::exp(entry.score - best) : 1.0;
      total += entry.probability;
    }
    for (RankedClass& entry : ranked) entry.probability /= total;
  } else {
    double total = 0.0;
    for (const RankedClass& entry : ranked) total += entry.score;
    for (RankedClass& entry : ranked)
      entry.probability = total > 0.0 ? entry.score / total : 1.0 / classes;
  }
  // Best first; on equal scores the later candidate first (the paper's `>=` scan).
  std::sort(ranked.begin(), ranked.end(), [](const RankedClass& a, const RankedClass& b) {
    if (a.score != b.score) return a.score > b.score;
    return a.class_index > b.class_index;
  });
  return ranked;
}

}  // namespace strata::ibm2
