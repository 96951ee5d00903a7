// `strata plugins [--json]`: every plugin on the search path, and the libraries refused.
// `strata plugins --params NAME [--json]`: one plugin's parameter schema.
#include <algorithm>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_command.hpp"
#include "strata/runtime/plugin_loader.hpp"

namespace strata::cli {
namespace {

std::string number_text(double value) {
  std::ostringstream out;
  out << std::setprecision(12) << value;
  return out.str();
}

/// "[0, 1]", ">= 0", "<= 10", "a | b" or "any".
std::string range_text(const ParameterSpec& spec) {
  if (!spec.choices.empty()) {
    std::string text;
    for (const std::string& choice : spec.choices) text += (text.empty() ? "" : " | ") + choice;
    return text;
  }
  if (spec.minimum && spec.maximum)
    return "[" + number_text(*spec.minimum) + ", " + number_text(*spec.maximum) + "]";
  if (spec.minimum) return ">= " + number_text(*spec.minimum);
  if (spec.maximum) return "<= " + number_text(*spec.maximum);
  return "any";
}

std::string default_text(const ParameterSpec& spec) {
  if (!spec.default_value) return "(required)";
  const std::string text = to_string(*spec.default_value);
  return text.empty() ? "\"\"" : text;
}

nlohmann::json parameters_json(const ParameterSchema& schema) {
  nlohmann::json parameters = nlohmann::json::array();
  for (const ParameterSpec& spec : schema) {
    nlohmann::json parameter{{"name", spec.name},
                             {"type", to_string(spec.type)},
                             {"description", spec.description},
                             {"required", !spec.default_value.has_value()}};
    if (spec.default_value) parameter["default"] = to_string(*spec.default_value);
    if (spec.minimum) parameter["minimum"] = *spec.minimum;
    if (spec.maximum) parameter["maximum"] = *spec.maximum;
    if (!spec.choices.empty()) parameter["choices"] = spec.choices;
    parameters.push_back(parameter);
  }
  return parameters;
}

nlohmann::json plugin_json(const PluginInfo& info) {
  return {{"kind", to_string(info.kind)},
          {"name", info.name},
          {"version", info.version},
          {"abi", info.abi_version},
          {"path", info.path.string()},
          {"description", info.description},
          {"parameters", parameters_json(info.schema)}};
}

void print_schema(const PluginInfo& info) {
  std::cout << info.name << " (" << to_string(info.kind) << " " << info.version
            << "): " << info.description << "\n";
  if (info.schema.empty()) {
    std::cout << "  no parameters\n";
    return;
  }
  std::vector<std::vector<std::string>> rows = {
      {"NAME", "TYPE", "DEFAULT", "RANGE", "DESCRIPTION"}};
  for (const ParameterSpec& spec : info.schema) {
    rows.push_back(
        {spec.name, to_string(spec.type), default_text(spec), range_text(spec), spec.description});
  }
  std::vector<std::size_t> widths(4, 0);
  for (const auto& row : rows)
    for (std::size_t column = 0; column < widths.size(); ++column)
      widths[column] = std::max(widths[column], row[column].size());
  for (const auto& row : rows) {
    std::cout << " ";
    for (std::size_t column = 0; column < widths.size(); ++column)
      std::cout << " " << row[column] << std::string(widths[column] - row[column].size() + 2, ' ');
    std::cout << row[4] << "\n";
  }
}

int run_params(const std::string& name, const std::vector<PluginInfo>& found, bool json) {
  std::vector<const PluginInfo*> matches;
  for (const PluginInfo& info : found)
    if (info.name == name) matches.push_back(&info);
  if (matches.empty()) {
    std::string names;
    for (const PluginInfo& info : found) names += (names.empty() ? "" : ", ") + info.name;
    throw UsageError{"no plugin named '" + name + "' (found: " + (names.empty() ? "none" : names) +
                     ")"};
  }
  if (json) {
    nlohmann::json plugins = nlohmann::json::array();
    for (const PluginInfo* info : matches) plugins.push_back(plugin_json(*info));
    std::cout << plugins.dump(2) << "\n";
    return 0;
  }
  for (std::size_t index = 0; index < matches.size(); ++index) {
    if (index > 0) std::cout << "\n";
    print_schema(*matches[index]);
  }
  return 0;
}

int run_plugins(const std::vector<std::string>& args) {
  const Arguments arguments(args, {"--params"}, {"--json"});
  if (!arguments.positionals().empty())
    throw UsageError{"unexpected argument '" + arguments.positionals()[0] + "'"};
  PluginLoader loader;
  std::vector<std::string> problems;
  const std::vector<PluginInfo> found = loader.discover(&problems);
  if (arguments.has("--params"))
    return run_params(arguments.value("--params"), found, arguments.has("--json"));
  if (arguments.has("--json")) {
    nlohmann::json json;
    json["search_path"] = nlohmann::json::array();
    for (const auto& directory : loader.search_path())
      json["search_path"].push_back(directory.string());
    json["plugins"] = nlohmann::json::array();
    for (const PluginInfo& info : found) json["plugins"].push_back(plugin_json(info));
    json["refused"] = problems;
    std::cout << json.dump(2) << "\n";
    return 0;
  }
  std::cout << "search path:\n";
  for (const auto& directory : loader.search_path())
    std::cout << "  " << directory.string() << "\n";
  std::cout << "\n";
  std::printf("%-9s %-14s %-8s %-4s %s\n", "KIND", "NAME", "VERSION", "ABI", "PATH");
  for (const PluginInfo& info : found) {
    std::printf("%-9s %-14s %-8s %-4u %s\n", to_string(info.kind).c_str(), info.name.c_str(),
                info.version.c_str(), info.abi_version, info.path.string().c_str());
  }
  if (found.empty()) std::cout << "(no plugins found; set STRATA_PLUGIN_PATH)\n";
  for (const std::string& problem : problems) std::cout << "refused: " << problem << "\n";
  std::cout << "\n(strata plugins --params NAME shows a plugin's parameters)\n";
  return 0;
}

const Registration plugins_registration(
    "plugins",
    Command{"list every plugin found: kind, name, version, ABI, path; or one plugin's "
            "parameters (name, type, default, range, description)",
            "usage: strata plugins [--json]\n       strata plugins --params NAME [--json]",
            run_plugins});

}  // namespace
}  // namespace strata::cli
