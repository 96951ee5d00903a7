#pragma once
/// @file
/// The layer sizes every Multi model (Multi-NN, Multi-RNN) has, and their model-file layout:
/// a plugin's Sizes derives from MultiLevelSizes and adds its encoder's own sizes.

#include <array>
#include <initializer_list>
#include <vector>

#include "strata/export.hpp"
#include "strata/level.hpp"
#include "strata/model_file.hpp"
#include "strata/nn/grounder_options.hpp"
#include "strata/nn/multi_level_heads.hpp"
#include "strata/nn/parameter_io.hpp"

namespace strata::nn {

struct STRATA_EXPORT MultiLevelSizes {
  int vocabulary = 2;
  int embedding = 30;
  int hidden1 = 60;
  int hidden2 = 50;
  int level_hidden = 20;
  std::array<int, kNumLevels> classes{};
  double keep_probability = 0.5;

  /// The sizes `options` give for a `vocabulary`-word model with `classes` labels per level.
  static MultiLevelSizes from_options(const GrounderOptions& options, int vocabulary,
                                      const std::array<int, kNumLevels>& classes);
  /// MultiLevelHeads on top of an encoding with `encoding_size` rows.
  MultiLevelHeadSizes head_sizes(int encoding_size) const;
  /// The weight matrices of a network of these sizes (for check_layer_sizes_fit): the
  /// embedding, then `encoder` (the encoder's own matrices), then the heads on an encoding of
  /// size `encoding` (size field `encoding_field`).
  std::vector<LayerPair> weight_layers(std::vector<LayerPair> encoder, const char* encoding_field,
                                       int encoding) const;

 protected:
  /// Model-file layout: u32 vocabulary, embedding, each of `encoder_sizes`, hidden1, hidden2,
  /// level_hidden, the per-level class counts, then f64 keep_probability.
  void write_with_encoder_sizes(BinaryWriter* writer,
                                std::initializer_list<int> encoder_sizes) const;
  /// Reads that layout into these sizes and `encoder_sizes`; throws ModelFileError on
  /// implausible or zero layer sizes.
  void read_with_encoder_sizes(BinaryReader* reader, std::initializer_list<int*> encoder_sizes);
};

}  // namespace strata::nn
