#pragma once
/// @file
/// The Multi-NN sentence encoder (spec §3.2): the count bag of words times the embedding (= the
/// sum of the words' embeddings), then dropout.

#include <vector>

#include "strata/export.hpp"
#include "strata/nn/dropout.hpp"
#include "strata/nn/embedding.hpp"

namespace strata::nn {

template <class Scalar>
class STRATA_EXPORT BagOfWordsEncoder {
 public:
  struct Cache {
    std::vector<const std::vector<int>*> sentences;
    typename Dropout<Scalar>::Cache dropout;
  };

  BagOfWordsEncoder() = default;
  BagOfWordsEncoder(int vocabulary_size, int embedding_size, double keep_probability);

  void initialize(double stddev, Random* random);

  /// [embedding x sentences], column b = sentence b. `max_length` is unused: a bag of words has
  /// no length limit. Training when `cache` is non-null (dropout from `random`); else inference,
  /// thread-safe.
  Matrix<Scalar> forward(const std::vector<const std::vector<int>*>& sentences, int max_length,
                         Random* random, Cache* cache) const;
  void backward(const Matrix<Scalar>& d_encoding, Cache* cache);

  ParameterList<Scalar> parameters() { return embedding_.parameters(); }
  int encoding_size() const { return embedding_.dimension(); }

 private:
  Embedding<Scalar> embedding_;
  Dropout<Scalar> dropout_;
};

extern template class BagOfWordsEncoder<float>;
extern template class BagOfWordsEncoder<double>;

}  // namespace strata::nn
