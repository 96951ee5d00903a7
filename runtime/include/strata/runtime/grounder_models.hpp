#pragma once
/// @file
/// A grounder's model: read from its file, or trained from a corpus and cached in that file.
/// Kept out of Session so that running a command and providing a model are separate concerns.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <ostream>
#include <string>

#include "strata/export.hpp"
#include "strata/grounder.hpp"
#include "strata/parameters.hpp"

namespace strata {

struct GrounderModelRequest {
  std::string instance_id;             ///< the world's grounder ID, for messages
  std::string plugin;                  ///< the plugin name, for messages
  std::filesystem::path model_file;    ///< already resolved (see load_world_config); may be empty
  std::filesystem::path train_corpus;  ///< the world's corpus for training; may be empty
  std::filesystem::path corpus_override;  ///< --corpus; wins over train_corpus when set
  bool train_missing_model = true;
  /// The instance's parameters (validated, defaults filled in). When set, a model the runtime
  /// trains is cached with a record of them (`<model_file>.params`), and a cached model whose
  /// record differs is trained again (kept aside as `<model_file>.previous`) or, where training
  /// is not allowed, refused naming the parameters that differ.
  std::optional<std::map<std::string, ParameterValue>> parameters;
  std::function<void(std::int64_t, std::int64_t)> training_progress;
};

/// Loads `request.model_file` into `grounder`; when it does not exist, trains the grounder on
/// the first corpus found (override, the world's, the paper's, the project's) and caches the
/// model there. A cache that cannot be written (read-only or full folder) is a warning on `log`:
/// the freshly trained model is kept in memory and the run goes on. Throws std::runtime_error
/// when there is no model and none may or can be trained.
STRATA_EXPORT void load_or_train_grounder_model(Grounder& grounder,
                                                const GrounderModelRequest& request,
                                                std::ostream& log);

/// The project's own corpus (source tree, or installed beside the program); empty if absent.
STRATA_EXPORT std::filesystem::path project_corpus_dir();

}  // namespace strata
