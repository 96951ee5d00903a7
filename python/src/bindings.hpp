#pragma once
// The pieces of the `strata` Python module, one file each: exceptions, World, eval, and the
// conversions they share.

#include <pybind11/pybind11.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "strata/world.hpp"

namespace strata::python {

/// strata.Error and its subclasses, one per typed C++ failure, with the same messages.
void bind_exceptions(pybind11::module_& module);
/// strata.World and strata.Hypothesis.
void bind_world(pybind11::module_& module);
/// strata.eval().
void bind_eval(pybind11::module_& module);

/// A JSON value as plain Python objects (dict, list, str, int, float, bool, None).
pybind11::object to_python(const nlohmann::json& json);

/// {"agent": {"x", "y", "facing"}, "blocks": [{"name", "x", "y"}], "text": "agent (6,6) S; ..."}
pybind11::dict state_to_python(const WorldMap& map, const WorldState& state);

/// The plugin folder beside this module: installed (<prefix>/lib/strata/plugins) or the build
/// tree's; empty when neither exists (STRATA_PLUGIN_PATH still applies).
std::filesystem::path module_plugin_dir();

}  // namespace strata::python
