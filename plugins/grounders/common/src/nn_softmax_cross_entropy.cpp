// Softmax and mean sparse cross-entropy with its gradient (p - onehot) / batch.
#include <cmath>
#include <stdexcept>
#include <string>

#include "strata/nn/softmax_cross_entropy.hpp"

namespace strata::nn {

template <class Scalar>
Matrix<Scalar> softmax_columns(const Matrix<Scalar>& logits) {
  Matrix<Scalar> probabilities(logits.rows(), logits.cols());
  for (Eigen::Index j = 0; j < logits.cols(); ++j) {
    const Scalar top = logits.col(j).maxCoeff();
    probabilities.col(j) = (logits.col(j).array() - top).exp().matrix();
    probabilities.col(j) /= probabilities.col(j).sum();
  }
  return probabilities;
}

template <class Scalar>
Scalar softmax_cross_entropy(const Matrix<Scalar>& logits, const std::vector<int>& labels,
                             Matrix<Scalar>* d_logits) {
  if (static_cast<Eigen::Index>(labels.size()) != logits.cols()) {
    throw std::invalid_argument("softmax_cross_entropy: " + std::to_string(labels.size()) +
                                " labels for " + std::to_string(logits.cols()) + " columns");
  }
  const Eigen::Index batch = logits.cols();
  if (batch == 0) {
    if (d_logits != nullptr) d_logits->setZero(logits.rows(), 0);
    return Scalar(0);
  }
  double loss = 0.0;
  Matrix<Scalar> probabilities = softmax_columns(logits);
  for (Eigen::Index j = 0; j < batch; ++j) {
    const int label = labels[static_cast<std::size_t>(j)];
    if (label < 0 || label >= logits.rows()) {
      throw std::invalid_argument("softmax_cross_entropy: label " + std::to_string(label) +
                                  " outside [0, " + std::to_string(logits.rows()) + ")");
    }
    const Scalar top = logits.col(j).maxCoeff();
    const Scalar log_sum = std::log((logits.col(j).array() - top).exp().sum()) + top;
    loss += static_cast<double>(log_sum - logits(label, j));
  }
  if (d_logits != nullptr) {
    *d_logits = probabilities;
    for (Eigen::Index j = 0; j < batch; ++j) (*d_logits)(labels[j], j) -= Scalar(1);
    *d_logits /= static_cast<Scalar>(batch);
  }
  return static_cast<Scalar>(loss / static_cast<double>(batch));
}

template STRATA_EXPORT Matrix<float> softmax_columns<float>(const Matrix<float>&);
template STRATA_EXPORT Matrix<double> softmax_columns<double>(const Matrix<double>&);
template STRATA_EXPORT float softmax_cross_entropy<float>(const Matrix<float>&,
                                                          const std::vector<int>&, Matrix<float>*);
template STRATA_EXPORT double softmax_cross_entropy<double>(const Matrix<double>&,
                                                            const std::vector<int>&,
                                                            Matrix<double>*);

}  // namespace strata::nn
