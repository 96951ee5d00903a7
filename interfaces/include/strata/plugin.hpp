#pragma once
/// @file
/// The plugin base class, its lifecycle, the C entry point and the one macro a plugin author uses.
///
/// A plugin is a MODULE library exporting exactly one C symbol, `strata_plugin_entry`, which
/// returns a PluginDescriptor. The descriptor's first member is the SDK ABI version, and that
/// layout rule never changes, so the runtime can read it from any plugin and refuse a mismatch
/// before it touches anything else.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <type_traits>

#include "strata/export.hpp"
#include "strata/parameters.hpp"
#include "strata/world.hpp"

namespace strata {

/// Bumped whenever an interface, value type or the descriptor changes layout.
inline constexpr std::uint32_t kAbiVersion = 5;

enum class PluginKind : std::int32_t { kGrounder = 0, kPlanner = 1, kBody = 2, kBridge = 3 };

STRATA_EXPORT std::string to_string(PluginKind kind);

class Plugin;
class Planner;

/// Destroys a plugin object inside its own library and keeps the library loaded until then.
struct PluginDeleter {
  void (*destroy)(Plugin*) = nullptr;
  std::shared_ptr<void> library;  ///< the loaded library; released after destroy
  void operator()(Plugin* plugin) const {
    if (plugin != nullptr && destroy != nullptr) destroy(plugin);
  }
};

template <class T>
using PluginPtr = std::unique_ptr<T, PluginDeleter>;

/// What the runtime hands a plugin when it configures it.
struct PluginContext {
  std::string instance_id;           ///< the ID in the world config, e.g. "amdp"
  std::filesystem::path config_dir;  ///< relative paths in parameters resolve against this
  const WorldMap* map = nullptr;     ///< the world, when the plugin is used inside one
  /// Creates another planner by plugin name (e.g. AMDP's subtask solver), configured with
  /// `params` (validated against that plugin's schema). Throws on an unknown name.
  std::function<PluginPtr<Planner>(const std::string& plugin_name,
                                   const std::map<std::string, ParameterValue>& params)>
      make_planner;
};

/// Lifecycle: configure -> activate -> (work) -> deactivate -> cleanup, as in Nav2.
class STRATA_EXPORT Plugin {
 public:
  virtual ~Plugin();
  /// Reads validated parameters and allocates resources. May throw std::exception with a
  /// message that says what was wrong.
  virtual void configure(const PluginContext& context, const ParameterValues& parameters) = 0;
  virtual void activate();
  virtual void deactivate();
  virtual void cleanup();
};

/// What `strata_plugin_entry` returns. C layout; `abi_version` must stay first.
struct PluginDescriptor {
  std::uint32_t abi_version;
  PluginKind kind;
  const char* name;
  const char* version;
  const char* description;
  ParameterSchema (*schema)();
  Plugin* (*create)();
  void (*destroy)(Plugin*);
};

using PluginEntryFunction = const PluginDescriptor* (*)();
inline constexpr const char* kPluginEntrySymbol = "strata_plugin_entry";

}  // namespace strata

/// Exports a plugin class. `ClassName` needs a default constructor and a static
/// `strata::ParameterSchema parameter_schema()`. `Kind` is one of kGrounder, kPlanner, kBody,
/// kBridge. Use once per plugin library, at namespace scope.
#define STRATA_PLUGIN(ClassName, Kind, Name, Version, Description)                         \
  extern "C" __attribute__((visibility("default"))) const ::strata::PluginDescriptor*      \
  strata_plugin_entry() {                                                                  \
    static_assert(std::is_base_of_v<::strata::Plugin, ClassName>, "not a strata::Plugin"); \
    static const ::strata::PluginDescriptor descriptor{                                    \
        ::strata::kAbiVersion,                                                             \
        ::strata::PluginKind::Kind,                                                        \
        Name,                                                                              \
        Version,                                                                           \
        Description,                                                                       \
        []() -> ::strata::ParameterSchema { return ClassName::parameter_schema(); },       \
        []() -> ::strata::Plugin* { return new ClassName(); },                             \
        [](::strata::Plugin* plugin) { delete plugin; }};                                  \
    return &descriptor;                                                                    \
  }
