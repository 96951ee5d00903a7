#pragma once
/// @file
/// GRU encoder with TensorFlow's GRUCell convention, run over packed sequences:
///   [r; u] = sigmoid(W_g x + U_g h + b_g)      (gate bias starts at 1)
///   c      = tanh(W_c x + U_c (r * h) + b_c)   (candidate bias starts at 0)
///   h'     = u * h + (1 - u) * c
/// The initial state is zero; the result is each sequence's state after its last real token.

#include <string>

#include "strata/export.hpp"
#include "strata/nn/packed_sequences.hpp"
#include "strata/nn/parameter.hpp"
#include "strata/nn/random.hpp"

namespace strata::nn {

template <class Scalar>
class STRATA_EXPORT Gru {
 public:
  struct Cache {
    const PackedSequences* packing = nullptr;
    Matrix<Scalar> inputs;        ///< [inputs x columns]
    Matrix<Scalar> activations;   ///< [3H x columns]: r, u, c after their nonlinearity
    Matrix<Scalar> previous;      ///< [H x columns]: state before each step
    Matrix<Scalar> reset_hidden;  ///< [H x columns]: r * previous
  };

  Gru() = default;
  Gru(const std::string& name, int inputs, int hidden);

  /// Glorot-uniform matrices, gate bias 1, candidate bias 0.
  void initialize(Random* random);

  /// `packed_inputs` is [inputs x packing.columns()]; returns [hidden x packing.batch()] in
  /// packed column order (see PackedSequences::order). A zero-length sequence gives zeros.
  Matrix<Scalar> forward(const Matrix<Scalar>& packed_inputs, const PackedSequences& packing,
                         Cache* cache) const;
  /// `d_final` is d loss / d final state; returns d loss / d packed inputs.
  Matrix<Scalar> backward(const Matrix<Scalar>& d_final, const Cache& cache);

  ParameterList<Scalar> parameters() { return {&input_weight_, &hidden_weight_, &bias_}; }
  int inputs() const { return static_cast<int>(input_weight_.value.cols()); }
  int hidden() const { return static_cast<int>(hidden_weight_.value.cols()); }
  const Matrix<Scalar>& input_weight() const { return input_weight_.value; }
  const Matrix<Scalar>& hidden_weight() const { return hidden_weight_.value; }
  const Matrix<Scalar>& bias() const { return bias_.value; }

 private:
  Parameter<Scalar> input_weight_;   // [3H x inputs], row blocks r, u, c
  Parameter<Scalar> hidden_weight_;  // [3H x H]
  Parameter<Scalar> bias_;           // [3H x 1]
};

extern template class Gru<float>;
extern template class Gru<double>;

}  // namespace strata::nn
