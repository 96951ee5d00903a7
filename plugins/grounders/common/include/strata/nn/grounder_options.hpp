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

/// The neural grounders' parameters (the world file's `grounder.parameters`), declared once:
/// the schema each model's plugin validates against and the typed values it reads once in
/// configure(). Defaults are the paper's (spec §3.1) unless said.
struct STRATA_EXPORT GrounderOptions {
  /// Word embedding width, in [1, 4096]. Default 30.
  int embedding_size = 30;
  /// GRU state width (multi_rnn, single_rnn), in [1, 4096]. Default 50.
  int gru_size = 50;
  /// First hidden layer (shared in the Multi models), in [1, 4096]. Default 60.
  int hidden1_size = 60;
  /// Second hidden layer (per level in the Multi models), in [1, 4096]. Default 50.
  int hidden2_size = 50;
  /// Hidden layer of the level head (multi_nn, multi_rnn), in [1, 4096]. Default 20.
  int level_hidden_size = 20;
  /// Dropout keep probability in training, in [0.01, 1]. Default 0.5.
  double keep_probability = 0.5;
  /// Minibatch size, in [1, 65536]. Default 16.
  int batch_size = 16;
  /// Training epochs, in [0, 100000]. Default 50 (the paper: 5 x 10).
  int epochs = 50;
  /// Adam learning rate, in [1e-9, 10]. Default 1e-3.
  double learning_rate = 1e-3;
  /// Truncated-normal stddev of embeddings and dense layers, in [1e-6, 100]. Default 0.5.
  double init_stddev = 0.5;
  /// Seed of initialisation and dropout, in [0, 2^32); 0 reads as 1. Default 1.
  std::uint64_t seed = 1;
  /// Seed of the one Python-2 shuffle of the training list (single_rnn). Default 21 (the paper).
  std::uint32_t shuffle_seed = 21;
  /// normalized (raw user text: case, punctuation, digits) or whitespace (the paper's
  /// protocol). Default normalized.
  TokenizerMode tokenizer = TokenizerMode::kNormalized;
  /// Members averaged at grounding, trained in parallel, in [1, 64]. Default 1 (the paper);
  /// > 1 averages the softmax of independently seeded members.
  int ensemble = 1;

  /// The schema of `model`'s parameters (only the sizes it has), with the defaults above.
  static ParameterSchema schema(NeuralModel model);
  /// Reads values validated against `schema(model)`; the others keep their defaults.
  static GrounderOptions from(const ParameterValues& values, NeuralModel model);
};

STRATA_EXPORT std::string tokenizer_name(TokenizerMode mode);

}  // namespace strata::nn
