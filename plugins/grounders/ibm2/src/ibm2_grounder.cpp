// The "ibm2" grounder plugin.
#include "strata_ibm2/ibm2_grounder.hpp"

#include <algorithm>
#include <stdexcept>

#include "strata/model_file.hpp"
#include "strata_ibm2/ibm2_model_file.hpp"

namespace strata::ibm2 {

ParameterSchema Ibm2Grounder::parameter_schema() {
  return Ibm2Params::schema();
}

void Ibm2Grounder::configure(const PluginContext&, const ParameterValues& parameters) {
  params_ = Ibm2Params::from(parameters);
}

void Ibm2Grounder::train(const TrainingData& data, const TrainOptions& options) {
  ModelSettings settings = params_.model_settings();
  // The shuffle seed is part of the paper's protocol (fixed for every trial); the run seed
  // only drives the sampled scorer.
  settings.sampling_seed = options.seed != 0 ? options.seed : params_.shuffle_seed;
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
  const std::vector<RankedClass> ranked = model_->rank(text, params_.scorer, params_.samples);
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
