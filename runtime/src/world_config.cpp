// Reading and validating world config files (YAML). Every key is checked; errors carry
// "file:line: key: what (expected ...)". Lines come from yaml-cpp marks (0-based there).
#include "strata/runtime/world_config.hpp"

#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>
#include <vector>

#include "cleanup_map_check.hpp"
#include "strata/runtime/plugin_loader.hpp"

namespace strata {
namespace {

int line_of(const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  return mark.line < 0 ? 0 : mark.line + 1;
}

std::string join(const std::vector<std::string>& items) {
  std::string text;
  for (const std::string& item : items) text += (text.empty() ? "" : ", ") + item;
  return text;
}

std::string clip(const std::string& text) {
  return text.size() > 60 ? text.substr(0, 60) + "..." : text;
}

std::string kind_section(PluginKind kind) {
  switch (kind) {
    case PluginKind::kPlanner: return "planners";
    case PluginKind::kGrounder: return "grounders";
    case PluginKind::kBody: return "bodies";
    case PluginKind::kBridge: return "bridges";
  }
  return "plugins";
}

// The entries of one YAML mapping, checked for unknown and duplicate keys.
struct Entries {
  YAML::Node node;
  std::string path;  // "grid", "rooms[1]", "planners.amdp"
  std::vector<std::pair<std::string, std::pair<YAML::Node, YAML::Node>>> items;

  const std::pair<YAML::Node, YAML::Node>* find(const std::string& key) const {
    for (const auto& item : items) {
      if (item.first == key) return &item.second;
    }
    return nullptr;
  }
  bool has(const std::string& key) const { return find(key) != nullptr; }
};

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(int line, const std::string& key, const std::string& what) const {
    throw ConfigError(file_ + ":" + std::to_string(line) + ": " + (key.empty() ? "" : key + ": ") +
                      what);
  }
  [[noreturn]] void fail(const YAML::Node& node, const std::string& key,
                         const std::string& what) const {
    fail(line_of(node), key, what);
  }

  // `allowed` empty = any key (plugin parameters are checked against the schema later).
  Entries entries(const YAML::Node& node, const std::string& path,
                  const std::vector<std::string>& allowed) const {
    if (!node.IsMap()) fail(node, path, "expected a mapping of keys to values");
    Entries out{node, path, {}};
    std::set<std::string> seen;
    for (const auto& pair : node) {
      const YAML::Node& key_node = pair.first;
      if (!key_node.IsScalar()) fail(key_node, path, "keys must be plain words");
      const std::string key = key_node.Scalar();
      const std::string key_path = path.empty() ? key : path + "." + key;
      if (!seen.insert(key).second) fail(key_node, key_path, "duplicate key");
      if (!allowed.empty()) {
        bool known = false;
        for (const std::string& candidate : allowed) known = known || candidate == key;
        if (!known)
          fail(key_node, key_path, "unknown key (expected one of: " + join(allowed) + ")");
      }
      out.items.push_back({key, {key_node, pair.second}});
    }
    return out;
  }

  const YAML::Node& require(const Entries& entries, const std::string& key,
                            const std::string& what) const {
    const auto* found = entries.find(key);
    if (found == nullptr) {
      fail(entries.node, entries.path, "missing key '" + key + "' (expected " + what + ")");
    }
    return found->second;
  }

  std::string scalar(const YAML::Node& node, const std::string& path,
                     const std::string& expected) const {
    if (!node.IsScalar()) fail(node, path, "expected " + expected);
    return node.Scalar();
  }

  std::string text(const YAML::Node& node, const std::string& path) const {
    const std::string value = scalar(node, path, "a string");
    if (value.empty()) fail(node, path, "empty value (expected a string)");
    return value;
  }

  std::string word(const YAML::Node& node, const std::string& path) const {
    const std::string value = scalar(node, path, "a name (letters, digits, _)");
    if (!cleanup::is_identifier(value)) {
      fail(node, path, "'" + clip(value) + "' is not a name (expected letters, digits, _)");
    }
    return value;
  }

  long long integer(const YAML::Node& node, const std::string& path, long long minimum,
                    long long maximum) const {
    const std::string range =
        "an integer in [" + std::to_string(minimum) + ", " + std::to_string(maximum) + "]";
    const std::string value = scalar(node, path, range);
    errno = 0;
    char* end = nullptr;
    const long long parsed = std::strtoll(value.c_str(), &end, 10);
    if (value.empty() || end != value.c_str() + value.size() || errno == ERANGE ||
        parsed < minimum || parsed > maximum) {
      fail(node, path, "'" + clip(value) + "' is not " + range);
    }
    return parsed;
  }

