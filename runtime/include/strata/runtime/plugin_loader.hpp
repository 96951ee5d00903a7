#pragma once
/// @file
/// Finds, checks and loads plugin libraries; creates and configures plugin objects.

#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include "strata/export.hpp"
#include "strata/parameters.hpp"
#include "strata/plugin.hpp"

namespace strata {

/// A plugin library refused or an object that could not be made; the message names the file.
class STRATA_EXPORT PluginLoadError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// What a plugin library says about itself.
struct PluginInfo {
  PluginKind kind = PluginKind::kGrounder;
  std::string name;
  std::string version;
  std::string description;
  std::uint32_t abi_version = 0;
  std::filesystem::path path;
  ParameterSchema schema;
};

class STRATA_EXPORT PluginLoader {
 public:
  /// Search path: each entry of STRATA_PLUGIN_PATH (colon-separated), the build tree's plugin
  /// folder, then <prefix>/lib/strata/plugins next to the running program.
  static std::vector<std::filesystem::path> default_search_path();

  explicit PluginLoader(std::vector<std::filesystem::path> search_path = default_search_path());
  ~PluginLoader();
  PluginLoader(const PluginLoader&) = delete;
  PluginLoader& operator=(const PluginLoader&) = delete;

  const std::vector<std::filesystem::path>& search_path() const { return search_path_; }

  /// Every plugin on the search path (the first of a kind+name wins). Libraries that are
  /// refused are described in `problems` (if given) instead. The search runs once per loader;
  /// later calls return what it found (the libraries stay loaded while the loader lives).
  /// Every method may be called from several threads at once.
  std::vector<PluginInfo> discover(std::vector<std::string>* problems = nullptr);

  /// Opens one library and reads its descriptor. Throws PluginLoadError: not loadable, no
  /// entry symbol, ABI mismatch (checked before anything else is read).
  PluginInfo inspect(const std::filesystem::path& library);

  /// The plugin of this kind and name; throws PluginLoadError listing the search path and
  /// every plugin found when there is none.
  PluginInfo find(PluginKind kind, const std::string& name);

  /// Creates (but does not configure) an object. Throws PluginLoadError if the factory throws
  /// or returns an object of the wrong kind.
  PluginPtr<Plugin> create(const PluginInfo& info);

  /// find + validate parameters + create + configure + activate. Parameter and configure
  /// errors are rethrown as PluginLoadError naming the plugin and its file.
  PluginPtr<Plugin> instantiate(PluginKind kind, const std::string& name,
                                const std::map<std::string, ParameterValue>& parameters,
                                const PluginContext& context);

  template <class T>
  PluginPtr<T> instantiate_as(PluginKind kind, const std::string& name,
                              const std::map<std::string, ParameterValue>& parameters,
                              const PluginContext& context) {
    PluginPtr<Plugin> plugin = instantiate(kind, name, parameters, context);
    T* typed = dynamic_cast<T*>(plugin.get());
    if (typed == nullptr) {
      throw PluginLoadError("plugin '" + name + "' does not implement the " + to_string(kind) +
                            " interface");
    }
    PluginDeleter deleter = plugin.get_deleter();
    plugin.release();
    return PluginPtr<T>(typed, std::move(deleter));
  }

 private:
  struct Library;
  std::shared_ptr<Library> open(const std::filesystem::path& library);

  std::vector<std::filesystem::path> search_path_;
  std::mutex mutex_;  // guards open_libraries_
  std::map<std::filesystem::path, std::weak_ptr<Library>> open_libraries_;
  std::mutex discovery_mutex_;  // guards the four discovery members below (taken before mutex_)
  bool discovered_ = false;
  std::vector<PluginInfo> discovered_plugins_;
  std::vector<std::string> discovery_problems_;
  std::vector<std::shared_ptr<Library>> discovered_libraries_;  // keeps found plugins loaded
};

}  // namespace strata
