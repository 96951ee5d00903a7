// GRU over packed sequences: all input projections in one product, then one small recurrent
// product pair per time step over the still-active columns (the few-column kernels once few
// are active: a sentence, its clauses, a minibatch's longest sequences); backward mirrors it and
// accumulates the recurrent weight gradient in one GEMM at the end.
#include "strata/nn/gru.hpp"
#include "strata/nn/initializers.hpp"
#include "strata/nn/small_product.hpp"

namespace strata::nn {

template <class Scalar>
Gru<Scalar>::Gru(const std::string& name, int inputs, int hidden)
    : input_weight_(name + ".input_weight", 3 * hidden, inputs),
      hidden_weight_(name + ".hidden_weight", 3 * hidden, hidden),
      bias_(name + ".bias", 3 * hidden, 1) {}

template <class Scalar>
void Gru<Scalar>::initialize(Random* random) {
  const int h = hidden();
  // TF keeps [x, h] -> gates and [x, r*h] -> candidate as two matrices; fan-ins follow that.
  Matrix<Scalar> gates(inputs() + h, 2 * h);
  Matrix<Scalar> candidate(inputs() + h, h);
  fill_glorot_uniform(&gates, inputs() + h, 2 * h, random);
  fill_glorot_uniform(&candidate, inputs() + h, h, random);
  input_weight_.value.topRows(2 * h) = gates.topRows(inputs()).transpose();
  hidden_weight_.value.topRows(2 * h) = gates.bottomRows(h).transpose();
  input_weight_.value.bottomRows(h) = candidate.topRows(inputs()).transpose();
  hidden_weight_.value.bottomRows(h) = candidate.bottomRows(h).transpose();
  bias_.value.topRows(2 * h).setConstant(Scalar(1));
  bias_.value.bottomRows(h).setZero();
}

template <class Scalar>
Matrix<Scalar> Gru<Scalar>::forward(const Matrix<Scalar>& packed_inputs,
                                    const PackedSequences& packing, Cache* cache) const {
  const Eigen::Index h = hidden();
  const Eigen::Index columns = packing.columns();
  Matrix<Scalar> projected(3 * h, columns);
  multiply<Scalar>(input_weight_.value, packed_inputs, projected);
  projected.colwise() += bias_.value.col(0);

  Matrix<Scalar> state = Matrix<Scalar>::Zero(h, packing.batch());
  if (cache != nullptr) {
    cache->packing = &packing;
    cache->inputs = packed_inputs;
    cache->activations.resize(3 * h, columns);
    cache->previous.resize(h, columns);
    cache->reset_hidden.resize(h, columns);
  }
  const auto gate_weight = hidden_weight_.value.topRows(2 * h);
  const auto candidate_weight = hidden_weight_.value.bottomRows(h);
  // Step buffers sized once for the widest step; each step uses their leading columns.
  const Eigen::Index widest = packing.batch();
  Matrix<Scalar> gates_buffer(2 * h, widest);
  Matrix<Scalar> reset_hidden_buffer(h, widest);
  Matrix<Scalar> candidate_buffer(h, widest);
  for (int t = 0; t < packing.steps(); ++t) {
    const Eigen::Index n = packing.batch_sizes[t];
    const Eigen::Index offset = packing.step_offsets[t];
    auto active = state.leftCols(n);
    auto gates = gates_buffer.leftCols(n);
    auto reset_hidden = reset_hidden_buffer.leftCols(n);
    auto candidate = candidate_buffer.leftCols(n);
    multiply<Scalar>(gate_weight, active, gates);
    gates = (gates + projected.block(0, offset, 2 * h, n)).array().logistic().matrix();
    reset_hidden = gates.topRows(h).cwiseProduct(active);
    multiply<Scalar>(candidate_weight, reset_hidden, candidate);
    candidate = (candidate + projected.block(2 * h, offset, h, n)).array().tanh().matrix();
    if (cache != nullptr) {
      cache->previous.middleCols(offset, n) = active;
      cache->reset_hidden.middleCols(offset, n) = reset_hidden;
      cache->activations.block(0, offset, 2 * h, n) = gates;
      cache->activations.block(2 * h, offset, h, n) = candidate;
    }
    const auto update = gates.bottomRows(h).array();
    active = (update * active.array() + (Scalar(1) - update) * candidate.array()).matrix();
  }
  return state;
}

template <class Scalar>
Matrix<Scalar> Gru<Scalar>::backward(const Matrix<Scalar>& d_final, const Cache& cache) {
  const PackedSequences& packing = *cache.packing;
  const Eigen::Index h = hidden();
  const Eigen::Index columns = packing.columns();
  Matrix<Scalar> d_projected(3 * h, columns);
  Matrix<Scalar> d_state = d_final;
  // The step weights transposed once per call, so every step's products are plain W x (the
  // few-column kernels' fast form; the dot-product form of W^T x is three times slower).
  const Matrix<Scalar> gate_weight_transposed = hidden_weight_.value.topRows(2 * h).transpose();
  const Matrix<Scalar> candidate_weight_transposed = hidden_weight_.value.bottomRows(h).transpose();
  const Eigen::Index widest = packing.batch();
  Matrix<Scalar> d_reset_hidden_buffer(h, widest);
  Matrix<Scalar> d_previous_buffer(h, widest);
  Matrix<Scalar> d_through_gates_buffer(h, widest);
  for (int t = packing.steps() - 1; t >= 0; --t) {
    const Eigen::Index n = packing.batch_sizes[t];
    const Eigen::Index offset = packing.step_offsets[t];
    const auto reset = cache.activations.block(0, offset, h, n).array();
    const auto update = cache.activations.block(h, offset, h, n).array();
    const auto candidate = cache.activations.block(2 * h, offset, h, n).array();
    const auto previous = cache.previous.middleCols(offset, n).array();
    auto d_next = d_state.leftCols(n);
    auto d_reset_hidden = d_reset_hidden_buffer.leftCols(n);
    auto d_previous = d_previous_buffer.leftCols(n);
    auto d_through_gates = d_through_gates_buffer.leftCols(n);

    auto d_reset_pre = d_projected.block(0, offset, h, n);
    auto d_update_pre = d_projected.block(h, offset, h, n);
    auto d_candidate_pre = d_projected.block(2 * h, offset, h, n);
    d_update_pre =
        (d_next.array() * (previous - candidate) * update * (Scalar(1) - update)).matrix();
    d_candidate_pre =
        (d_next.array() * (Scalar(1) - update) * (Scalar(1) - candidate * candidate)).matrix();
    multiply<Scalar>(candidate_weight_transposed, d_candidate_pre, d_reset_hidden);
    d_reset_pre = (d_reset_hidden.array() * previous * reset * (Scalar(1) - reset)).matrix();
    // d previous = direct path through u*h + through r*h + through the gate GEMM.
    d_previous = (d_next.array() * update + d_reset_hidden.array() * reset).matrix();
    multiply<Scalar>(gate_weight_transposed, d_projected.block(0, offset, 2 * h, n),
                     d_through_gates);
    d_previous += d_through_gates;
    d_next = d_previous;
  }
  hidden_weight_.gradient.topRows(2 * h).noalias() +=
      d_projected.topRows(2 * h) * cache.previous.transpose();
  hidden_weight_.gradient.bottomRows(h).noalias() +=
      d_projected.bottomRows(h) * cache.reset_hidden.transpose();
  input_weight_.gradient.noalias() += d_projected * cache.inputs.transpose();
  bias_.gradient.col(0) += d_projected.rowwise().sum();
  Matrix<Scalar> d_inputs(inputs(), columns);
  d_inputs.noalias() = input_weight_.value.transpose() * d_projected;
  return d_inputs;
}

template class Gru<float>;
template class Gru<double>;

}  // namespace strata::nn
