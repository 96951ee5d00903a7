#pragma once
/// @file
/// Network parameters to and from a model-file payload (float32, with names and shapes checked
/// on reading so a model of another shape or layout is refused with a clear message).

#include <cstdint>
#include <vector>

#include "strata/export.hpp"
#include "strata/model_file.hpp"
#include "strata/nn/parameter.hpp"

namespace strata::nn {

STRATA_EXPORT void write_parameters(BinaryWriter* writer, const ParameterList<float>& parameters);

/// A weight matrix between two layers, named by the model-file size fields that shape it.
struct LayerPair {
  const char* rows_field;
  std::uint64_t rows;
  const char* cols_field;
  std::uint64_t cols;
};

/// Checks layer sizes read from a model file against the bytes left in `reader` before any
/// network is built: each of `members` networks stores every pair's rows x cols float32 weights,
/// so sizes whose weights would not fit are corrupt. Throws ModelFileError naming the two fields,
/// their values, the bytes they need and the bytes the file holds.
STRATA_EXPORT void check_layer_sizes_fit(const BinaryReader& reader, std::uint64_t members,
                                         const std::vector<LayerPair>& pairs);

/// Throws ModelFileError naming the parameter whose name or shape differs.
STRATA_EXPORT void read_parameters(BinaryReader* reader, const ParameterList<float>& parameters);

}  // namespace strata::nn
