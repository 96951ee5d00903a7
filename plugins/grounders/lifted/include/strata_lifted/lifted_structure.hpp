#pragma once
// A goal in lifted structure, the network's targets: template (a move, agent, block, agent +
// block) and each region as a mention slot (<r1>...) or a literal region name of the training
// world (for commands that never say the room, e.g. a route told in steps).

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "strata/grounder.hpp"
#include "strata_lifted/lifted_network.hpp"
#include "strata_lifted/mentions.hpp"

namespace strata::lifted {

enum Template : int {
  kGoNorth = 0,
  kGoSouth = 1,
  kGoEast = 2,
  kGoWest = 3,
  kAgentOnly = 4,
  kBlockOnly = 5,
  kAgentAndBlock = 6,
};
inline constexpr int kTemplates = 7;

/// Region classes: kMaxSlots mention slots, then the literal region names.
class RegionClasses {
 public:
  void add_literal(const std::string& name);
  int size() const { return kMaxSlots + static_cast<int>(literals_.size()); }
  /// The class of a region of `map` (room index or door name) for a lifted text.
  int class_of_room(int room, const LiftedText& text, const WorldMap& map) const;
  std::optional<int> literal_class(const std::string& name) const;
  const std::vector<std::string>& literals() const { return literals_; }

 private:
  std::vector<std::string> literals_;
};

/// The joint head's classes: the lifted structures (level, template, agent region class, block
/// region class; kNoTarget where a goal has none) that occur in training, in order of first use.
class JointClasses {
 public:
  using Structure = std::array<int, kFactoredHeads>;
  /// The class of the structure of `targets` (its factored heads), added when new.
  int add(const std::array<int, kHeads>& targets);
  std::optional<int> find(const Structure& structure) const;
  int size() const { return static_cast<int>(structures_.size()); }
  const std::vector<Structure>& structures() const { return structures_; }

 private:
  std::vector<Structure> structures_;
};

/// The network targets of one example said in `world` (the joint head's left kNoTarget); nullopt
/// when its goal has no lifted structure here (e.g. two blocks, or a region the world lacks).
std::optional<std::array<int, kHeads>> targets_of(const TrainingExample& example,
                                                  const LiftedText& text,
                                                  const GroundingWorld& world,
                                                  const RegionClasses& regions);

/// The rooms (indices into map.rooms) each door of `map` joins, in map order.
std::vector<std::vector<int>> door_rooms(const WorldMap& map);


/// What a literal region of the training world ("room0", "door1": where a route told without
/// naming a room led) depends on: the room names, the rooms each door joins and the room the
/// robot stands in. Equal signatures mean the literals name the same places.
std::string layout_signature(const GroundingWorld& world);

/// A training world's region name for a lifted region ("roomIsRed" -> "room0"); empty if none.
std::string region_name(const std::string& lifted_region, const WorldMap& map);

}  // namespace strata::lifted
