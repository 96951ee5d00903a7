#pragma once
// Shared by `strata train`, `strata eval` and `strata bench grounding`: finding the corpus,
// loading grounders by name with --params, and the paper's per-protocol settings.

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "strata/evaluation/corpus.hpp"
#include "strata/evaluation/evaluation.hpp"
#include "strata/parameters.hpp"
#include "strata/runtime/grounder_factory.hpp"
#include "strata/runtime/plugin_loader.hpp"

namespace strata::cli {

/// The grounders `--grounder all` means: the paper's four in its Fig. 5 order, then lifted.
inline const std::vector<std::string> kPaperGrounders = {"ibm2", "multi_nn", "multi_rnn",
                                                         "single_rnn", "lifted"};

/// The corpus folder: --corpus, else $STRATA_CORPUS, else the paper's corpus beside the tree,
/// else the project's own corpus/ (cwd or the source tree). Throws UsageError if none exists.
std::filesystem::path resolve_corpus_dir(const std::string& flag_value);

/// "key=value,key=value" parsed against the plugin's schema. Throws UsageError naming the key.
std::map<std::string, ParameterValue> parse_parameter_list(const PluginInfo& info,
                                                           const std::string& list);

/// `name` or, for "all", every paper grounder that is installed (UsageError if none).
std::vector<std::string> resolve_grounder_names(PluginLoader* loader, const std::string& name);

/// "key=value, ..." for printing.
std::string describe_parameters(const std::map<std::string, ParameterValue>& parameters);

}  // namespace strata::cli
