#pragma once
/// @file
/// The JSON forms of a run's report (`strata run --json`) and of a grounder evaluation
/// (`strata eval --json`): defined once, for the CLI and the Python module alike.

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "strata/evaluation/evaluation.hpp"
#include "strata/export.hpp"
#include "strata/parameters.hpp"
#include "strata/runtime/session.hpp"

namespace strata {

/// One run: `input` (the goal or command text), the reading, every goal with its failure,
/// actions, plan trace, timings, the body's telemetry and the final pose and state.
STRATA_EXPORT nlohmann::json run_report_json(const RunReport& report, const std::string& input,
                                             double wall_s);

/// The reading of a command: chosen goal, probability, acceptance and the alternatives.
STRATA_EXPORT nlohmann::json grounding_report_json(const GroundingReport& grounding);

/// One grounder's evaluation; accuracies in percent, with the paper's figures when it has them.
STRATA_EXPORT nlohmann::json evaluation_json(
    const EvaluationResult& result, const std::map<std::string, ParameterValue>& parameters,
    const std::filesystem::path& corpus_dir, const std::string& folds_from);

}  // namespace strata
