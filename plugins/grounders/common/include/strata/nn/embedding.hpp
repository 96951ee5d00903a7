#pragma once
/// @file
/// Word embeddings: a lookup of one column per token, and the bag-of-words sum (count-weighted
/// sum of embeddings, i.e. counts x E) used by Multi-NN.

#include <string>
#include <vector>

#include "strata/export.hpp"
#include "strata/nn/parameter.hpp"
#include "strata/nn/random.hpp"

namespace strata::nn {

template <class Scalar>
class STRATA_EXPORT Embedding {
 public:
  Embedding() = default;
  Embedding(const std::string& name, int vocabulary_size, int dimension);

  void initialize(double stddev, Random* random);

  /// [dimension x ids.size()]: column j is the embedding of ids[j].
  Matrix<Scalar> lookup(const std::vector<int>& ids) const;
  void backward_lookup(const std::vector<int>& ids, const Matrix<Scalar>& d_output);

  /// [dimension x bags.size()]: column j is the sum of the embeddings of bags[j]'s ids
  /// (repeats counted); an empty bag gives a zero column.
  Matrix<Scalar> bag_sum(const std::vector<const std::vector<int>*>& bags) const;
  void backward_bag_sum(const std::vector<const std::vector<int>*>& bags,
                        const Matrix<Scalar>& d_output);

  ParameterList<Scalar> parameters() { return {&table_}; }
  int vocabulary_size() const { return static_cast<int>(table_.value.cols()); }
  const Matrix<Scalar>& table() const { return table_.value; }
  int dimension() const { return static_cast<int>(table_.value.rows()); }

 private:
  Parameter<Scalar> table_;  // [dimension x vocabulary], one column per word
};

extern template class Embedding<float>;
extern template class Embedding<double>;

}  // namespace strata::nn
