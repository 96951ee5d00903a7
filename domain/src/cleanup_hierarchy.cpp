// CleanupHierarchy: the Cleanup World's three levels built from a map and an action set.
#include <stdexcept>

#include "cleanup_goal.hpp"
#include "cleanup_level_mdps.hpp"
#include "cleanup_state.hpp"
#include "strata/domain/cleanup_domain.hpp"
#include "strata/domain/cleanup_map_check.hpp"

namespace strata {

struct CleanupHierarchy::Impl {
  std::shared_ptr<cleanup::DomainData> data;
};

CleanupHierarchy::CleanupHierarchy(WorldMap map, ActionSet action_set)
    : impl_(std::make_unique<Impl>()) {
  const std::vector<cleanup::MapProblem> problems = cleanup::check_world_map(map);
  if (!problems.empty()) {
    std::string message =
        "world map '" + map.name + "' is inconsistent: " + cleanup::describe(problems.front(), map);
    if (problems.size() > 1) message += " (and " + std::to_string(problems.size() - 1) + " more)";
    throw std::invalid_argument(message);
  }
  auto data = std::make_shared<cleanup::DomainData>();
  data->map = std::move(map);
  data->action_set = action_set;
  data->geometry = cleanup::Geometry::build(data->map);
  cleanup::init_key_layout(data.get());
  cleanup::init_level_tables(data.get());
  impl_->data = std::move(data);
}

CleanupHierarchy::~CleanupHierarchy() = default;

const WorldMap& CleanupHierarchy::map() const {
  return impl_->data->map;
}

ActionSet CleanupHierarchy::action_set() const {
  return impl_->data->action_set;
}

std::unique_ptr<LevelMdp> CleanupHierarchy::make_mdp(Level level, const Goal& goal,
                                                     const WorldState& start,
                                                     Heuristic heuristic) const {
  return cleanup::make_level_mdp(impl_->data, level, goal, start, heuristic);
}

std::unique_ptr<LevelMdp> CleanupHierarchy::make_subtask_mdp(Level level, const Goal& goal,
                                                             const WorldState& start,
                                                             Heuristic heuristic) const {
  return cleanup::make_level_mdp(impl_->data, level, goal, start, heuristic,
                                 level == Level::kL0 ? cleanup::Termination::kGoalOrLeftStartRegion
                                                     : cleanup::Termination::kGoalOnly);
}

Goal CleanupHierarchy::subtask_goal(const LevelMdp& mdp, StateKey, int action) const {
  const auto* cleanup_mdp = dynamic_cast<const cleanup::CleanupLevelMdp*>(&mdp);
  if (cleanup_mdp == nullptr || &cleanup_mdp->data() != impl_->data.get()) {
    throw std::invalid_argument("subtask_goal: the MDP was not made by this hierarchy");
  }
  if (mdp.level() == Level::kL0) {
    throw std::invalid_argument("subtask_goal: L0 actions are primitives, they have no subtask");
  }
  const WorldMap& map = impl_->data->map;
  const cleanup::AbstractAction decoded =
      cleanup::decode_abstract_action(*impl_->data, mdp.level(), action);
  // The subtask must reach exactly the effect the abstract model predicts for the moved object;
  // the agent's region after a block move follows from the L0 push/pull dynamics.
  const auto make_atom = [](Predicate predicate, const std::string& object,
                            const std::string& region) {
    GoalAtom atom;
    atom.predicate = predicate;
    atom.object = object;
    atom.region = region;
    return atom;
  };
  GoalAtom atom;
  switch (decoded.kind) {
    case cleanup::AbstractAction::Kind::kAgentToDoor:
      atom = make_atom(Predicate::kAgentInRegion, map.agent.name, map.doors[decoded.target].name);
      break;
    case cleanup::AbstractAction::Kind::kAgentToRoom:
      atom = make_atom(Predicate::kAgentInRegion, map.agent.name, map.rooms[decoded.target].name);
      break;
    case cleanup::AbstractAction::Kind::kBlockToDoor:
      atom = make_atom(Predicate::kBlockInRegion, map.blocks[decoded.block].name,
                       map.doors[decoded.target].name);
      break;
    case cleanup::AbstractAction::Kind::kBlockToRoom:
      atom = make_atom(Predicate::kBlockInRegion, map.blocks[decoded.block].name,
                       map.rooms[decoded.target].name);
      break;
  }
  return Goal{mdp.level(), {atom}};
}

bool CleanupHierarchy::holds(const Goal& goal, const WorldState& state) const {
  const cleanup::ResolvedGoal resolved = cleanup::resolve_goal(*impl_->data, goal);
  return cleanup::holds_on_grid(impl_->data->geometry, resolved,
                                cleanup::grid_state_of(*impl_->data, state));
}

WorldState CleanupHierarchy::step(const WorldState& state, PrimitiveAction action) const {
  cleanup::GridState grid = cleanup::grid_state_of(*impl_->data, state);
  cleanup::apply_primitive(impl_->data->geometry, action, &grid);
  return cleanup::world_state_of(*impl_->data, grid);
}

bool CleanupHierarchy::is_wall(int x, int y) const {
  return impl_->data->geometry.is_wall(x, y);
}

std::optional<Region> CleanupHierarchy::region_of(int x, int y) const {
  const cleanup::Geometry& geometry = impl_->data->geometry;
  if (!geometry.in_grid(x, y)) return std::nullopt;
  const int id = geometry.region[geometry.cell(x, y)];
  if (id < 0) return std::nullopt;
  if (geometry.region_is_room(id)) return Region{Region::Kind::kRoom, id};
  return Region{Region::Kind::kDoor, id - geometry.num_rooms};
}

std::optional<int> CleanupHierarchy::room_of(int x, int y) const {
  const std::optional<Region> region = region_of(x, y);
  if (!region || region->kind != Region::Kind::kRoom) return std::nullopt;
  return region->index;
}

const std::vector<int>& CleanupHierarchy::doors_of_room(int room) const {
  return impl_->data->geometry.doors_of_room.at(room);
}

const std::vector<int>& CleanupHierarchy::rooms_of_door(int door) const {
  return impl_->data->geometry.rooms_of_door.at(door);
}

std::string CleanupHierarchy::region_name(const Region& region) const {
  const WorldMap& map = impl_->data->map;
  if (region.kind == Region::Kind::kRoom) return map.rooms.at(region.index).name;
  return map.doors.at(region.index).name;
}

}  // namespace strata
