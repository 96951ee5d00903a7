#pragma once
// Shared by the planner tests on the Cleanup World: the shipped worlds, the planners they
// configure (through the real plugin loader), the 22 attested goals and a BFS for optimal lengths.

#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "strata/domain/binder.hpp"
#include "strata/domain/cleanup_domain.hpp"
#include "strata/planner.hpp"
#include "strata/runtime/plugin_loader.hpp"
#include "strata/runtime/world_config.hpp"

namespace strata::planner_test {

/// The (level, lifted label) pairs attested in the paper's corpus (grounders-and-data.md §1.2):
/// the domain's vocabulary, not corpus text.
std::vector<std::pair<Level, std::string>> attested_goals();

/// worlds/<name> in the source tree.
std::filesystem::path world_file(const std::string& name);

/// A world config, its hierarchy and planners created by ID from it.
class PlanningWorld {
 public:
  explicit PlanningWorld(const std::string& world_name);
  /// A world from YAML text (e.g. a generated building); `name` is used in messages.
  PlanningWorld(const std::string& yaml_text, const std::string& name);
  const WorldConfig& config() const { return config_; }
  const CleanupHierarchy& hierarchy() const { return *hierarchy_; }
  WorldState start() const { return initial_state(config_.map); }
  /// Creates the planner of a world-config ID (amdp, nh, base).
  PluginPtr<Planner> planner(const std::string& id);
  /// Any plugin by name with explicit parameters.
  PluginPtr<Planner> planner_plugin(const std::string& plugin,
                                    const std::map<std::string, ParameterValue>& parameters);
  Goal bind(Level level, const std::string& label) const;
  PluginLoader& loader() { return loader_; }

 private:
  PluginContext context();

  PluginLoader loader_;
  WorldConfig config_;
  std::unique_ptr<CleanupHierarchy> hierarchy_;
};

/// Fewest primitives that make `goal` hold from `start` (breadth-first over L0); -1 if none.
int shortest_plan_length(const TaskHierarchy& hierarchy, const Goal& goal, const WorldState& start);
/// The same for many goals with one breadth-first search: element i is goal i's length or -1.
std::vector<int> shortest_plan_lengths(const TaskHierarchy& hierarchy,
                                       const std::vector<Goal>& goals, const WorldState& start);

/// Every cell of the map that is not a wall, row by row.
std::vector<std::pair<int, int>> free_cells(const CleanupHierarchy& hierarchy);

/// Every grounded region goal of a one-block map: at L2 each agent and block room and each
/// agent-room x block-room conjunction; at L1 the same over rooms and doors (but for the
/// agent and the chair in one door cell, which no state satisfies).
std::vector<Goal> every_region_goal(const WorldMap& map);

/// Empty if replaying `plan` from `start` with the exact dynamics matches every expected state
/// and ends in a goal state; else what went wrong.
std::string check_plan(const TaskHierarchy& hierarchy, const Goal& goal, const WorldState& start,
                       const Plan& plan);

}  // namespace strata::planner_test
