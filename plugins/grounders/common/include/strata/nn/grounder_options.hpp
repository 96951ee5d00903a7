#pragma once
/// @file
/// The neural grounders' shared parameters, with the paper's defaults (spec §3.1), and their
/// schema entries so each plugin declares exactly the ones it uses.

#include <cstdint>
#include <string>

#include "strata/export.hpp"
#include "strata/parameters.hpp"
#include "strata/text.hpp"

namespace strata::nn {

/// Which model a schema is for: decides which size parameters exist.
enum class NeuralModel : int { kMultiNn = 0, kMultiRnn = 1, kSingleRnn = 2 };

struct STRATA_EXPORT GrounderOptions {
  int embedding_size = 30;
  int gru_size = 50;
  int hidden1_size = 60;
  int hidden2_size = 50;
  int level_hidden_size = 20;
  double keep_probability = 0.5;
  int batch_size = 16;
  int epochs = 50;
  double learning_rate = 1e-3;
  double init_stddev = 0.5;
  std::uint64_t seed = 1;
  std::uint32_t shuffle_seed = 21;
  TokenizerMode tokenizer = TokenizerMode::kNormalized;
  int ensemble = 1;  ///< > 1: average the softmax of independently seeded members (not the paper)

  static ParameterSchema schema(NeuralModel model);
  /// Reads the values `schema(model)` declares (others keep their defaults).
  static GrounderOptions from(const ParameterValues& values, NeuralModel model);
};

STRATA_EXPORT std::string tokenizer_name(TokenizerMode mode);

}  // namespace strata::nn
