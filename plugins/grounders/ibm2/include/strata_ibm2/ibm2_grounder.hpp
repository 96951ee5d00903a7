#pragma once
// The "ibm2" grounder plugin: IBM Model 2 as a reranker over the tagged candidate classes, the
// paper's statistical machine-translation baseline (Arumugam et al., RSS 2017, Fig. 5).

#include <memory>
#include <optional>

#include "strata/grounder.hpp"
#include "strata_ibm2/ibm2_model.hpp"

namespace strata::ibm2 {

class Ibm2Grounder final : public Grounder {
 public:
  /// scorer (likelihood | additive | sampled; default likelihood, the better one; the paper's
  /// Fig. 5 used additive, Fig. 4 sampled), ibm1_iterations 10, ibm2_iterations 15,
  /// shuffle_seed 21, tokenizer (normalized | whitespace; the paper's protocol = whitespace),
  /// level_tag true, samples 500.
  static ParameterSchema parameter_schema();

  void configure(const PluginContext& context, const ParameterValues& parameters) override;
  void train(const TrainingData& data, const TrainOptions& options) override;
  bool trained() const override { return model_.has_value(); }
  void save(const std::filesystem::path& file) const override;
  void load(const std::filesystem::path& file) override;
  /// The paper's grounder ignores the world: it ranks the corpus's classes.
  GroundingResult ground(std::string_view text, const GroundingWorld& world, int k) const override;
  /// The top `k` corpus classes for `text`.
  std::vector<GroundingHypothesis> rank(std::string_view text, int k) const;

 private:
  ModelSettings settings_;
  ScorerKind scorer_ = ScorerKind::kLikelihood;
  int samples_ = 500;
  std::optional<Ibm2Model> model_;
};

}  // namespace strata::ibm2
