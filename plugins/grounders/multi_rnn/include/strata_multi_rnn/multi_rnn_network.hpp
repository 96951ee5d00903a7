#pragma once
// The Multi-RNN network (spec §3.3): embedding + dropout, GRU final state, then the shared
// layer, per-level heads and the level head.

#include <array>

#include "strata/model_file.hpp"
#include "strata/nn/grounder_options.hpp"
#include "strata/nn/gru_encoder.hpp"
#include "strata/nn/multi_level_network.hpp"
#include "strata/nn/multi_level_sizes.hpp"

namespace strata::multi_rnn {

struct MultiRnnSizes : nn::MultiLevelSizes {
  int gru = 50;

  void write(BinaryWriter* writer) const;
  /// Throws ModelFileError on implausible sizes.
  static MultiRnnSizes read(BinaryReader* reader);
  /// The network's weight matrices, for nn::check_layer_sizes_fit.
  std::vector<nn::LayerPair> weight_layers() const {
    const auto size = [](int value) { return static_cast<std::uint64_t>(value); };
    return MultiLevelSizes::weight_layers({{"embedding", size(embedding), "gru", size(gru)}}, "gru",
                                          gru);
  }
};

template <class Scalar>
class MultiRnnNetwork : public nn::MultiLevelNetwork<Scalar, nn::GruEncoder<Scalar>> {
 public:
  using Sizes = MultiRnnSizes;
  static Sizes make_sizes(const nn::GrounderOptions& options, int vocabulary,
                          const std::array<int, kNumLevels>& classes) {
    return Sizes{nn::MultiLevelSizes::from_options(options, vocabulary, classes), options.gru_size};
  }

  explicit MultiRnnNetwork(const Sizes& sizes)
      : nn::MultiLevelNetwork<Scalar, nn::GruEncoder<Scalar>>(
            nn::GruEncoder<Scalar>(sizes.vocabulary, sizes.embedding, sizes.gru,
                                   sizes.keep_probability),
            sizes.head_sizes(sizes.gru)),
        sizes_(sizes) {}

  const Sizes& sizes() const { return sizes_; }

 private:
  Sizes sizes_;
};

}  // namespace strata::multi_rnn
