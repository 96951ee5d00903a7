// The "ibm2" grounder plugin.
#include "strata_ibm2/ibm2_grounder.hpp"

#include <algorithm>
#include <stdexcept>

#include "strata/model_file.hpp"
#include "strata_ibm2/ibm2_model_file.hpp"

namespace strata::ibm2 {

ParameterSchema Ibm2Grounder::parameter_schema() {
  ParameterSchema schema;
  schema.push_back(ParameterSpec{
      "scorer",
      ParameterType::kString,
      "likelihood = IBM2 likelihood eta * prod_j sum_i delta*tau (default, the more accurate); "
      "additive = the paper's Fig. 5 sum over all (i, j); sampled = the paper's Fig. 4 "
      "sampled alignments",
      std::string("likelihood"),
      std::nullopt,
      std::nullopt,
      {"likelihood", "additive", "sampled"}});
  schema.push_back(ParameterSpec{"ibm1_iterations",
                                 ParameterType::kInt,
                                 "IBM1 bake-in iterations (tau only)",
                                 std::int64_t{10},
                                 0.0,
                                 1000.0,
                                 {}});
  schema.push_back(ParameterSpec{"ibm2_iterations",
                                 ParameterType::kInt,
                                 "IBM2 EM iterations (tau and delta)",
                                 std::int64_t{15},
                                 0.0,
                                 1000.0,
                                 {}});
  schema.push_back(
      ParameterSpec{"shuffle_seed",
                    ParameterType::kInt,
                    "seed of the Python-2 shuffle of the training list (the paper: 21)",
                    std::int64_t{21},
                    0.0,
                    4294967295.0,
                    {}});
  schema.push_back(ParameterSpec{
      "tokenizer",
      ParameterType::kString,
      "normalized = raw user text (case, punctuation, digits); whitespace = the paper's "
      "protocol",
      std::string("normalized"),
      std::nullopt,
      std::nullopt,
      {"normalized", "whitespace"}});
  schema.push_back(
      ParameterSpec{"level_tag",
                    ParameterType::kBool,
                    "add the level as an aligned source token (the paper's Fig. 5; off for Fig. 4)",
                    true,
                    std::nullopt,
                    std::nullopt,
                    {}});
  schema.push_back(ParameterSpec{"samples",
                                 ParameterType::kInt,
                                 "alignment samples of the sampled scorer",
                                 std::int64_t{500},
                                 1.0,
                                 1000000.0,
                                 {}});
  return schema;
}

void Ibm2Grounder::configure(const PluginContext&, const ParameterValues& parameters) {
  const std::string& scorer = parameters.get_string("scorer");
  scorer_ = scorer == "additive"  ? ScorerKind::kAdditive
            : scorer == "sampled" ? ScorerKind::kSampled
                                  : ScorerKind::kLikelihood;
  settings_.schedule.ibm1_iterations = static_cast<int>(parameters.get_int("ibm1_iterations"));
  settings_.schedule.ibm2_iterations = static_cast<int>(parameters.get_int("ibm2_iterations"));
  settings_.shuffle_seed = static_cast<std::uint32_t>(parameters.get_int("shuffle_seed"));
  settings_.tokenizer = parameters.get_string("tokenizer") == "whitespace"
                            ? TokenizerMode::kWhitespace
                            : TokenizerMode::kNormalized;
  settings_.level_tag = parameters.get_bool("level_tag");
  samples_ = static_cast<int>(parameters.get_int("samples"));
}

void Ibm2Grounder::train(const TrainingData& data, const TrainOptions& options) {
  ModelSettings settings = settings_;
  // The shuffle seed is part of the paper's protocol (fixed for every trial); the run seed
  // only drives the sampled scorer.
  settings.sampling_seed = options.seed != 0 ? options.seed : settings_.shuffle_seed;
  model_ = Ibm2Model::train(data, settings, options.progress);
}

void Ibm2Grounder::save(const std::filesystem::path& file) const {
  if (!model_) throw std::logic_error("ibm2: nothing to save: the grounder is not trained");
  save_model(*model_, file);
}

void Ibm2Grounder::load(const std::filesystem::path& file) {
  model_ = load_model(file);
}

GroundingResult Ibm2Grounder::ground(std::string_view text, const GroundingWorld& /*world*/,
                                     int k) const {
  return GroundingResult{rank(text, k), {}};
}

std::vector<GroundingHypothesis> Ibm2Grounder::rank(std::string_view text, int k) const {
  if (!model_) throw std::logic_error("ibm2: ground() called before train() or load()");
  if (k <= 0) return {};
  const std::vector<RankedClass> ranked = model_->rank(text, scorer_, samples_);
  std::vector<GroundingHypothesis> hypotheses;
  const std::size_t count = std::min<std::size_t>(ranked.size(), static_cast<std::size_t>(k));
  for (std::size_t index = 0; index < count; ++index) {
    const auto& [level, label] = model_->inventory().classes[ranked[index].class_index];
    hypotheses.push_back(GroundingHypothesis{level, label, ranked[index].probability});
  }
  return hypotheses;
}

}  // namespace strata::ibm2

STRATA_PLUGIN(strata::ibm2::Ibm2Grounder, kGrounder, "ibm2", "1.0.0",
              "IBM Model 2 reranker over level-tagged goals (the paper's SMT baseline)")
