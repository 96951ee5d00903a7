#pragma once
/// @file
/// The ibm2 grounder's parameters (the world file's `grounder.parameters`), declared once: the
/// schema the loader validates against and the typed values the grounder reads once in
/// configure().

#include <cstdint>

#include "strata/parameters.hpp"
#include "strata/text.hpp"
#include "strata_ibm2/ibm2_model.hpp"
#include "strata_ibm2/ibm2_scoring.hpp"

namespace strata::ibm2 {

struct Ibm2Params {
  /// How candidates are scored: likelihood (IBM2 likelihood eta * prod_j sum_i delta * tau, the
  /// more accurate), additive (the paper's Fig. 5) or sampled (the paper's Fig. 4).
  /// Default likelihood.
  ScorerKind scorer = ScorerKind::kLikelihood;
  /// IBM1 bake-in iterations (tau only), in [0, 1000]. Default 10.
  int ibm1_iterations = 10;
  /// IBM2 EM iterations (tau and delta), in [0, 1000]. Default 15.
  int ibm2_iterations = 15;
  /// Seed of the Python-2 shuffle of the training list, in [0, 2^32). Default 21 (the paper).
  std::uint32_t shuffle_seed = 21;
  /// normalized (raw user text: case, punctuation, digits) or whitespace (the paper's
  /// protocol). Default normalized.
  TokenizerMode tokenizer = TokenizerMode::kNormalized;
  /// Add the level as an aligned source token (the paper's Fig. 5; off for Fig. 4).
  /// Default true.
  bool level_tag = true;
  /// Alignment samples of the sampled scorer, in [1, 10^6]. Default 500.
  int samples = 500;

  /// The schema, with the defaults above.
  static ParameterSchema schema();
  /// Reads values validated against schema().
  static Ibm2Params from(const ParameterValues& values);
  /// The training settings these parameters give (sampling_seed left at its default).
  ModelSettings model_settings() const;
};

}  // namespace strata::ibm2
