#pragma once
// The paper's planning-time study (RSS 2017 §VI-B): the commands Single-RNN grounds correctly
// under cross-validation, planned with AMDP, AMDP without heuristic (NH) and flat BRTDP (BASE)
// on the paper's map and the doubled map.

#include <cstddef>
#include <string>

#include "strata/evaluation/corpus.hpp"

namespace strata::cli {

/// Prints (or --json) per-world timings, ratios and Wilcoxon tests; draws a box plot to `png`
/// when non-empty. `limit` = about how many commands to plan (0 = all). Returns the exit code.
int run_planning_time_study(const Corpus& corpus, const CvOrder& order, std::size_t limit,
                            const std::string& png, bool json_output, bool quiet);

}  // namespace strata::cli
