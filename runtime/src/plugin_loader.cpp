// dlopen-based plugin loading with the ABI check first and errors that name the file.
#include "strata/runtime/plugin_loader.hpp"

#include <dlfcn.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <sstream>

#include "strata/executable_dir.hpp"

namespace strata {

namespace fs = std::filesystem;

struct PluginLoader::Library {
  fs::path path;
  void* handle = nullptr;
  const PluginDescriptor* descriptor = nullptr;
  ~Library() {
    if (handle != nullptr) ::dlclose(handle);
  }
};

namespace {

bool is_plugin_file(const fs::path& path) {
  const std::string name = path.filename().string();
  return name.rfind("strata_plugin_", 0) == 0 && path.extension() == ".so";
}

}  // namespace

#ifndef STRATA_BUILD_PLUGIN_DIR_DEFINE
#define STRATA_BUILD_PLUGIN_DIR_DEFINE ""
#endif
#ifndef STRATA_BUILD_ROOT_DEFINE
#define STRATA_BUILD_ROOT_DEFINE ""
#endif

std::vector<fs::path> PluginLoader::default_search_path() {
  std::vector<fs::path> path;
  if (const char* env = std::getenv("STRATA_PLUGIN_PATH")) {
    std::stringstream entries(env);
    std::string entry;
    while (std::getline(entries, entry, ':')) {
      if (!entry.empty()) path.emplace_back(entry);
    }
  }
  const fs::path exe_dir = executable_dir();
  // The build tree's plugins serve programs that run from the build tree, not installed copies.
  const std::string build_root = STRATA_BUILD_ROOT_DEFINE;
  const fs::path build_dir = STRATA_BUILD_PLUGIN_DIR_DEFINE;
  if (!build_dir.empty() && !build_root.empty() && exe_dir.string().rfind(build_root, 0) == 0) {
    path.push_back(build_dir);
  }
  if (!exe_dir.empty()) path.push_back((exe_dir / ".." / "lib" / "strata" / "plugins").lexically_normal());
  std::vector<fs::path> unique;
  for (const fs::path& entry : path) {
    if (std::find(unique.begin(), unique.end(), entry) == unique.end()) unique.push_back(entry);
  }
  return unique;
}

PluginLoader::PluginLoader(std::vector<fs::path> search_path) : search_path_(std::move(search_path)) {}
PluginLoader::~PluginLoader() = default;

std::shared_ptr<PluginLoader::Library> PluginLoader::open(const fs::path& library_path) {
  std::error_code error;
  fs::path canonical = fs::weakly_canonical(library_path, error);
  if (error) canonical = library_path;
  const std::lock_guard<std::mutex> lock(mutex_);
  if (auto it = open_libraries_.find(canonical); it != open_libraries_.end()) {
    if (std::shared_ptr<Library> open = it->second.lock()) return open;
  }
  if (!fs::exists(canonical)) throw PluginLoadError("plugin library " + canonical.string() + " does not exist");
  void* handle = ::dlopen(canonical.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const char* reason = ::dlerror();
    throw PluginLoadError("cannot load plugin library " + canonical.string() + ": " +
                          (reason != nullptr ? reason : "unknown dlopen error"));
  }
  auto library = std::make_shared<Library>();
  library->path = canonical;
  library->handle = handle;
  ::dlerror();
  void* symbol = ::dlsym(handle, kPluginEntrySymbol);
  if (symbol == nullptr) {
    throw PluginLoadError("plugin library " + canonical.string() + " has no entry symbol '" +
                          kPluginEntrySymbol + "' (was it built with STRATA_PLUGIN(...)?)");
  }
  const auto entry = reinterpret_cast<PluginEntryFunction>(symbol);
  const PluginDescriptor* descriptor = entry();
  if (descriptor == nullptr) {
    throw PluginLoadError("plugin library " + canonical.string() + " returned no descriptor");
  }
  // Only the first member may be read before the ABI check: its position is the one fixed rule.
  const std::uint32_t abi = *reinterpret_cast<const std::uint32_t*>(descriptor);
  if (abi != kAbiVersion) {
    throw PluginLoadError("plugin library " + canonical.string() + " was built for Strata SDK ABI " +
                          std::to_string(abi) + ", this runtime has ABI " + std::to_string(kAbiVersion) +
                          "; rebuild the plugin against this SDK");
  }
  if (descriptor->name == nullptr || descriptor->create == nullptr || descriptor->destroy == nullptr ||
      descriptor->schema == nullptr) {
    throw PluginLoadError("plugin library " + canonical.string() + " has an incomplete descriptor");
  }
  library->descriptor = descriptor;
  open_libraries_[canonical] = library;
  return library;
}

PluginInfo PluginLoader::inspect(const fs::path& library_path) {
  const std::shared_ptr<Library> library = open(library_path);
  const PluginDescriptor& descriptor = *library->descriptor;
  PluginInfo info;
  info.kind = descriptor.kind;
  info.name = descriptor.name;
  info.version = descriptor.version != nullptr ? descriptor.version : "";
  info.description = descriptor.description != nullptr ? descriptor.description : "";
  info.abi_version = descriptor.abi_version;
  info.path = library->path;
  try {
    info.schema = descriptor.schema();
  } catch (const std::exception& error) {
    throw PluginLoadError("plugin library " + library->path.string() +
                          ": its parameter schema threw: " + error.what());
  }
  return info;
}

std::vector<PluginInfo> PluginLoader::discover(std::vector<std::string>* problems) {
  // Opening every library is the expensive part of start-up: do it once per loader. Grounder
  // factories call this from evaluation threads, so the search and its results are guarded.
  const std::lock_guard<std::mutex> lock(discovery_mutex_);
  if (!discovered_) {
    for (const fs::path& directory : search_path_) {
      std::error_code error;
      if (!fs::is_directory(directory, error)) continue;
      std::vector<fs::path> files;
      for (const fs::directory_entry& entry : fs::directory_iterator(directory, error)) {
        if (entry.is_regular_file() && is_plugin_file(entry.path())) files.push_back(entry.path());
      }
      std::sort(files.begin(), files.end());
      for (const fs::path& file : files) {
        try {
          discovered_libraries_.push_back(open(file));  // opened once; inspect reuses it
          PluginInfo info = inspect(file);
          const bool duplicate =
              std::any_of(discovered_plugins_.begin(), discovered_plugins_.end(), [&](const PluginInfo& other) {
                return other.kind == info.kind && other.name == info.name;
              });
          if (!duplicate) discovered_plugins_.push_back(std::move(info));
        } catch (const PluginLoadError& load_error) {
          discovery_problems_.push_back(load_error.what());
        }
      }
    }
    discovered_ = true;
  }
  if (problems != nullptr) problems->insert(problems->end(), discovery_problems_.begin(), discovery_problems_.end());
  return discovered_plugins_;
}

PluginInfo PluginLoader::find(PluginKind kind, const std::string& name) {
  std::vector<std::string> problems;
  const std::vector<PluginInfo> found = discover(&problems);
  for (const PluginInfo& info : found) {
    if (info.kind == kind && info.name == name) return info;
  }
  std::ostringstream message;
  message << "no " << to_string(kind) << " plugin named '" << name << "'.\n  search path:";
  for (const fs::path& directory : search_path_) message << "\n    " << directory.string();
  message << "\n  plugins found:";
  if (found.empty()) message << " none";
  for (const PluginInfo& info : found) {
    message << "\n    " << to_string(info.kind) << " " << info.name << " " << info.version << " ("
            << info.path.string() << ")";
  }
  for (const std::string& problem : problems) message << "\n  refused: " << problem;
  message << "\n  (set STRATA_PLUGIN_PATH to add folders)";
  throw PluginLoadError(message.str());
}

PluginPtr<Plugin> PluginLoader::create(const PluginInfo& info) {
  const std::shared_ptr<Library> library = open(info.path);
  const PluginDescriptor& descriptor = *library->descriptor;
  Plugin* raw = nullptr;
  try {
    raw = descriptor.create();
  } catch (const std::exception& error) {
    throw PluginLoadError("plugin '" + info.name + "' (" + info.path.string() +
                          "): its factory threw: " + error.what());
  } catch (...) {
    throw PluginLoadError("plugin '" + info.name + "' (" + info.path.string() +
                          "): its factory threw a non-standard exception");
  }
  if (raw == nullptr) {
    throw PluginLoadError("plugin '" + info.name + "' (" + info.path.string() + "): its factory returned null");
  }
  PluginDeleter deleter;
  deleter.destroy = descriptor.destroy;
  deleter.library = library;
  return PluginPtr<Plugin>(raw, std::move(deleter));
}

PluginPtr<Plugin> PluginLoader::instantiate(PluginKind kind, const std::string& name,
                                            const std::map<std::string, ParameterValue>& parameters,
                                            const PluginContext& context) {
  const PluginInfo info = find(kind, name);
  ParameterValues values;
  try {
    values = ParameterValues::validate(info.schema, parameters);
  } catch (const ParameterError& error) {
    throw PluginLoadError(to_string(kind) + " '" + context.instance_id + "' (plugin " + name + "): " +
                          error.what());
  }
  PluginPtr<Plugin> plugin = create(info);
  try {
    plugin->configure(context, values);
    plugin->activate();
  } catch (const std::exception& error) {
    throw PluginLoadError(to_string(kind) + " '" + context.instance_id + "' (plugin " + name + ", " +
                          info.path.string() + "): configure failed: " + error.what());
  }
  return plugin;
}

}  // namespace strata
