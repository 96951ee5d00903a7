#pragma once
/// @file
/// A minibatch of variable-length token sequences packed time-major by decreasing length, so
/// that at step t the active sequences are the first batch_sizes[t] columns: the GRU then runs
/// one GEMM per step over exactly the real tokens and never touches padding.

#include <vector>

#include "strata/export.hpp"

namespace strata::nn {

struct STRATA_EXPORT PackedSequences {
  /// Packs `sequences` (token ids); each is cut to `max_length` tokens (0 = no limit).
  static PackedSequences pack(const std::vector<const std::vector<int>*>& sequences,
                              int max_length = 0);

  int batch() const { return static_cast<int>(order.size()); }
  int steps() const { return static_cast<int>(batch_sizes.size()); }
  int columns() const { return static_cast<int>(ids.size()); }

  std::vector<int> order;         ///< batch column j holds input sequence order[j]
  std::vector<int> lengths;       ///< length of batch column j (non-increasing)
  std::vector<int> batch_sizes;   ///< active columns at step t (non-increasing)
  std::vector<int> step_offsets;  ///< first packed column of step t
  std::vector<int> ids;           ///< packed token ids: step t, column j at step_offsets[t] + j
};

}  // namespace strata::nn
