#pragma once
/// @file
/// The Multi models' network (spec §3.2-3.3): a sentence encoder, then MultiLevelHeads (shared
/// layer, per-level heads, level head). The Encoder (BagOfWordsEncoder, GruEncoder) provides
///
///   struct Cache; void initialize(double stddev, Random*); ParameterList<Scalar> parameters();
///   Matrix<Scalar> forward(sentences, int max_length, Random*, Cache*) const;  // train iff Cache
///   void backward(const Matrix<Scalar>& d_encoding, Cache*);
///
/// A plugin derives its network from MultiLevelNetwork and adds its Sizes (see
/// MultiLevelGrounder).

#include <utility>
#include <vector>

#include "strata/export.hpp"
#include "strata/nn/bag_of_words_encoder.hpp"
#include "strata/nn/gru_encoder.hpp"
#include "strata/nn/multi_level_heads.hpp"

namespace strata::nn {

template <class Scalar, class Encoder>
class STRATA_EXPORT MultiLevelNetwork {
 public:
  MultiLevelNetwork(Encoder encoder, const MultiLevelHeadSizes& head_sizes)
      : encoder_(std::move(encoder)), heads_(head_sizes) {}

  /// The encoder first, then the heads: the order of the draws from `random`.
  void initialize(double stddev, Random* random);
  /// One level-`level` minibatch: CE(level head k) + CE(level head); accumulates gradients of
  /// level_parameters(level). Sentences are cut to `max_length` tokens where the encoder reads
  /// words in order.
  Scalar train_step(const std::vector<const std::vector<int>*>& sentences, int level,
                    const std::vector<int>& labels, int max_length, Random* random);
  /// No dropout; thread-safe.
  typename MultiLevelHeads<Scalar>::Prediction predict(
      const std::vector<const std::vector<int>*>& sentences, int max_length) const;

  /// The encoder's parameters, then the heads'.
  ParameterList<Scalar> level_parameters(int level);
  ParameterList<Scalar> parameters();

 private:
  Encoder encoder_;
  MultiLevelHeads<Scalar> heads_;
};

extern template class MultiLevelNetwork<float, BagOfWordsEncoder<float>>;
extern template class MultiLevelNetwork<double, BagOfWordsEncoder<double>>;
extern template class MultiLevelNetwork<float, GruEncoder<float>>;
extern template class MultiLevelNetwork<double, GruEncoder<double>>;

}  // namespace strata::nn
