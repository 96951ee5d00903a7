// `strata goals WORLD [--level L0|L1|L2] [--json]`: every goal the world can express, per level.
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli_command.hpp"
#include "strata/goal_grammar.hpp"
#include "strata/runtime/world_config.hpp"

namespace strata::cli {
namespace {

constexpr const char* kGoalsUsage =
    "usage: strata goals WORLD [--level L0|L1|L2] [--json]\n"
    "Lists the lifted goals the world's grammar expresses at each level (or one level): the moves\n"
    "(L0), and every conjunction of at most one agent goal and one goal per block over the\n"
    "level's regions (rooms by colour, e.g. roomIsYellow; L1 also doors). --json prints\n"
    "{world, levels: [{level, count, regions, goals}]}.";

int run_goals(const std::vector<std::string>& args) {
  const Arguments arguments(args, {"--level"}, {"--json"});
  if (arguments.positionals().size() != 1) throw UsageError{"give exactly one WORLD file"};
  std::vector<Level> levels = {Level::kL0, Level::kL1, Level::kL2};
  if (arguments.has("--level")) {
    const std::optional<Level> level = parse_level(arguments.value("--level"));
    if (!level)
      throw UsageError{"--level: expected L0, L1 or L2, got '" + arguments.value("--level") + "'"};
    levels = {*level};
  }
  const WorldConfig config = load_world_config(arguments.positionals()[0], nullptr);
  nlohmann::json json = {{"world", config.map.name}, {"levels", nlohmann::json::array()}};
  for (const Level level : levels) {
    const GoalGrammar grammar = goal_grammar(config.map, level);
    const std::vector<std::string> goals = expressible_goals(config.map, level);
    if (arguments.has("--json")) {
      json["levels"].push_back({{"level", to_string(level)},
                                {"count", goals.size()},
                                {"regions", grammar.regions},
                                {"goals", goals}});
      continue;
    }
    std::cout << "# " << to_string(level) << ": " << goals.size() << " goals over";
    for (const std::string& region : grammar.regions) std::cout << " " << region;
    std::cout << "\n";
    for (const std::string& goal : goals) std::cout << to_string(level) << " " << goal << "\n";
  }
  if (arguments.has("--json")) std::cout << json.dump(2) << "\n";
  return 0;
}

const Registration goals_registration("goals",
                                      Command{"list every goal a world can express, per level",
                                              kGoalsUsage, run_goals});

}  // namespace
}  // namespace strata::cli
