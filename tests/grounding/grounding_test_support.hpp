#pragma once
// Shared by the grounding tests: the project's corpus, the paper's corpus (if present), and
// every grounder plugin that is built.

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "strata/evaluation/corpus.hpp"
#include "strata/grounder.hpp"
#include "strata/runtime/plugin_loader.hpp"

namespace strata::testing {

inline std::filesystem::path source_dir() {
  const char* dir = std::getenv("STRATA_SOURCE_DIR");
  return dir != nullptr ? std::filesystem::path(dir) : std::filesystem::path(".");
}

/// The project's own corpus (always in the tree).
inline Corpus project_corpus() {
  return read_corpus(source_dir() / "corpus");
}

/// The paper's corpus directory from STRATA_CORPUS, or empty.
inline std::filesystem::path paper_corpus_dir() {
  const char* dir = std::getenv("STRATA_CORPUS");
  return dir != nullptr && *dir != '\0' ? std::filesystem::path(dir) : std::filesystem::path();
}

inline TrainingData training_data(const Corpus& corpus) {
  TrainingData data;
  data.examples = corpus.all_examples();
  data.inventory = corpus.inventory();
  return data;
}

/// The grounder plugins that can be made with their defaults. A host plugin with required
/// settings (python: which module and class to host) has its own tests.
inline std::vector<std::string> installed_grounders(PluginLoader* loader) {
  std::vector<std::string> names;
  for (const PluginInfo& info : loader->discover()) {
    const bool needs_settings =
        std::any_of(info.schema.begin(), info.schema.end(),
                    [](const ParameterSpec& spec) { return !spec.default_value.has_value(); });
    if (info.kind == PluginKind::kGrounder && !needs_settings) names.push_back(info.name);
  }
  return names;
}

/// Settings for a quick model of `name` (3 epochs where it trains in epochs, and no floor on
/// its steps where it has one), for tests of behaviour that does not depend on how well the
/// model learned: odd text, determinism. Full training takes minutes under the sanitizers.
inline std::map<std::string, ParameterValue> quick_training(PluginLoader* loader,
                                                            const std::string& name) {
  const PluginInfo info = loader->find(PluginKind::kGrounder, name);
  std::map<std::string, ParameterValue> settings;
  for (const ParameterSpec& spec : info.schema) {
    if (spec.name == "epochs") settings["epochs"] = std::int64_t{3};
    if (spec.name == "min_steps") settings["min_steps"] = std::int64_t{0};
  }
  return settings;
}

inline bool grounder_is_built(PluginLoader* loader, const std::string& name) {
  const std::vector<std::string> names = installed_grounders(loader);
  return std::find(names.begin(), names.end(), name) != names.end();
}

inline PluginPtr<Grounder> make_grounder(
    PluginLoader* loader, const std::string& name,
    const std::map<std::string, ParameterValue>& parameters = {}) {
  return loader->instantiate_as<Grounder>(PluginKind::kGrounder, name, parameters, PluginContext{});
}

/// A unique path in the temp folder, removed with its folder at scope exit.
class TempDir {
 public:
  TempDir() {
    path_ = std::filesystem::temp_directory_path() /
            ("strata_grounding_" + std::to_string(::getpid()) + "_" +
             std::to_string(reinterpret_cast<std::uintptr_t>(this)));
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace strata::testing
