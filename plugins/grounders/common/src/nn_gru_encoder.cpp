// Embedding + dropout + GRU sentence encoder.
#include "strata/nn/gru_encoder.hpp"

namespace strata::nn {

template <class Scalar>
GruEncoder<Scalar>::GruEncoder(int vocabulary_size, int embedding_size, int hidden_size,
                               double keep_probability)
    : embedding_("embedding", vocabulary_size, embedding_size),
      dropout_(keep_probability),
      gru_("gru", embedding_size, hidden_size) {}

template <class Scalar>
void GruEncoder<Scalar>::initialize(double stddev, Random* random) {
  embedding_.initialize(stddev, random);
  gru_.initialize(random);
}

template <class Scalar>
Matrix<Scalar> GruEncoder<Scalar>::forward(const std::vector<const std::vector<int>*>& sentences,
                                           int max_length, Random* random, Cache* cache) const {
  PackedSequences local_packing;
  PackedSequences& packing = cache != nullptr ? cache->packing : local_packing;
  packing = PackedSequences::pack(sentences, max_length);
  const Matrix<Scalar> embedded = embedding_.lookup(packing.ids);
  const Matrix<Scalar> dropped =
      dropout_.forward(embedded, random, cache != nullptr ? &cache->dropout : nullptr);
  const Matrix<Scalar> final_state =
      gru_.forward(dropped, packing, cache != nullptr ? &cache->gru : nullptr);
  Matrix<Scalar> encoding(final_state.rows(), final_state.cols());
  for (int j = 0; j < packing.batch(); ++j) encoding.col(packing.order[j]) = final_state.col(j);
  return encoding;
}

template <class Scalar>
void GruEncoder<Scalar>::backward(const Matrix<Scalar>& d_encoding, Cache* cache) {
  const PackedSequences& packing = cache->packing;
  Matrix<Scalar> d_final(d_encoding.rows(), d_encoding.cols());
  for (int j = 0; j < packing.batch(); ++j) d_final.col(j) = d_encoding.col(packing.order[j]);
  const Matrix<Scalar> d_dropped = gru_.backward(d_final, cache->gru);
  embedding_.backward_lookup(packing.ids, dropout_.backward(d_dropped, cache->dropout));
}

template <class Scalar>
GruInference<Scalar> GruEncoder<Scalar>::inference() const {
  return GruInference<Scalar>(embedding_.table(), gru_.input_weight(), gru_.hidden_weight(),
                              gru_.bias());
}

template <class Scalar>
ParameterList<Scalar> GruEncoder<Scalar>::parameters() {
  ParameterList<Scalar> all = embedding_.parameters();
  for (Parameter<Scalar>* parameter : gru_.parameters()) all.push_back(parameter);
  return all;
}

template class GruEncoder<float>;
template class GruEncoder<double>;

}  // namespace strata::nn
