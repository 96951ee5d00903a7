// Lifted structures of goals (see lifted_structure.hpp).
#include "strata_lifted/lifted_structure.hpp"

#include <algorithm>
#include <cctype>

#include "strata/goal.hpp"

namespace strata::lifted {

void RegionClasses::add_literal(const std::string& name) {
  if (std::find(literals_.begin(), literals_.end(), name) == literals_.end())
    literals_.push_back(name);
}

std::optional<int> RegionClasses::literal_class(const std::string& name) const {
  const auto found = std::find(literals_.begin(), literals_.end(), name);
  if (found == literals_.end()) return std::nullopt;
  return kMaxSlots + static_cast<int>(found - literals_.begin());
}

int RegionClasses::class_of_room(int room, const LiftedText& text, const WorldMap& map) const {
  const auto slot = std::find(text.slot_rooms.begin(), text.slot_rooms.end(), room);
  const int index = static_cast<int>(slot - text.slot_rooms.begin());
  if (slot != text.slot_rooms.end() && index < kMaxSlots) return index;
  return literal_class(map.rooms[room].name).value_or(kNoTarget);
}

int JointClasses::add(const std::array<int, kHeads>& targets) {
  const Structure structure{targets[0], targets[1], targets[2], targets[3]};
  if (const std::optional<int> known = find(structure)) return *known;
  structures_.push_back(structure);
  return size() - 1;
}

std::optional<int> JointClasses::find(const Structure& structure) const {
  const auto found = std::find(structures_.begin(), structures_.end(), structure);
  if (found == structures_.end()) return std::nullopt;
  return static_cast<int>(found - structures_.begin());
}

std::string region_name(const std::string& lifted_region, const WorldMap& map) {
  if (lifted_region.rfind("roomIs", 0) == 0 && lifted_region.size() > 6) {
    std::string colour = lifted_region.substr(6);
    for (char& c : colour) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    for (const RoomSpec& room : map.rooms) {
      std::string own = room.colour;
      for (char& c : own) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      if (own == colour) return room.name;
    }
    return {};
  }
  for (const RoomSpec& room : map.rooms)
    if (room.name == lifted_region) return room.name;
  for (const DoorSpec& door : map.doors)
    if (door.name == lifted_region) return door.name;
  return {};
}

std::vector<std::vector<int>> door_rooms(const WorldMap& map) {
  std::vector<std::vector<int>> joined;
  for (const DoorSpec& door : map.doors) {
    std::vector<int> rooms;
    for (int r = 0; r < static_cast<int>(map.rooms.size()); ++r) {
      const Rect& bounds = map.rooms[r].bounds;
      if (bounds.contains(door.bounds.left, door.bounds.bottom)) rooms.push_back(r);
    }
    joined.push_back(std::move(rooms));
  }
  return joined;
}

std::string layout_signature(const GroundingWorld& world) {
  const WorldMap& map = world.map;
  std::string signature = "rooms";
  for (const RoomSpec& room : map.rooms) signature += " " + room.name;
  const std::vector<std::vector<int>> joined = door_rooms(map);
  for (std::size_t d = 0; d < map.doors.size(); ++d) {
    signature += "; " + map.doors[d].name + ":";
    for (const int r : joined[d]) signature += " " + map.rooms[r].name;
  }
  const int agent_room = room_at(map, world.state.agent.x, world.state.agent.y);
  signature += "; agent in " + (agent_room >= 0 ? map.rooms[agent_room].name : std::string("-"));
  return signature;
}

std::optional<std::array<int, kHeads>> targets_of(const TrainingExample& example,
                                                  const LiftedText& text,
                                                  const GroundingWorld& world,
                                                  const RegionClasses& regions) {
  Goal goal;
  try {
    goal = parse_goal_label(example.level, example.label);
  } catch (const GoalSyntaxError&) {
    return std::nullopt;
  }
  std::array<int, kHeads> targets{static_cast<int>(example.level), kNoTarget, kNoTarget, kNoTarget,
                                  kNoTarget};
  bool agent = false;
  bool block = false;
  const auto region_class = [&](const std::string& lifted_region) {
    const std::string name = region_name(lifted_region, world.map);
    for (int r = 0; r < static_cast<int>(world.map.rooms.size()); ++r) {
      if (world.map.rooms[r].name == name) return regions.class_of_room(r, text, world.map);
    }
    return regions.literal_class(name).value_or(kNoTarget);
  };
  for (const GoalAtom& atom : goal.atoms) {
    if (atom.predicate == Predicate::kGoDirection) {
      if (goal.atoms.size() != 1) return std::nullopt;
      targets[kTemplateHead] = static_cast<int>(atom.direction);  // N, S, E, W = 0..3
      return targets;
    }
    const bool is_agent =
        atom.predicate == Predicate::kAgentInRoom || atom.predicate == Predicate::kAgentInRegion;
    if ((is_agent && agent) || (!is_agent && block)) return std::nullopt;  // one of each
    const int region = region_class(atom.region);
    if (region == kNoTarget) return std::nullopt;
    targets[is_agent ? kAgentRegionHead : kBlockRegionHead] = region;
    (is_agent ? agent : block) = true;
  }
  targets[kTemplateHead] = agent && block ? kAgentAndBlock : agent ? kAgentOnly : kBlockOnly;
  return targets;
}

}  // namespace strata::lifted
