#pragma once
/// @file
/// World config files (YAML): the map, the plugin instances by ID, and the defaults.

#include <filesystem>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>

#include "strata/export.hpp"
#include "strata/parameters.hpp"
#include "strata/plugin.hpp"
#include "strata/world.hpp"

namespace strata {

class PluginLoader;

/// A config problem, with "file:line: key: what was wrong (expected ...)" in what().
class STRATA_EXPORT ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One named plugin instance, like a Nav2 plugin ID: `amdp: {plugin: amdp, heuristic: manhattan}`.
struct PluginInstanceConfig {
  std::string id;
  PluginKind kind = PluginKind::kPlanner;
  std::string plugin;                                ///< plugin name as the library declares it
  std::map<std::string, ParameterValue> parameters;  ///< validated against the plugin's schema
  int line = 0;  ///< where the instance is defined, for messages
  /// True when the plugin was found and the parameters were checked against its schema; false
  /// when no loader was given or the plugin is not on the search path (see require_validated).
  bool validated = false;
  /// The parameters as written (YAML scalar text) and their lines, for late validation.
  std::map<std::string, std::string> parameter_text;
  std::map<std::string, int> parameter_lines;
  /// Grounders only (runtime keys, not passed to the plugin): `model` = the model file
  /// (relative to the world file), `train_corpus` = corpus folder to train it from when the
  /// file is missing (empty = the paper's corpus if found, else the project's own corpus/).
  std::filesystem::path model_file;
  std::filesystem::path train_corpus;
};

struct WorldConfig {
  std::filesystem::path file;
  WorldMap map;
  std::map<std::string, PluginInstanceConfig> planners;
  std::map<std::string, PluginInstanceConfig> grounders;
  std::map<std::string, PluginInstanceConfig> bodies;
  std::map<std::string, PluginInstanceConfig> bridges;
  std::string default_planner;   ///< an ID in `planners`
  std::string default_grounder;  ///< an ID in `grounders`, or empty
  std::string default_body;      ///< an ID in `bodies`
  std::string default_bridge;    ///< an ID in `bridges`, or empty
  double min_confidence = 0.0;   ///< grounding floor: below it a command is rejected
  int max_steps = 255;           ///< primitive step limit of one run
  int max_replans = 20;

  /// The instance of an ID; throws ConfigError listing the IDs of that kind.
  STRATA_EXPORT const PluginInstanceConfig& instance(PluginKind kind, const std::string& id) const;
};

/// Reads and validates a world file. With a loader, every instance's parameters are checked
/// against its plugin's schema (unknown plugin, unknown key, bad value -> ConfigError with
/// file:line). Without one, only the structure is checked.
STRATA_EXPORT WorldConfig load_world_config(const std::filesystem::path& file,
                                            PluginLoader* loader);

/// Same, from text (for tests and fuzzing); `name` is used in messages.
STRATA_EXPORT WorldConfig parse_world_config(const std::string& yaml_text, const std::string& name,
                                             PluginLoader* loader);

/// Checks an instance before it is instantiated: when it was not validated at load time, looks
/// its plugin up and validates its parameters now. Throws ConfigError
/// "file:line: planners.amdp: plugin 'amdp' not found: <loader message>" or a parameter error.
/// Returns the parameters typed per the plugin's schema (as given, defaults not filled in).
STRATA_EXPORT std::map<std::string, ParameterValue> require_validated(
    const WorldConfig& config, const PluginInstanceConfig& instance, PluginLoader& loader);

}  // namespace strata
