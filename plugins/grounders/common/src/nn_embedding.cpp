// Embedding lookup and bag-of-words sum with their scatter-add gradients.
#include "strata/nn/embedding.hpp"
#include "strata/nn/initializers.hpp"

namespace strata::nn {

template <class Scalar>
Embedding<Scalar>::Embedding(const std::string& name, int vocabulary_size, int dimension)
    : table_(name + ".table", dimension, vocabulary_size) {}

template <class Scalar>
void Embedding<Scalar>::initialize(double stddev, Random* random) {
  fill_truncated_normal(&table_.value, stddev, random);
}

template <class Scalar>
Matrix<Scalar> Embedding<Scalar>::lookup(const std::vector<int>& ids) const {
  Matrix<Scalar> output(table_.value.rows(), static_cast<Eigen::Index>(ids.size()));
  for (std::size_t j = 0; j < ids.size(); ++j) output.col(j) = table_.value.col(ids[j]);
  return output;
}

template <class Scalar>
void Embedding<Scalar>::backward_lookup(const std::vector<int>& ids,
                                        const Matrix<Scalar>& d_output) {
  for (std::size_t j = 0; j < ids.size(); ++j) table_.gradient.col(ids[j]) += d_output.col(j);
}

template <class Scalar>
Matrix<Scalar> Embedding<Scalar>::bag_sum(const std::vector<const std::vector<int>*>& bags) const {
  Matrix<Scalar> output =
      Matrix<Scalar>::Zero(table_.value.rows(), static_cast<Eigen::Index>(bags.size()));
  for (std::size_t j = 0; j < bags.size(); ++j) {
    for (const int id : *bags[j]) output.col(j) += table_.value.col(id);
  }
  return output;
}

template <class Scalar>
void Embedding<Scalar>::backward_bag_sum(const std::vector<const std::vector<int>*>& bags,
                                         const Matrix<Scalar>& d_output) {
  for (std::size_t j = 0; j < bags.size(); ++j) {
    for (const int id : *bags[j]) table_.gradient.col(id) += d_output.col(j);
  }
}

template class Embedding<float>;
template class Embedding<double>;

}  // namespace strata::nn
