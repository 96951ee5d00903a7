// The ibm2 grounder's parameter schema and its typed values (see ibm2_params.hpp).
#include "strata_ibm2/ibm2_params.hpp"

namespace strata::ibm2 {

namespace {

const char* scorer_name(ScorerKind scorer) {
  switch (scorer) {
    case ScorerKind::kAdditive: return "additive";
    case ScorerKind::kSampled: return "sampled";
    case ScorerKind::kLikelihood: break;
  }
  return "likelihood";
}

}  // namespace

ParameterSchema Ibm2Params::schema() {
  const Ibm2Params defaults;
  return {
      ParameterSpec::text(
          "scorer",
          "likelihood = IBM2 likelihood eta * prod_j sum_i delta*tau (default, the more "
          "accurate); additive = the paper's Fig. 5 sum over all (i, j); sampled = the paper's "
          "Fig. 4 sampled alignments",
          scorer_name(defaults.scorer), {"likelihood", "additive", "sampled"}),
      ParameterSpec::integer("ibm1_iterations", "IBM1 bake-in iterations (tau only)",
                             defaults.ibm1_iterations, 0.0, 1000.0),
      ParameterSpec::integer("ibm2_iterations", "IBM2 EM iterations (tau and delta)",
                             defaults.ibm2_iterations, 0.0, 1000.0),
      ParameterSpec::integer("shuffle_seed",
                             "seed of the Python-2 shuffle of the training list (the paper: 21)",
                             defaults.shuffle_seed, 0.0, 4294967295.0),
      ParameterSpec::text(
          "tokenizer",
          "normalized = raw user text (case, punctuation, digits); whitespace = "
          "the paper's protocol",
          defaults.tokenizer == TokenizerMode::kWhitespace ? "whitespace" : "normalized",
          {"normalized", "whitespace"}),
      ParameterSpec::boolean(
          "level_tag",
          "add the level as an aligned source token (the paper's Fig. 5; off for Fig. 4)",
          defaults.level_tag),
      ParameterSpec::integer("samples", "alignment samples of the sampled scorer", defaults.samples,
                             1.0, 1000000.0),
  };
}

Ibm2Params Ibm2Params::from(const ParameterValues& values) {
  Ibm2Params params;
  const std::string& scorer = values.get_string("scorer");
  params.scorer = scorer == "additive"  ? ScorerKind::kAdditive
                  : scorer == "sampled" ? ScorerKind::kSampled
                                        : ScorerKind::kLikelihood;
  params.ibm1_iterations = static_cast<int>(values.get_int("ibm1_iterations"));
  params.ibm2_iterations = static_cast<int>(values.get_int("ibm2_iterations"));
  params.shuffle_seed = static_cast<std::uint32_t>(values.get_int("shuffle_seed"));
  params.tokenizer = values.get_string("tokenizer") == "whitespace" ? TokenizerMode::kWhitespace
                                                                    : TokenizerMode::kNormalized;
  params.level_tag = values.get_bool("level_tag");
  params.samples = static_cast<int>(values.get_int("samples"));
  return params;
}

ModelSettings Ibm2Params::model_settings() const {
  ModelSettings settings;
  settings.tokenizer = tokenizer;
  settings.level_tag = level_tag;
  settings.shuffle_seed = shuffle_seed;
  settings.schedule.ibm1_iterations = ibm1_iterations;
  settings.schedule.ibm2_iterations = ibm2_iterations;
  return settings;
}

}  // namespace strata::ibm2