  double number(const YAML::Node& node, const std::string& path, double minimum, double maximum,
                bool exclusive_minimum) const {
    std::ostringstream range;
    range << "a number in " << (exclusive_minimum ? "(" : "[") << minimum << ", " << maximum << "]";
    const std::string value = scalar(node, path, range.str());
    char* end = nullptr;
    const double parsed = std::strtod(value.c_str(), &end);
    const bool below = exclusive_minimum ? !(parsed > minimum) : !(parsed >= minimum);
    if (value.empty() || end != value.c_str() + value.size() || !std::isfinite(parsed) || below ||
        parsed > maximum) {
      fail(node, path, "'" + clip(value) + "' is not " + range.str());
    }
    return parsed;
  }

  bool boolean(const YAML::Node& node, const std::string& path) const {
    const std::string value = scalar(node, path, "true or false");
    if (value == "true" || value == "True" || value == "yes") return true;
    if (value == "false" || value == "False" || value == "no") return false;
    fail(node, path, "'" + clip(value) + "' is not true or false");
  }

  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

int coordinate(const Reader& reader, const Entries& entries, const std::string& key) {
  return static_cast<int>(reader.integer(reader.require(entries, key, "an integer cell coordinate"),
                                         entries.path + "." + key, 0, cleanup::kMaxGridSide - 1));
}

Rect read_rect(const Reader& reader, const Entries& entries) {
  Rect rect;
  rect.top = coordinate(reader, entries, "top");
  rect.left = coordinate(reader, entries, "left");
  rect.bottom = coordinate(reader, entries, "bottom");
  rect.right = coordinate(reader, entries, "right");
  return rect;
}

// A parameter's type guessed from its YAML text, for when no schema is at hand.
ParameterValue guess_value(const std::string& text) {
  if (text == "true" || text == "false") return text == "true";
  char* end = nullptr;
  errno = 0;
  const long long integer = std::strtoll(text.c_str(), &end, 10);
  if (!text.empty() && end == text.c_str() + text.size() && errno != ERANGE) {
    return static_cast<std::int64_t>(integer);
  }
  const double number = std::strtod(text.c_str(), &end);
  if (!text.empty() && end == text.c_str() + text.size() && std::isfinite(number)) return number;
  return text;
}

std::string instance_path(const PluginInstanceConfig& instance) {
  return kind_section(instance.kind) + "." + instance.id;
}

// Types the written parameters per the schema and validates them; throws ConfigError.
std::map<std::string, ParameterValue> typed_parameters(const std::string& file,
                                                       const PluginInstanceConfig& instance,
                                                       const PluginInfo& info) {
  const auto fail = [&](int line, const std::string& key, const std::string& what) {
    throw ConfigError(file + ":" + std::to_string(line) + ": " + key + ": " + what);
  };
  std::map<std::string, ParameterValue> typed;
  for (const auto& [key, text] : instance.parameter_text) {
    const int line =
        instance.parameter_lines.count(key) ? instance.parameter_lines.at(key) : instance.line;
    const ParameterSpec* spec = nullptr;
    for (const ParameterSpec& candidate : info.schema) {
      if (candidate.name == key) spec = &candidate;
    }
    if (spec == nullptr) {
      std::vector<std::string> names;
      for (const ParameterSpec& candidate : info.schema) names.push_back(candidate.name);
      fail(line, instance_path(instance) + "." + key,
           "unknown parameter of plugin '" + instance.plugin +
               "' (it takes: " + (names.empty() ? "no parameters" : join(names)) + ")");
    }
    try {
      typed[key] = ParameterValues::parse_text(*spec, text);
    } catch (const ParameterError& error) {
      fail(line, instance_path(instance) + "." + key, error.what());
    }
  }
  try {
    ParameterValues::validate(info.schema, typed);
  } catch (const ParameterError& error) {
    fail(instance.line, instance_path(instance), error.what());
  }
  return typed;
}

std::map<std::string, PluginInstanceConfig> read_instances(const Reader& reader,
                                                           const YAML::Node& node, PluginKind kind,
                                                           const std::filesystem::path& base_dir,
                                                           PluginLoader* loader) {
  const std::string section = kind_section(kind);
  std::map<std::string, PluginInstanceConfig> instances;
  const Entries ids = reader.entries(node, section, {});
  for (const auto& [id, key_value] : ids.items) {
    const std::string path = section + "." + id;
    if (!cleanup::is_identifier(id)) {
      reader.fail(key_value.first, path, "an ID must be a name (letters, digits, _)");
    }
    const Entries fields = reader.entries(key_value.second, path, {});
    PluginInstanceConfig instance;
    instance.id = id;
    instance.kind = kind;
    instance.line = line_of(key_value.first);
    instance.plugin =
        reader.word(reader.require(fields, "plugin", "the plugin's name"), path + ".plugin");
    for (const auto& [key, field] : fields.items) {
      const std::string key_path = path + "." + key;
      if (key == "plugin") continue;
      if (kind == PluginKind::kGrounder && (key == "model" || key == "train_corpus")) {
        const std::filesystem::path value = reader.text(field.second, key_path);
        const std::filesystem::path resolved = value.is_absolute() ? value : base_dir / value;
        (key == "model" ? instance.model_file : instance.train_corpus) =
            resolved.lexically_normal();
        continue;
      }
      const std::string text =
          reader.scalar(field.second, key_path, "a single value (number, word or true/false)");
      instance.parameter_text[key] = text;
      instance.parameter_lines[key] = line_of(field.first);
      instance.parameters[key] = guess_value(text);
    }
    if (loader != nullptr) {
      std::optional<PluginInfo> info;
      try {
        info = loader->find(kind, instance.plugin);
      } catch (const std::exception&) {
        // Not on the search path (a quick build may leave it out): checked by require_validated.
      }
      if (info) {
        instance.parameters = typed_parameters(reader.file(), instance, *info);
        instance.validated = true;
      }
    }
    instances.emplace(id, std::move(instance));
  }
  return instances;
}

WorldMap read_map(const Reader& reader, const Entries& top, std::vector<int>* room_lines,
                  std::vector<int>* door_lines, std::vector<int>* block_lines, int* grid_line,
                  int* agent_line) {
  WorldMap map;
  map.name = reader.text(reader.require(top, "name", "the world's name"), "name");

  const YAML::Node& grid_node = reader.require(top, "grid", "{width, height, cell_size_m}");
  *grid_line = line_of(grid_node);
  const Entries grid = reader.entries(grid_node, "grid", {"width", "height", "cell_size_m"});
  map.width = static_cast<int>(reader.integer(reader.require(grid, "width", "cells along x"),
                                              "grid.width", 1, cleanup::kMaxGridSide));
  map.height = static_cast<int>(reader.integer(reader.require(grid, "height", "cells along y"),
                                               "grid.height", 1, cleanup::kMaxGridSide));
  if (const auto* size = grid.find("cell_size_m")) {
    map.cell_size_m = reader.number(size->second, "grid.cell_size_m", 0.0, 1000.0, true);
  }

  const YAML::Node& rooms = reader.require(top, "rooms", "a list of rooms");
  if (!rooms.IsSequence() || rooms.size() == 0) {
    reader.fail(rooms, "rooms",
                "expected a non-empty list of {name, colour, top, left, bottom, right}");
  }
  for (std::size_t i = 0; i < rooms.size(); ++i) {
    const std::string path = "rooms[" + std::to_string(i) + "]";
    const Entries room = reader.entries(
        rooms[i], path, {"name", "colour", "top", "left", "bottom", "right", "also_called"});
    RoomSpec spec;
    spec.name = room.has("name") ? reader.word(room.find("name")->second, path + ".name")
                                 : "room" + std::to_string(i);
    spec.colour =
        reader.word(reader.require(room, "colour", "a colour word, e.g. red"), path + ".colour");
    spec.bounds = read_rect(reader, room);
    if (const auto* also = room.find("also_called")) {
      if (!also->second.IsSequence())
        reader.fail(also->second, path + ".also_called", "expected a list of colour words");
      for (std::size_t j = 0; j < also->second.size(); ++j) {
        spec.also_called.push_back(
            reader.word(also->second[j], path + ".also_called[" + std::to_string(j) + "]"));
      }
    }
    map.rooms.push_back(spec);
    room_lines->push_back(line_of(rooms[i]));
  }

  if (const auto* doors = top.find("doors")) {
    if (!doors->second.IsSequence())
      reader.fail(doors->second, "doors", "expected a list of doors");
    for (std::size_t i = 0; i < doors->second.size(); ++i) {
      const YAML::Node item = doors->second[i];
      const std::string path = "doors[" + std::to_string(i) + "]";
      const Entries door =
          reader.entries(item, path, {"name", "top", "left", "bottom", "right", "locked"});
      DoorSpec spec;
      spec.name = door.has("name") ? reader.word(door.find("name")->second, path + ".name")
                                   : "door" + std::to_string(i);
      spec.bounds = read_rect(reader, door);
      if (const auto* locked = door.find("locked"))
        spec.locked = reader.boolean(locked->second, path + ".locked");
      map.doors.push_back(spec);
      door_lines->push_back(line_of(item));
    }
  }

  if (const auto* blocks = top.find("blocks")) {
    if (!blocks->second.IsSequence())
      reader.fail(blocks->second, "blocks", "expected a list of blocks");
    for (std::size_t i = 0; i < blocks->second.size(); ++i) {
      const YAML::Node item = blocks->second[i];
      const std::string path = "blocks[" + std::to_string(i) + "]";
      const Entries block = reader.entries(item, path, {"name", "shape", "colour", "x", "y"});
      BlockSpec spec;
      spec.name = block.has("name") ? reader.word(block.find("name")->second, path + ".name")
                                    : "block" + std::to_string(i);
      spec.shape =
          reader.word(reader.require(block, "shape", "a shape word, e.g. chair"), path + ".shape");
      spec.colour =
          reader.word(reader.require(block, "colour", "a colour word, e.g. red"), path + ".colour");
      spec.x = coordinate(reader, block, "x");
      spec.y = coordinate(reader, block, "y");
      map.blocks.push_back(spec);
      block_lines->push_back(line_of(item));
    }
  }

  const YAML::Node& agent_node = reader.require(top, "agent", "{name, x, y, facing}");
  *agent_line = line_of(agent_node);
  const Entries agent = reader.entries(agent_node, "agent", {"name", "x", "y", "facing"});
  if (const auto* name = agent.find("name"))
    map.agent.name = reader.word(name->second, "agent.name");
  map.agent.x = coordinate(reader, agent, "x");
  map.agent.y = coordinate(reader, agent, "y");
  if (const auto* facing = agent.find("facing")) {
    const std::string text =
        reader.scalar(facing->second, "agent.facing", "north, south, east or west");
    const std::optional<Facing> parsed = parse_facing(text);
    if (!parsed)
      reader.fail(facing->second, "agent.facing",
                  "'" + clip(text) + "' is not north, south, east or west");
    map.agent.facing = *parsed;
  }
  return map;
}

std::string default_id(const Reader& reader, const Entries& defaults, const std::string& key,
                       const std::map<std::string, PluginInstanceConfig>& instances,
                       const std::string& section, bool required) {
  const auto* found = defaults.find(key);
  if (found == nullptr) {
    if (required)
      reader.fail(defaults.node, "defaults",
                  "missing key '" + key + "' (expected an ID in " + section + ")");
    return "";
  }
  const std::string id = reader.word(found->second, "defaults." + key);
  if (instances.count(id) == 0) {
    std::vector<std::string> ids;
    for (const auto& [known, unused] : instances) ids.push_back(known);
    reader.fail(found->second, "defaults." + key,
                "'" + id + "' is not defined in " + section +
                    " (defined: " + (ids.empty() ? "none" : join(ids)) + ")");
  }
  return id;
}

WorldConfig parse(const std::string& yaml_text, const std::string& name,
                  const std::filesystem::path& base_dir, PluginLoader* loader) {
  const Reader reader(name);
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& error) {
    reader.fail(error.mark.line < 0 ? 0 : error.mark.line + 1, "",
                "YAML syntax error: " + error.msg);
  }
  if (!root.IsMap()) {
    reader.fail(
        root.IsDefined() && !root.IsNull() ? line_of(root) : 1, "",
        "expected a YAML mapping with name, grid, rooms, agent, planners, bodies, defaults");
  }
  const Entries top =
      reader.entries(root, "",
                     {"name", "grid", "rooms", "doors", "blocks", "agent", "planners", "grounders",
                      "bodies", "bridges", "defaults", "run"});
  WorldConfig config;
  config.file = name;
  std::vector<int> room_lines;
  std::vector<int> door_lines;
  std::vector<int> block_lines;
  int grid_line = 0;
  int agent_line = 0;
  config.map =
      read_map(reader, top, &room_lines, &door_lines, &block_lines, &grid_line, &agent_line);

