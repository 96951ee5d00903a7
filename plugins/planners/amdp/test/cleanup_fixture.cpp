#include "cleanup_fixture.hpp"

#include <algorithm>
#include <deque>
#include <stdexcept>
#include <unordered_map>

namespace strata::planner_test {

std::vector<std::pair<Level, std::string>> attested_goals() {
  std::vector<std::pair<Level, std::string>> goals;
  const std::vector<std::pair<std::string, std::string>> tasks = {
      {"agentIn", "agent0 roomIsRed"},
      {"agentIn", "agent0 roomIsGreen"},
      {"blockIn", "block0 roomIsBlue"},
      {"blockIn", "block0 roomIsGreen"},
  };
  for (const Level level : {Level::kL0, Level::kL1, Level::kL2}) {
    const std::string kind = level == Level::kL0 ? "Room " : "Region ";
    for (const auto& [predicate, arguments] : tasks) {
      goals.emplace_back(level, predicate + kind + arguments);
    }
    goals.emplace_back(
        level, "agentIn" + kind + "agent0 roomIsGreen blockIn" + kind + "block0 roomIsBlue");
    goals.emplace_back(
        level, "agentIn" + kind + "agent0 roomIsBlue blockIn" + kind + "block0 roomIsGreen");
  }
  for (const char* step : {"goNorth", "goSouth", "goEast", "goWest"}) {
    goals.emplace_back(Level::kL0, step);
  }
  return goals;
}

std::filesystem::path world_file(const std::string& name) {
  const char* source = std::getenv("STRATA_SOURCE_DIR");
  if (source == nullptr) throw std::runtime_error("STRATA_SOURCE_DIR is not set (run via ctest)");
  return std::filesystem::path(source) / "worlds" / name;
}

PlanningWorld::PlanningWorld(const std::string& world_name)
    : config_(load_world_config(world_file(world_name), &loader_)),
      hierarchy_(std::make_unique<CleanupHierarchy>(config_.map, ActionSet::kCardinal)) {}

PlanningWorld::PlanningWorld(const std::string& yaml_text, const std::string& name)
    : config_(parse_world_config(yaml_text, name, &loader_)),
      hierarchy_(std::make_unique<CleanupHierarchy>(config_.map, ActionSet::kCardinal)) {}

PluginContext PlanningWorld::context() {
  PluginContext context;
  context.map = &config_.map;
  context.config_dir = config_.file.parent_path();
  context.make_planner = [this](const std::string& plugin,
                                const std::map<std::string, ParameterValue>& parameters) {
    return planner_plugin(plugin, parameters);
  };
  return context;
}

PluginPtr<Planner> PlanningWorld::planner(const std::string& id) {
  const PluginInstanceConfig& instance = config_.instance(PluginKind::kPlanner, id);
  PluginContext plugin_context = context();
  plugin_context.instance_id = id;
  return loader_.instantiate_as<Planner>(PluginKind::kPlanner, instance.plugin, instance.parameters,
                                         plugin_context);
}

PluginPtr<Planner> PlanningWorld::planner_plugin(
    const std::string& plugin, const std::map<std::string, ParameterValue>& parameters) {
  return loader_.instantiate_as<Planner>(PluginKind::kPlanner, plugin, parameters, context());
}

Goal PlanningWorld::bind(Level level, const std::string& label) const {
  return bind_goal(parse_goal_label(level, label), config_.map, start());
}

namespace {

// Agent cell and facing, block cells: 8 bits per coordinate (maps up to 256 cells wide).
std::uint64_t pack(const WorldState& state) {
  std::uint64_t key = static_cast<std::uint64_t>(state.agent.x) |
                      static_cast<std::uint64_t>(state.agent.y) << 8 |
                      static_cast<std::uint64_t>(state.agent.facing) << 16;
  int shift = 18;
  for (const BlockState& block : state.blocks) {
    key |= (static_cast<std::uint64_t>(block.x) | static_cast<std::uint64_t>(block.y) << 8)
           << shift;
    shift += 16;
  }
  return key;
}

}  // namespace

std::vector<int> shortest_plan_lengths(const TaskHierarchy& hierarchy,
                                       const std::vector<Goal>& goals, const WorldState& start) {
  if (start.blocks.size() > 2) throw std::invalid_argument("BFS packs at most two blocks");
  const std::vector<PrimitiveAction> actions = primitive_actions(hierarchy.action_set());
  std::vector<int> lengths(goals.size(), -1);
  std::size_t open_goals = goals.size();
  std::unordered_map<std::uint64_t, int> distance{{pack(start), 0}};
  std::deque<WorldState> frontier{start};
  while (!frontier.empty() && open_goals > 0) {
    const WorldState state = std::move(frontier.front());
    frontier.pop_front();
    const int here = distance.at(pack(state));
    for (std::size_t g = 0; g < goals.size(); ++g) {
      if (lengths[g] < 0 && hierarchy.holds(goals[g], state)) {
        lengths[g] = here;
        --open_goals;
      }
    }
    for (const PrimitiveAction action : actions) {
      WorldState next = hierarchy.step(state, action);
      if (distance.emplace(pack(next), here + 1).second) frontier.push_back(std::move(next));
    }
  }
  return lengths;
}

int shortest_plan_length(const TaskHierarchy& hierarchy, const Goal& goal,
                         const WorldState& start) {
  return shortest_plan_lengths(hierarchy, {goal}, start).front();
}

std::vector<std::pair<int, int>> free_cells(const CleanupHierarchy& hierarchy) {
  const WorldMap& map = hierarchy.map();
  std::vector<std::pair<int, int>> cells;
  for (int y = 0; y < map.height; ++y) {
    for (int x = 0; x < map.width; ++x) {
      if (!hierarchy.is_wall(x, y)) cells.emplace_back(x, y);
    }
  }
  return cells;
}

std::vector<Goal> every_region_goal(const WorldMap& map) {
  const auto atom = [](Predicate predicate, const std::string& object, const std::string& region) {
    GoalAtom made;
    made.predicate = predicate;
    made.object = object;
    made.region = region;
    return made;
  };
  std::vector<Goal> goals;
  for (const Level level : {Level::kL2, Level::kL1}) {
    std::vector<std::string> regions;
    for (const RoomSpec& room : map.rooms) regions.push_back(room.name);
    if (level == Level::kL1) {
      for (const DoorSpec& door : map.doors) regions.push_back(door.name);
    }
    for (const std::string& region : regions) {
      goals.push_back(Goal{level, {atom(Predicate::kAgentInRegion, map.agent.name, region)}});
      for (const BlockSpec& block : map.blocks) {
        goals.push_back(Goal{level, {atom(Predicate::kBlockInRegion, block.name, region)}});
      }
    }
    for (const std::string& agent_region : regions) {
      for (const BlockSpec& block : map.blocks) {
        for (const std::string& block_region : regions) {
          // One door cell holds the agent or the chair, never both.
          const bool same_door =
              agent_region == block_region &&
              std::find_if(map.doors.begin(), map.doors.end(), [&](const DoorSpec& door) {
                return door.name == agent_region;
              }) != map.doors.end();
          if (same_door) continue;
          goals.push_back(Goal{level,
                               {atom(Predicate::kAgentInRegion, map.agent.name, agent_region),
                                atom(Predicate::kBlockInRegion, block.name, block_region)}});
        }
      }
    }
  }
  return goals;
}

std::string check_plan(const TaskHierarchy& hierarchy, const Goal& goal, const WorldState& start,
                       const Plan& plan) {
  WorldState state = start;
  for (std::size_t i = 0; i < plan.steps.size(); ++i) {
    state = hierarchy.step(state, plan.steps[i].action);
    if (!(state == plan.steps[i].expected)) {
      return "step " + std::to_string(i) + " (" + to_string(plan.steps[i].action) + ") leads to " +
             to_string(state) + " but the plan expects " + to_string(plan.steps[i].expected);
    }
  }
  if (!hierarchy.holds(goal, state))
    return "the goal does not hold at the end: " + to_string(state);
  return "";
}

}  // namespace strata::planner_test
