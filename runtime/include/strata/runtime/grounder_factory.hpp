#pragma once
/// @file
/// Grounders by plugin name for evaluations: the paper's per-protocol settings and a
/// thread-safe factory. Shared by `strata train`, `strata eval`, `strata bench grounding` and
/// the Python module's `strata.eval`.

#include <map>
#include <string>

#include "strata/evaluation/evaluation.hpp"
#include "strata/export.hpp"
#include "strata/parameters.hpp"
#include "strata/runtime/plugin_loader.hpp"

namespace strata {

/// The parameters the paper's protocol implies for this plugin, if it declares them:
/// whitespace tokens; ibm2: additive scorer (Fig. 5) or sampled scorer without level tag (Fig. 4).
STRATA_EXPORT std::map<std::string, ParameterValue> protocol_parameters(
    const PluginInfo& info, const std::string& protocol);

/// A thread-safe factory of configured grounders (the loader must outlive it).
STRATA_EXPORT GrounderFactory
make_grounder_factory(PluginLoader* loader, const std::string& name,
                      const std::map<std::string, ParameterValue>& parameters);

}  // namespace strata
