// Bag-of-words sum + dropout sentence encoder.
#include "strata/nn/bag_of_words_encoder.hpp"

namespace strata::nn {

template <class Scalar>
BagOfWordsEncoder<Scalar>::BagOfWordsEncoder(int vocabulary_size, int embedding_size,
                                             double keep_probability)
    : embedding_("embedding", vocabulary_size, embedding_size), dropout_(keep_probability) {}

template <class Scalar>
void BagOfWordsEncoder<Scalar>::initialize(double stddev, Random* random) {
  embedding_.initialize(stddev, random);
}

template <class Scalar>
Matrix<Scalar> BagOfWordsEncoder<Scalar>::forward(
    const std::vector<const std::vector<int>*>& sentences, int /*max_length*/, Random* random,
    Cache* cache) const {
  Matrix<Scalar> summed = embedding_.bag_sum(sentences);
  if (cache == nullptr) return summed;
  cache->sentences = sentences;  // backward scatters into the same words' columns
  return dropout_.forward(summed, random, &cache->dropout);
}

template <class Scalar>
void BagOfWordsEncoder<Scalar>::backward(const Matrix<Scalar>& d_encoding, Cache* cache) {
  embedding_.backward_bag_sum(cache->sentences, dropout_.backward(d_encoding, cache->dropout));
}

template class BagOfWordsEncoder<float>;
template class BagOfWordsEncoder<double>;

}  // namespace strata::nn
