// The Multi models' shared layer sizes and their model-file layout.
#include <cstdint>
#include <string>
#include <vector>

#include "strata/nn/multi_level_sizes.hpp"

namespace strata::nn {

MultiLevelSizes MultiLevelSizes::from_options(const GrounderOptions& options, int vocabulary,
                                              const std::array<int, kNumLevels>& classes) {
  MultiLevelSizes sizes;
  sizes.vocabulary = vocabulary;
  sizes.embedding = options.embedding_size;
  sizes.hidden1 = options.hidden1_size;
  sizes.hidden2 = options.hidden2_size;
  sizes.level_hidden = options.level_hidden_size;
  sizes.classes = classes;
  sizes.keep_probability = options.keep_probability;
  return sizes;
}

MultiLevelHeadSizes MultiLevelSizes::head_sizes(int encoding_size) const {
  MultiLevelHeadSizes heads;
  heads.input = encoding_size;
  heads.shared = hidden1;
  heads.head_hidden = hidden2;
  heads.level_hidden = level_hidden;
  heads.classes = classes;
  heads.keep_probability = keep_probability;
  return heads;
}

std::vector<LayerPair> MultiLevelSizes::weight_layers(std::vector<LayerPair> encoder,
                                                      const char* encoding_field,
                                                      int encoding) const {
  const auto size = [](int value) { return static_cast<std::uint64_t>(value); };
  std::vector<LayerPair> pairs = {{"vocabulary", size(vocabulary), "embedding", size(embedding)}};
  pairs.insert(pairs.end(), encoder.begin(), encoder.end());
  pairs.push_back({encoding_field, size(encoding), "hidden1", size(hidden1)});
  pairs.push_back({"hidden1", size(hidden1), "level_hidden", size(level_hidden)});
  pairs.push_back({"level_hidden", size(level_hidden), "levels", size(kNumLevels)});
  static const char* const kClassFields[] = {"classes[0]", "classes[1]", "classes[2]"};
  for (int level = 0; level < kNumLevels; ++level) {
    pairs.push_back({"hidden1", size(hidden1), "hidden2", size(hidden2)});
    pairs.push_back({"hidden2", size(hidden2), kClassFields[level], size(classes[level])});
  }
  return pairs;
}

void MultiLevelSizes::write_with_encoder_sizes(BinaryWriter* writer,
                                               std::initializer_list<int> encoder_sizes) const {
  std::vector<int> layer_sizes = {vocabulary, embedding};
  layer_sizes.insert(layer_sizes.end(), encoder_sizes);
  layer_sizes.insert(layer_sizes.end(), {hidden1, hidden2, level_hidden});
  layer_sizes.insert(layer_sizes.end(), classes.begin(), classes.end());
  for (const int size : layer_sizes) writer->u32(static_cast<std::uint32_t>(size));
  writer->f64(keep_probability);
}

void MultiLevelSizes::read_with_encoder_sizes(BinaryReader* reader,
                                              std::initializer_list<int*> encoder_sizes) {
  std::vector<int*> layer_sizes = {&vocabulary, &embedding};
  layer_sizes.insert(layer_sizes.end(), encoder_sizes);
  layer_sizes.insert(layer_sizes.end(), {&hidden1, &hidden2, &level_hidden});
  for (int& class_count : classes) layer_sizes.push_back(&class_count);
  for (int* size : layer_sizes) {
    const std::uint32_t value = reader->u32();
    if (value > (1u << 24)) throw ModelFileError("implausible layer size " + std::to_string(value));
    *size = static_cast<int>(value);
  }
  bool any_zero_layer =
      vocabulary < 2 || embedding == 0 || hidden1 == 0 || hidden2 == 0 || level_hidden == 0;
  for (const int* size : encoder_sizes) any_zero_layer = any_zero_layer || *size == 0;
  // A level may have no classes (no head), so class counts may be zero.
  if (any_zero_layer) throw ModelFileError("model has a zero layer size");
  keep_probability = reader->f64();
  if (!(keep_probability > 0.0 && keep_probability <= 1.0)) {
    throw ModelFileError("dropout keep probability " + std::to_string(keep_probability) +
                         " is not in (0, 1]");
  }
}

}  // namespace strata::nn
