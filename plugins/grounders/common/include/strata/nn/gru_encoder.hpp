#pragma once
/// @file
/// The RNN models' sentence encoder: embedding lookup, dropout on every embedded element, GRU,
/// final state at each sentence's last real token (spec §3.3-3.4).

#include <string>
#include <vector>

#include "strata/export.hpp"
#include "strata/nn/dropout.hpp"
#include "strata/nn/embedding.hpp"
#include "strata/nn/gru.hpp"
#include "strata/nn/gru_inference.hpp"

namespace strata::nn {

template <class Scalar>
class STRATA_EXPORT GruEncoder {
 public:
  struct Cache {
    PackedSequences packing;
    typename Dropout<Scalar>::Cache dropout;
    typename Gru<Scalar>::Cache gru;
  };

  GruEncoder() = default;
  GruEncoder(int vocabulary_size, int embedding_size, int hidden_size, double keep_probability);

  /// Truncated normal on the embedding, the GRU's own initialiser on the GRU.
  void initialize(double stddev, Random* random);

  /// [hidden x sentences], column b = sentence b (ids cut to `max_length` tokens, 0 = no cut).
  /// Training when `cache` is non-null (dropout from `random`); else inference, thread-safe.
  Matrix<Scalar> forward(const std::vector<const std::vector<int>*>& sentences, int max_length,
                         Random* random, Cache* cache) const;
  void backward(const Matrix<Scalar>& d_encoding, Cache* cache);

  /// Inference from a snapshot of the weights as they are now (see GruInference): the same
  /// encodings as forward() without a cache, faster; make it again after the weights change.
  GruInference<Scalar> inference() const;

  ParameterList<Scalar> parameters();
  int hidden_size() const { return gru_.hidden(); }

 private:
  Embedding<Scalar> embedding_;
  Dropout<Scalar> dropout_;
  Gru<Scalar> gru_;
};

extern template class GruEncoder<float>;
extern template class GruEncoder<double>;

}  // namespace strata::nn
