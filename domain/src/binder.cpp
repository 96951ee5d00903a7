// Binding lifted goals (roomIsBlue) to a world's rooms (room2), and lifting them back.
#include "strata/domain/binder.hpp"

#include <cctype>
#include <string>
#include <vector>

namespace strata {
namespace {

constexpr const char* kAttributePrefix = "roomIs";

std::string lower(const std::string& text) {
  std::string out;
  for (const char c : text) out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::string rooms_with_colours(const WorldMap& map) {
  std::string text;
  for (const RoomSpec& room : map.rooms) {
    text += (text.empty() ? "" : ", ") + room.name + " " + room.colour;
  }
  return text.empty() ? "no rooms" : text;
}

std::string region_names(const WorldMap& map) {
  std::string text;
  for (const RoomSpec& room : map.rooms) text += (text.empty() ? "" : ", ") + room.name;
  for (const DoorSpec& door : map.doors) text += (text.empty() ? "" : ", ") + door.name;
  return text.empty() ? "none" : text;
}

bool is_attribute(const std::string& region) {
  return region.size() > 6 && region.compare(0, 6, kAttributePrefix) == 0;
}

// The spec's walkable rule: strictly inside a room or in a door, inside the grid.
bool walkable(const WorldMap& map, int x, int y) {
  if (x < 0 || y < 0 || x >= map.width || y >= map.height) return false;
  for (const DoorSpec& door : map.doors) {
    if (door.bounds.contains(x, y)) return true;
  }
  for (const RoomSpec& room : map.rooms) {
    if (room.bounds.strictly_contains(x, y)) return true;
  }
  return false;
}

std::string bind_region(const GoalAtom& atom, Level level, const WorldMap& map) {
  const bool doors_allowed = level == Level::kL1;
  if (is_attribute(atom.region)) {
    const std::string colour = lower(atom.region.substr(6));
    std::vector<std::string> matches;
    for (const RoomSpec& room : map.rooms) {
      if (lower(room.colour) == colour) matches.push_back(room.name);
    }
    if (matches.size() == 1) return matches.front();
    if (matches.empty()) {
      throw BindError("unknown attribute: no room of world '" + map.name + "' matches " +
                      atom.region + " (its rooms: " + rooms_with_colours(map) + ")");
    }
    std::string list;
    for (std::size_t i = 0; i < matches.size(); ++i) {
      list += (i == 0 ? "" : (i + 1 == matches.size() ? " and " : ", ")) + matches[i];
    }
    throw BindError("ambiguous: " + atom.region + " matches " + list + " in world '" + map.name +
                    "'");
  }
  for (const RoomSpec& room : map.rooms) {
    if (room.name == atom.region) return room.name;
  }
  for (const DoorSpec& door : map.doors) {
    if (door.name != atom.region) continue;
    if (!doors_allowed) {
      throw BindError("'" + door.name + "' is a door, but " + to_string(atom.predicate) + " at " +
                      to_string(level) + " needs a room (rooms: " + rooms_with_colours(map) + ")");
    }
    return door.name;
  }
  throw BindError("unknown region '" + atom.region + "' in world '" + map.name + "' (it has " +
                  region_names(map) + "; lifted rooms are written roomIs<Colour>, colours: " +
                  rooms_with_colours(map) + ")");
}

void check_object(const GoalAtom& atom, const WorldMap& map) {
  const bool agent_atom =
      atom.predicate == Predicate::kAgentInRoom || atom.predicate == Predicate::kAgentInRegion;
  if (agent_atom) {
    if (atom.object != map.agent.name) {
      throw BindError("unknown agent '" + atom.object + "' in world '" + map.name +
                      "' (its agent is '" + map.agent.name + "')");
    }
    return;
  }
  for (const BlockSpec& block : map.blocks) {
    if (block.name == atom.object) return;
  }
  std::string blocks;
  for (const BlockSpec& block : map.blocks) {
    blocks +=
        (blocks.empty() ? "" : ", ") + block.name + " (" + block.colour + " " + block.shape + ")";
  }
  throw BindError("unknown block '" + atom.object + "' in world '" + map.name +
                  "' (its blocks: " + (blocks.empty() ? "none" : blocks) + ")");
}

}  // namespace

Goal bind_goal(const Goal& lifted, const WorldMap& map, const WorldState& start) {
  if (lifted.atoms.empty()) throw BindError("goal '" + to_string(lifted) + "' has no atoms");
  Goal grounded = lifted;
  for (GoalAtom& atom : grounded.atoms) {
    if (atom.predicate == Predicate::kGoDirection) {
      int dx = 0;
      int dy = 0;
      facing_delta(atom.direction, &dx, &dy);
      const int x = start.agent.x;
      const int y = start.agent.y;
      // Into a wall (or off the grid) the command means "turn to face it": the start cell.
      atom.target_cell =
          walkable(map, x + dx, y + dy) ? std::make_pair(x + dx, y + dy) : std::make_pair(x, y);
      continue;
    }
    check_object(atom, map);
    atom.region = bind_region(atom, lifted.level, map);
  }
  return grounded;
}

Goal lift_goal(const Goal& grounded, const WorldMap& map) {
  Goal lifted = grounded;
  for (GoalAtom& atom : lifted.atoms) {
    atom.target_cell.reset();
    const RoomSpec* named = nullptr;
    for (const RoomSpec& room : map.rooms) {
      if (room.name == atom.region) named = &room;
    }
    if (named == nullptr || named->colour.empty()) continue;
    int same_colour = 0;
    for (const RoomSpec& room : map.rooms)
      same_colour += lower(room.colour) == lower(named->colour);
    if (same_colour != 1) continue;  // not expressible by attribute; keep the name
    std::string colour = named->colour;
    colour[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(colour[0])));
    atom.region = kAttributePrefix + colour;
  }
  return lifted;
}

}  // namespace strata
