#pragma once
/// @file
/// A trained GRU encoder's inference, two sentences stepped together. The input projection of every
/// vocabulary word (W_in e_v + b) is computed once into a table, so a token costs one table
/// column and the two recurrent products; those read a copy of the recurrent weight whose
/// columns are padded to whole 32-byte lanes (once, after the three gate blocks: 30 KB for
/// H = 50, inside a 32 KB L1 cache) and aligned, so no load splits a cache line.
/// It is a snapshot of the weights it was made from: make a new one whenever they change.

#include <memory>
#include <vector>

#include "strata/export.hpp"
#include "strata/nn/matrix.hpp"

namespace strata::nn {

template <class Scalar>
class STRATA_EXPORT GruInference {
 public:
  GruInference() = default;
  /// From the embedding table [E x V] and the GRU's input weight [3H x E], recurrent weight
  /// [3H x H] and bias [3H x 1] (row blocks r, u, c as in Gru). Throws std::invalid_argument
  /// naming the shapes when they disagree.
  GruInference(const Matrix<Scalar>& embedding, const Matrix<Scalar>& input_weight,
               const Matrix<Scalar>& hidden_weight, const Matrix<Scalar>& bias);

  bool empty() const { return hidden_ == 0; }
  int hidden() const { return hidden_; }
  int vocabulary() const { return vocabulary_; }

  /// [H x sentences]: column b is sentence b's final state (its ids cut to `max_length`, 0 = no
  /// cut; an empty sentence gives zeros), as GruEncoder::forward infers it without a cache, to
  /// float rounding. Throws std::out_of_range for an id outside the vocabulary. Thread-safe.
  Matrix<Scalar> encode(const std::vector<const std::vector<int>*>& sentences,
                        int max_length) const;

 private:
  struct AlignedDelete {
    void operator()(Scalar* data) const;
  };
  using Buffer = std::unique_ptr<Scalar[], AlignedDelete>;
  static Buffer allocate(std::size_t count);
  /// One step of one sentence: `state` [padded] becomes the state after the word whose table
  /// column is `projection`; `scratch` holds 4 * padded + rows values.
  void step(const Scalar* projection, Scalar* state, Scalar* scratch) const;
  /// The same step for two sentences at once (each its own projection, state and scratch),
  /// loading the recurrent weight once for both; each state as step() computes it.
  void step_pair(const Scalar* const projection[2], Scalar* const state[2],
                 Scalar* const scratch[2]) const;

  int hidden_ = 0;           // H
  int padded_ = 0;           // H rounded up to whole lanes: a gate block in the step's scratch
  int rows_ = 0;             // 3H rounded up to whole lanes: the row stride of the tables
  int gate_rows_ = 0;        // 2H rounded up: the rows of the r, u product
  int candidate_first_ = 0;  // 2H rounded down: the first row of the candidate's product
  int vocabulary_ = 0;       // V
  Buffer projection_;        // [rows x V]: per word W_in e + b (blocks r, u, c), zero padding
  Buffer recurrent_;         // [rows x H]: the recurrent weight in the same rows
};

extern template class GruInference<float>;
extern template class GruInference<double>;

}  // namespace strata::nn
