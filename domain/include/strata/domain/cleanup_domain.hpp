#pragma once
/// @file
/// The Cleanup World OO-MDP and its 3-level hierarchy (L0 cells, L1 rooms+doors, L2 rooms),
/// built from any rectangle-room map and a body's action set.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "strata/action.hpp"
#include "strata/export.hpp"
#include "strata/goal.hpp"
#include "strata/hierarchy.hpp"
#include "strata/world.hpp"

namespace strata {

/// A region of the L1 abstraction: a room (index into map.rooms) or a door (into map.doors).
struct Region {
  enum class Kind { kRoom, kDoor } kind = Kind::kRoom;
  int index = -1;
  bool operator==(const Region&) const = default;
};

/// The Cleanup World hierarchy (spec cleanup-domain.md).
///
/// - L0 keys pack the agent cell, facing and every block cell; L1 keys each tracked object's
///   region (rooms first, then doors); L2 keys each tracked object's room.
/// - Tracked objects of an L1/L2 MDP: the agent and the blocks its goal names, and at L1 any
///   block standing in a door. The other blocks keep their start regions and get no actions, so
///   abstract states stay small in maps with many blocks; L0 still moves around (or pushes)
///   every block cell by cell, and state_name() lists the tracked objects only.
/// - L2 abstraction of objects standing in a door: the agent counts as in the connected room it
///   faces (else the first connected room by index); a block counts as in the agent's L2 room
///   when that room is connected to the door (else the first connected room).
/// - Action layouts: L1 agentToDoor(d), agentToRoom(r), blockToDoor(b, d), blockToRoom(b, r);
///   L2 agentToRoom(r), blockToRoom(b, r) (see action_name()).
/// - subtask_goal() returns a goal at the MDP's own level (e.g. L1 agentToDoor(door0) ->
///   "L1 agentInRegion agent0 door0"), to be solved with make_mdp(level - 1, goal, ...).
/// - Level MDPs share the hierarchy's immutable data and may outlive it.
class STRATA_EXPORT CleanupHierarchy : public TaskHierarchy {
 public:
  /// Throws std::invalid_argument naming the problem if the map is inconsistent (objects
  /// outside the grid or in walls, overlapping blocks, a door on no room boundary, ...).
  CleanupHierarchy(WorldMap map, ActionSet action_set);
  ~CleanupHierarchy() override;

  const WorldMap& map() const override;
  ActionSet action_set() const override;
  std::unique_ptr<LevelMdp> make_mdp(Level level, const Goal& goal, const WorldState& start,
                                     Heuristic heuristic) const override;
  /// At L0: states where the agent or a block is in another L1 region than at `start` (and the
  /// goal fails) end the subtask with value 0. At L1 and L2 the same as make_mdp.
  std::unique_ptr<LevelMdp> make_subtask_mdp(Level level, const Goal& goal, const WorldState& start,
                                             Heuristic heuristic) const override;
  Goal subtask_goal(const LevelMdp& mdp, StateKey state, int action) const override;
  bool holds(const Goal& goal, const WorldState& state) const override;
  WorldState step(const WorldState& state, PrimitiveAction action) const override;

  /// L0 wall test (the spec's rule: boundary of the reference room and in no door).
  bool is_wall(int x, int y) const;
  /// The room strictly containing the cell, else the door containing it (L1 region).
  std::optional<Region> region_of(int x, int y) const;
  /// The L2 region (room) of a cell: its L1 region if a room, else nullopt (in a door).
  std::optional<int> room_of(int x, int y) const;
  /// Doors connected to a room and rooms connected to a door (touching rectangles).
  const std::vector<int>& doors_of_room(int room) const;
  const std::vector<int>& rooms_of_door(int door) const;
  /// Name of a region ("room2", "door0").
  std::string region_name(const Region& region) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace strata
