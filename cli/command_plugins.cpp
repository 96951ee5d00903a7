// `strata plugins [--json]`: every plugin on the search path, and the libraries refused.
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli_command.hpp"
#include "strata/runtime/plugin_loader.hpp"

namespace strata::cli {
namespace {

int run_plugins(const std::vector<std::string>& args) {
  const Arguments arguments(args, {}, {"--json"});
  if (!arguments.positionals().empty()) throw UsageError{"unexpected argument '" + arguments.positionals()[0] + "'"};
  PluginLoader loader;
  std::vector<std::string> problems;
  const std::vector<PluginInfo> found = loader.discover(&problems);
  if (arguments.has("--json")) {
    nlohmann::json json;
    json["search_path"] = nlohmann::json::array();
    for (const auto& directory : loader.search_path()) json["search_path"].push_back(directory.string());
    json["plugins"] = nlohmann::json::array();
    for (const PluginInfo& info : found) {
      nlohmann::json parameters = nlohmann::json::array();
      for (const ParameterSpec& spec : info.schema) {
        nlohmann::json parameter{{"name", spec.name}, {"type", to_string(spec.type)}, {"description", spec.description}};
        if (spec.default_value) parameter["default"] = to_string(*spec.default_value);
        if (spec.minimum) parameter["minimum"] = *spec.minimum;
        if (spec.maximum) parameter["maximum"] = *spec.maximum;
        if (!spec.choices.empty()) parameter["choices"] = spec.choices;
        parameters.push_back(parameter);
      }
      json["plugins"].push_back({{"kind", to_string(info.kind)},
                                 {"name", info.name},
                                 {"version", info.version},
                                 {"abi", info.abi_version},
                                 {"path", info.path.string()},
                                 {"description", info.description},
                                 {"parameters", parameters}});
    }
    json["refused"] = problems;
    std::cout << json.dump(2) << "\n";
    return 0;
  }
  std::cout << "search path:\n";
  for (const auto& directory : loader.search_path()) std::cout << "  " << directory.string() << "\n";
  std::cout << "\n";
  std::printf("%-9s %-14s %-8s %-4s %s\n", "KIND", "NAME", "VERSION", "ABI", "PATH");
  for (const PluginInfo& info : found) {
    std::printf("%-9s %-14s %-8s %-4u %s\n", to_string(info.kind).c_str(), info.name.c_str(), info.version.c_str(),
                info.abi_version, info.path.string().c_str());
  }
  if (found.empty()) std::cout << "(no plugins found; set STRATA_PLUGIN_PATH)\n";
  for (const std::string& problem : problems) std::cout << "refused: " << problem << "\n";
  return 0;
}

const Registration registration("plugins", Command{"list every plugin found: kind, name, version, ABI, path",
                                                   "usage: strata plugins [--json]", run_plugins});

}  // namespace
}  // namespace strata::cli