  const std::vector<cleanup::MapProblem> problems = cleanup::check_world_map(config.map);
  if (!problems.empty()) {
    const cleanup::MapProblem& problem = problems.front();
    int line = 0;
    if (problem.section == "grid") line = grid_line;
    if (problem.section == "agent") line = agent_line;
    const auto pick = [&](const std::vector<int>& lines, const char* section) {
      if (problem.index >= 0 && problem.index < static_cast<int>(lines.size()))
        return lines[problem.index];
      const auto* found = top.find(section);
      return found ? line_of(found->second) : 0;
    };
    if (problem.section == "rooms") line = pick(room_lines, "rooms");
    if (problem.section == "doors") line = pick(door_lines, "doors");
    if (problem.section == "blocks") line = pick(block_lines, "blocks");
    std::string message = cleanup::describe(problem, config.map);
    if (problems.size() > 1)
      message += " (and " + std::to_string(problems.size() - 1) + " more problems)";
    throw ConfigError(name + ":" + std::to_string(line) + ": " + message);
  }

  config.planners = read_instances(reader, reader.require(top, "planners", "planner IDs"),
                                   PluginKind::kPlanner, base_dir, loader);
  if (const auto* grounders = top.find("grounders")) {
    config.grounders =
        read_instances(reader, grounders->second, PluginKind::kGrounder, base_dir, loader);
  }
  config.bodies = read_instances(reader, reader.require(top, "bodies", "body IDs"),
                                 PluginKind::kBody, base_dir, loader);
  if (const auto* bridges = top.find("bridges")) {
    config.bridges = read_instances(reader, bridges->second, PluginKind::kBridge, base_dir, loader);
  }

