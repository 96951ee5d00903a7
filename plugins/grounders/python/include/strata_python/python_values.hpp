#pragma once
// Conversions between the SDK's grounding values and plain Python objects (dicts, lists, str),
// and the check of what a user's ground() returns. All need the GIL.

#include <pybind11/pybind11.h>

#include <string>

#include "strata/grounder.hpp"

namespace strata::python_grounder {

/// {"name", "width", "height", "rooms": [{"name", "colour", "also_called", "bounds": {...}}],
///  "doors": [...], "blocks": [...], "agent": {...}, "state": {"agent": {...}, "blocks": [...]}}
pybind11::dict world_to_python(const GroundingWorld& world);

/// [{"text", "level": "L2", "label"}, ...] in the data's order.
pybind11::list examples_to_python(const TrainingData& data);

/// {"seed", "threads", "labels": [("L2", label), ...], "world": world_to_python(...)}
pybind11::dict train_options_to_python(const TrainingData& data, const TrainOptions& options);

/// Reads ground()'s return value: a list of hypotheses (dicts {"level", "label", "probability",
/// "then"?}, tuples (level, label, probability) or objects with those attributes), or a dict
/// {"refusal": why}. Refuses (std::runtime_error naming `who`, the item and the value) wrong
/// types, probabilities outside [0, 1] and labels that are not goals of the world at their
/// level. Returns at most `k` hypotheses, most probable first.
GroundingResult grounding_from_python(const pybind11::handle& returned, const GroundingWorld& world,
                                      int k, const std::string& who);

}  // namespace strata::python_grounder
