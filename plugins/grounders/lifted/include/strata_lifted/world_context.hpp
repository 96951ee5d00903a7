#pragma once
// What the lifted grounder reads from a world's layout on every call, worked out once per world
// and model: whether the training world's literal regions mean the same places here, each
// region's literal class and lifted name, the rooms each door joins, and the goal grammars.

#include <array>
#include <string>
#include <vector>

#include "strata/goal_grammar.hpp"
#include "strata/grounder.hpp"
#include "strata_lifted/lifted_structure.hpp"

namespace strata::lifted {

/// The parts of a world a WorldContext is computed from (room names, colours and bounds, door
/// names and bounds, block names, the agent's name and cell). Worlds equal in these get equal
/// contexts; any other difference does not matter to one.
class WorldLayoutKey {
 public:
  static WorldLayoutKey of(const GroundingWorld& world);
  /// Whether `world` has this key, compared field by field without allocating.
  bool matches(const GroundingWorld& world) const;
  /// A world holding only the key's fields: the context is computed from it, so nothing else
  /// of the world can leak into a context another world reuses.
  GroundingWorld skeleton() const;

 private:
  struct Room {
    std::string name, colour;
    Rect bounds;
  };
  struct Door {
    std::string name;
    Rect bounds;
  };
  std::vector<Room> rooms_;
  std::vector<Door> doors_;
  std::vector<std::string> blocks_;
  std::string agent_;
  int agent_x_ = 0;
  int agent_y_ = 0;
};

/// The world regions a literal region class means (see WorldContext::literal_meanings).
struct LiteralMeaning {
  bool door = false;         ///< a door of the training world (a region at L1 only)
  std::vector<int> regions;  ///< where literals transfer: the regions of that name here
};

struct WorldContext {
  WorldLayoutKey key;
  /// The training world's literal regions name the same places here (layout_signature equal).
  bool literals = false;
  int agent_room = -1;                           ///< room_at the agent's cell
  std::vector<std::vector<int>> door_rooms;      ///< per door, the rooms it joins
  std::vector<int> room_class;                   ///< per room, its literal region class or -1
  std::vector<int> door_class;                   ///< per door, its literal region class or -1
  std::vector<int> door_literal_classes;         ///< the classes of the training world's doors
  std::vector<LiteralMeaning> literal_meanings;  ///< per literal class (class - kMaxSlots)
  std::vector<std::string> region_names;         ///< lifted names: rooms in map order, then doors
  std::vector<std::string> place_tokens;         ///< per room, its place token ("<@room0>")
  std::array<GoalGrammar, kNumLevels> grammars;  ///< agent and block names, no regions
};

/// The context of `world` for a model with these region classes, trained in a world of
/// layout_signature `training_layout`.
WorldContext make_world_context(const GroundingWorld& world, const RegionClasses& regions,
                                const std::string& training_layout);

}  // namespace strata::lifted