  const Entries defaults =
      reader.entries(reader.require(top, "defaults", "{planner, body, grounder, bridge}"),
                     "defaults", {"planner", "grounder", "body", "bridge"});
  config.default_planner =
      default_id(reader, defaults, "planner", config.planners, "planners", true);
  config.default_grounder =
      default_id(reader, defaults, "grounder", config.grounders, "grounders", false);
  config.default_body = default_id(reader, defaults, "body", config.bodies, "bodies", true);
  config.default_bridge = default_id(reader, defaults, "bridge", config.bridges, "bridges", false);

  if (const auto* run = top.find("run")) {
    const Entries entries =
        reader.entries(run->second, "run", {"max_steps", "max_replans", "min_confidence"});
    if (const auto* steps = entries.find("max_steps")) {
      config.max_steps =
          static_cast<int>(reader.integer(steps->second, "run.max_steps", 1, 1000000));
    }
    if (const auto* replans = entries.find("max_replans")) {
      config.max_replans =
          static_cast<int>(reader.integer(replans->second, "run.max_replans", 0, 100000));
    }
    if (const auto* confidence = entries.find("min_confidence")) {
      config.min_confidence =
          reader.number(confidence->second, "run.min_confidence", 0.0, 1.0, false);
    }
  }
  return config;
}

}  // namespace

