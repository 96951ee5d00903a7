#pragma once
// The Single-RNN network (spec §3.4): embedding + dropout, GRU, ReLU h1, ReLU h2 + dropout,
// linear readout over all level-tagged classes.

#include <vector>

#include "strata/nn/dense.hpp"
#include "strata/nn/dropout.hpp"
#include "strata/nn/gru_encoder.hpp"

namespace strata::single_rnn {

struct SingleRnnSizes {
  int vocabulary = 2;
  int embedding = 30;
  int gru = 50;
  int hidden1 = 60;
  int hidden2 = 50;
  int classes = 1;
  double keep_probability = 0.5;
};

template <class Scalar>
class SingleRnnNetwork {
 public:
  explicit SingleRnnNetwork(const SingleRnnSizes& sizes);

  void initialize(double stddev, nn::Random* random);
  /// Forward and backward of one minibatch; accumulates gradients, returns the mean loss.
  Scalar train_step(const std::vector<const std::vector<int>*>& sentences,
                    const std::vector<int>& labels, int max_length, nn::Random* random);
  /// Class probabilities [classes x sentences], no dropout; thread-safe.
  nn::Matrix<Scalar> predict(const std::vector<const std::vector<int>*>& sentences,
                             int max_length) const;

  nn::ParameterList<Scalar> parameters();
  const SingleRnnSizes& sizes() const { return sizes_; }

 private:
  SingleRnnSizes sizes_;
  nn::GruEncoder<Scalar> encoder_;
  nn::Dense<Scalar> hidden1_;
  nn::Dense<Scalar> hidden2_;
  nn::Dropout<Scalar> hidden2_dropout_;
  nn::Dense<Scalar> output_;
};

extern template class SingleRnnNetwork<float>;
extern template class SingleRnnNetwork<double>;

}  // namespace strata::single_rnn
