#pragma once
// PNG charts of evaluation results (OpenCV): grouped bars for the paper protocol, 3x3 matrices
// for the cross-level protocol; the paper's numbers drawn as markers / second lines.

#include <filesystem>
#include <vector>

#include "strata/evaluation/evaluation.hpp"

namespace strata {

/// Writes the chart; throws std::runtime_error if the file cannot be written or OpenCV is absent.
STRATA_EXPORT void write_evaluation_chart(const std::vector<EvaluationResult>& results,
                                          const std::filesystem::path& file);

}  // namespace strata