const PluginInstanceConfig& WorldConfig::instance(PluginKind kind, const std::string& id) const {
  const std::map<std::string, PluginInstanceConfig>* instances = &planners;
  if (kind == PluginKind::kGrounder) instances = &grounders;
  if (kind == PluginKind::kBody) instances = &bodies;
  if (kind == PluginKind::kBridge) instances = &bridges;
  const auto found = instances->find(id);
  if (found == instances->end()) {
    std::vector<std::string> ids;
    for (const auto& [known, unused] : *instances) ids.push_back(known);
    throw ConfigError(file.string() + ": no " + to_string(kind) + " '" + id + "' in " +
                      kind_section(kind) + " (defined: " + (ids.empty() ? "none" : join(ids)) +
                      ")");
  }
  return found->second;
}

WorldConfig parse_world_config(const std::string& yaml_text, const std::string& name,
                               PluginLoader* loader) {
  return parse(yaml_text, name, std::filesystem::path(name).parent_path(), loader);
}

WorldConfig load_world_config(const std::filesystem::path& file, PluginLoader* loader) {
  std::ifstream in(file, std::ios::binary);
  if (!in)
    throw ConfigError(file.string() + ": cannot read the world file (" + std::strerror(errno) +
                      ")");
  std::ostringstream text;
  text << in.rdbuf();
  return parse(text.str(), file.string(), file.parent_path(), loader);
}

std::map<std::string, ParameterValue> require_validated(const WorldConfig& config,
                                                        const PluginInstanceConfig& instance,
                                                        PluginLoader& loader) {
  if (instance.validated) return instance.parameters;
  const std::string where =
      config.file.string() + ":" + std::to_string(instance.line) + ": " + instance_path(instance);
  PluginInfo info;
  try {
    info = loader.find(instance.kind, instance.plugin);
  } catch (const std::exception& error) {
    throw ConfigError(where + ": plugin '" + instance.plugin + "' not found: " + error.what());
  }
  return typed_parameters(config.file.string(), instance, info);
}

}  // namespace strata
