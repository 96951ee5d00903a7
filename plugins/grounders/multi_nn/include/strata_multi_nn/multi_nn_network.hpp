#pragma once
// The Multi-NN network (spec §3.2): count bag-of-words x embedding (= sum of the words'
// embeddings), dropout, then the shared layer, per-level heads and the level head.

#include <array>

#include "strata/model_file.hpp"
#include "strata/nn/bag_of_words_encoder.hpp"
#include "strata/nn/grounder_options.hpp"
#include "strata/nn/multi_level_network.hpp"
#include "strata/nn/multi_level_sizes.hpp"

namespace strata::multi_nn {

struct MultiNnSizes : nn::MultiLevelSizes {
  void write(BinaryWriter* writer) const;
  /// Throws ModelFileError on implausible sizes.
  static MultiNnSizes read(BinaryReader* reader);
  /// The network's weight matrices, for nn::check_layer_sizes_fit.
  std::vector<nn::LayerPair> weight_layers() const {
    return MultiLevelSizes::weight_layers({}, "embedding", embedding);
  }
};

template <class Scalar>
class MultiNnNetwork : public nn::MultiLevelNetwork<Scalar, nn::BagOfWordsEncoder<Scalar>> {
 public:
  using Sizes = MultiNnSizes;
  static Sizes make_sizes(const nn::GrounderOptions& options, int vocabulary,
                          const std::array<int, kNumLevels>& classes) {
    return Sizes{nn::MultiLevelSizes::from_options(options, vocabulary, classes)};
  }

  explicit MultiNnNetwork(const Sizes& sizes)
      : nn::MultiLevelNetwork<Scalar, nn::BagOfWordsEncoder<Scalar>>(
            nn::BagOfWordsEncoder<Scalar>(sizes.vocabulary, sizes.embedding,
                                          sizes.keep_probability),
            sizes.head_sizes(sizes.embedding)),
        sizes_(sizes) {}

  const Sizes& sizes() const { return sizes_; }

 private:
  Sizes sizes_;
};

}  // namespace strata::multi_nn
