#pragma once
/// @file
/// Network parameters to and from a model-file payload (float32, with names and shapes checked
/// on reading so a model of another shape or layout is refused with a clear message).

#include "strata/export.hpp"
#include "strata/model_file.hpp"
#include "strata/nn/parameter.hpp"

namespace strata::nn {

STRATA_EXPORT void write_parameters(BinaryWriter* writer, const ParameterList<float>& parameters);

/// Throws ModelFileError naming the parameter whose name or shape differs.
STRATA_EXPORT void read_parameters(BinaryReader* reader, const ParameterList<float>& parameters);

}  // namespace strata::nn
