// Helpers shared by the grounding subcommands.
#include "grounder_cli.hpp"

#include <cstdlib>
#include <sstream>

#include "cli_command.hpp"

namespace strata::cli {

namespace fs = std::filesystem;

fs::path resolve_corpus_dir(const std::string& flag_value) {
  if (!flag_value.empty()) {
    if (!fs::is_directory(flag_value))
      throw UsageError{"--corpus " + flag_value + ": no such directory"};
    return flag_value;
  }
  const fs::path paper = locate_paper_corpus();
  if (!paper.empty() && fs::is_directory(paper)) return paper;
  for (const fs::path& candidate : {fs::path("corpus"), fs::path("../corpus")}) {
    if (fs::exists(candidate / "L2.en")) return candidate;
  }
  if (const char* source = std::getenv("STRATA_SOURCE_DIR"); source != nullptr && *source != '\0') {
    if (fs::exists(fs::path(source) / "corpus" / "L2.en")) return fs::path(source) / "corpus";
  }
  throw UsageError{"no corpus found: pass --corpus DIR (or set STRATA_CORPUS)"};
}

std::map<std::string, ParameterValue> parse_parameter_list(const PluginInfo& info,
                                                           const std::string& list) {
  std::map<std::string, ParameterValue> parameters;
  std::istringstream in(list);
  std::string item;
  while (std::getline(in, item, ',')) {
    if (item.find_first_not_of(' ') == std::string::npos) continue;
    const std::size_t equals = item.find('=');
    if (equals == std::string::npos) throw UsageError{"--params: '" + item + "' is not key=value"};
    const std::string key = item.substr(0, equals);
    const std::string value = item.substr(equals + 1);
    const ParameterSpec* spec = nullptr;
    for (const ParameterSpec& candidate : info.schema) {
      if (candidate.name == key) spec = &candidate;
    }
    if (spec == nullptr) {
      std::string known;
      for (const ParameterSpec& candidate : info.schema)
        known += (known.empty() ? "" : ", ") + candidate.name;
      throw UsageError{"--params: grounder '" + info.name + "' has no parameter '" + key +
                       "' (it has: " + known + ")"};
    }
    try {
      parameters[key] = ParameterValues::parse_text(*spec, value);
    } catch (const std::exception& error) {
      throw UsageError{"--params " + key + "=" + value + ": " + error.what()};
    }
  }
  return parameters;
}

std::vector<std::string> resolve_grounder_names(PluginLoader* loader, const std::string& name) {
  if (name.empty()) throw UsageError{"--grounder is required"};
  if (name != "all") return {name};
  std::vector<std::string> found;
  const std::vector<PluginInfo> plugins = loader->discover();
  for (const std::string& wanted : kPaperGrounders) {
    for (const PluginInfo& info : plugins) {
      if (info.kind == PluginKind::kGrounder && info.name == wanted) found.push_back(wanted);
    }
  }
  if (found.empty())
    throw UsageError{
        "--grounder all: none of ibm2, multi_nn, multi_rnn, single_rnn, lifted is installed"};
  return found;
}

std::string describe_parameters(const std::map<std::string, ParameterValue>& parameters) {
  std::string text;
  for (const auto& [key, value] : parameters)
    text += (text.empty() ? "" : ", ") + key + "=" + to_string(value);
  return text.empty() ? "defaults" : text;
}

}  // namespace strata::cli
