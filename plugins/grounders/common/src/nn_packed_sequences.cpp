// Packing variable-length sequences time-major by decreasing length.
#include <algorithm>
#include <numeric>

#include "strata/nn/packed_sequences.hpp"

namespace strata::nn {

PackedSequences PackedSequences::pack(const std::vector<const std::vector<int>*>& sequences,
                                      int max_length) {
  PackedSequences packed;
  const int batch = static_cast<int>(sequences.size());
  std::vector<int> lengths(static_cast<std::size_t>(batch));
  for (int b = 0; b < batch; ++b) {
    const int length = static_cast<int>(sequences[b]->size());
    lengths[b] = max_length > 0 ? std::min(length, max_length) : length;
  }
  packed.order.resize(static_cast<std::size_t>(batch));
  std::iota(packed.order.begin(), packed.order.end(), 0);
  // Stable, so equal lengths keep their batch order and packing is deterministic.
  std::stable_sort(packed.order.begin(), packed.order.end(),
                   [&](int a, int b) { return lengths[a] > lengths[b]; });
  for (const int b : packed.order) packed.lengths.push_back(lengths[b]);
  const int steps = batch == 0 ? 0 : packed.lengths.front();
  int offset = 0;
  for (int t = 0; t < steps; ++t) {
    int active = 0;
    while (active < batch && packed.lengths[active] > t) ++active;
    packed.batch_sizes.push_back(active);
    packed.step_offsets.push_back(offset);
    for (int j = 0; j < active; ++j) packed.ids.push_back((*sequences[packed.order[j]])[t]);
    offset += active;
  }
  return packed;
}

}  // namespace strata::nn
