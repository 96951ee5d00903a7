// Consistency checks of a WorldMap (see cleanup_map_check.hpp).
#include "strata/domain/cleanup_map_check.hpp"

#include <cmath>
#include <functional>
#include <set>
#include <string>
#include <utility>

namespace strata::cleanup {
namespace {

std::string rect_text(const Rect& rect) {
  return "top " + std::to_string(rect.top) + ", left " + std::to_string(rect.left) + ", bottom " +
         std::to_string(rect.bottom) + ", right " + std::to_string(rect.right);
}

std::string cell_text(int x, int y) {
  return "(" + std::to_string(x) + "," + std::to_string(y) + ")";
}

bool rect_in_grid(const Rect& rect, const WorldMap& map) {
  return rect.left >= 0 && rect.bottom >= 0 && rect.right < map.width && rect.top < map.height;
}

bool rects_intersect(const Rect& a, const Rect& b) {
  return a.left <= b.right && b.left <= a.right && a.bottom <= b.top && b.bottom <= a.top;
}

// A room's interior as a rectangle (empty rooms are rejected before this is used).
Rect interior_of(const Rect& room) {
  return Rect{room.top - 1, room.left + 1, room.bottom + 1, room.right - 1};
}

bool in_any_door(const WorldMap& map, int x, int y) {
  for (const DoorSpec& door : map.doors) {
    if (door.bounds.contains(x, y)) return true;
  }
  return false;
}

bool strictly_in_any_room(const WorldMap& map, int x, int y) {
  for (const RoomSpec& room : map.rooms) {
    if (room.bounds.strictly_contains(x, y)) return true;
  }
  return false;
}

// Walkable = strictly inside a room or in a door (the hierarchy's rule, restated here so
// the checks do not depend on a built Geometry).
bool walkable(const WorldMap& map, int x, int y) {
  if (x < 0 || y < 0 || x >= map.width || y >= map.height) return false;
  return strictly_in_any_room(map, x, y) || in_any_door(map, x, y);
}

bool is_colour_word(const std::string& text) {
  if (text.empty() || text.size() > 32) return false;
  if (!((text[0] >= 'a' && text[0] <= 'z') || (text[0] >= 'A' && text[0] <= 'Z'))) return false;
  return is_identifier(text);
}

int bits_for(long long count) {
  int bits = 1;
  while ((1LL << bits) < count) ++bits;
  return bits;
}

// Index of the room whose interior holds (x, y), or -1.
int room_with_interior(const WorldMap& map, int x, int y) {
  for (std::size_t i = 0; i < map.rooms.size(); ++i) {
    if (map.rooms[i].bounds.strictly_contains(x, y)) return static_cast<int>(i);
  }
  return -1;
}

bool is_corner_of(const Rect& room, int x, int y) {
  return (x == room.left || x == room.right) && (y == room.bottom || y == room.top);
}

// The two rooms a door joins, or {-1, -1}: a door is a passage through a wall, so the cells
// just beyond its two ends (across x, or across y) must be inside two different rooms, the
// same two for every row (or column) of the door.
std::pair<int, int> rooms_joined_by(const WorldMap& map, const Rect& door) {
  const auto across = [&](bool along_x) -> std::pair<int, int> {
    std::pair<int, int> joined{-1, -1};
    const int first = along_x ? door.bottom : door.left;
    const int last = along_x ? door.top : door.right;
    for (int line = first; line <= last; ++line) {
      const int a = along_x ? room_with_interior(map, door.left - 1, line)
                            : room_with_interior(map, line, door.bottom - 1);
      const int b = along_x ? room_with_interior(map, door.right + 1, line)
                            : room_with_interior(map, line, door.top + 1);
      if (a < 0 || b < 0 || a == b) return {-1, -1};
      if (line != first && (a != joined.first || b != joined.second)) return {-1, -1};
      joined = {a, b};
    }
    return joined;
  };
  const std::pair<int, int> horizontal = across(true);
  return horizontal.first >= 0 ? horizontal : across(false);
}

// Doors on a corner or the outer wall, rooms sharing a colour, rooms no door leads to. Runs
// once rooms and doors are each well-formed.
void check_rooms_are_joined(const WorldMap& map, std::vector<MapProblem>* problems) {
  const auto add = [&](const std::string& section, int index, const std::string& message) {
    problems->push_back(MapProblem{section, index, message});
  };
  std::vector<int> doors_of_room(map.rooms.size(), 0);
  for (std::size_t i = 0; i < map.doors.size(); ++i) {
    const Rect& door = map.doors[i].bounds;
    std::string corner;
    for (const RoomSpec& room : map.rooms) {
      for (int y = door.bottom; y <= door.top && corner.empty(); ++y) {
        for (int x = door.left; x <= door.right && corner.empty(); ++x) {
          if (is_corner_of(room.bounds, x, y))
            corner = "cell " + cell_text(x, y) + " is a corner of room '" + room.name + "'";
        }
      }
    }
    const std::pair<int, int> joined = rooms_joined_by(map, door);
    if (!corner.empty()) {
      add("doors", static_cast<int>(i),
          corner + " (a door must sit in a wall between two rooms, not on a corner)");
    } else if (joined.first < 0) {
      add("doors", static_cast<int>(i),
          rect_text(door) +
              " does not join two rooms (expected a room's interior on both sides; a door in "
              "an outer wall leads nowhere)");
    } else {
      ++doors_of_room[joined.first];
      ++doors_of_room[joined.second];
    }
  }
  for (std::size_t i = 0; i < map.rooms.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (map.rooms[j].colour == map.rooms[i].colour) {
        add("rooms", static_cast<int>(i),
            "colour '" + map.rooms[i].colour + "' is also room '" + map.rooms[j].name +
                "''s (goals name rooms by colour, so each room needs its own colour)");
        break;
      }
    }
    if (map.rooms.size() > 1 && doors_of_room[i] == 0) {
      add("rooms", static_cast<int>(i),
          "no door joins this room to another (with more than one room, every room needs a "
          "door)");
    }
  }
}

// Adds a problem: (section, index or -1, message).
using ProblemSink = std::function<void(const std::string&, int, const std::string&)>;

// The blocks: count, names, colours, shapes, cells, and whether their state fits a key.
void check_blocks(const WorldMap& map, const ProblemSink& add, const ProblemSink& check_name) {
  if (static_cast<int>(map.blocks.size()) > kMaxBlocks) {
    add("blocks", -1,
        std::to_string(map.blocks.size()) + " blocks (at most " + std::to_string(kMaxBlocks) + ")");
  }
  for (std::size_t i = 0; i < map.blocks.size(); ++i) {
    const BlockSpec& block = map.blocks[i];
    const int index = static_cast<int>(i);
    check_name("blocks", index, block.name);
    if (!is_colour_word(block.colour)) {
      add("blocks", index,
          "colour '" + block.colour.substr(0, 64) + "' is not a colour word (e.g. red)");
    }
    if (!is_identifier(block.shape)) {
      add("blocks", index, "shape '" + block.shape.substr(0, 64) + "' is not a word (e.g. chair)");
    }
    if (!walkable(map, block.x, block.y)) {
      add("blocks", index,
          "cell " + cell_text(block.x, block.y) +
              " is a wall or outside the grid (expected a cell inside a room or a door)");
    } else if (block.x == map.agent.x && block.y == map.agent.y) {
      add("blocks", index, "cell " + cell_text(block.x, block.y) + " is the agent's cell");
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (map.blocks[j].x == block.x && map.blocks[j].y == block.y) {
        add("blocks", index,
            "cell " + cell_text(block.x, block.y) + " already holds block '" + map.blocks[j].name +
                "' (blocks may not overlap)");
      }
    }
  }
  const long long cells = static_cast<long long>(map.width) * map.height;
  const int state_bits = bits_for(cells) * (1 + static_cast<int>(map.blocks.size())) + 2;
  if (state_bits > 64) {
    add("blocks", -1,
        "the state of a " + std::to_string(map.width) + "x" + std::to_string(map.height) +
            " grid with " + std::to_string(map.blocks.size()) + " blocks needs " +
            std::to_string(state_bits) + " bits (a state key has 64)");
  }
}

}  // namespace

bool is_identifier(const std::string& text) {
  if (text.empty() || text.size() > 64) return false;
  for (const char c : text) {
    const bool ok =
        (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
    if (!ok) return false;
  }
  return true;
}

std::string describe(const MapProblem& problem, const WorldMap& map) {
  std::string where = problem.section;
  if (problem.index >= 0) {
    where += "[" + std::to_string(problem.index) + "]";
    std::string name;
    if (problem.section == "rooms" && problem.index < static_cast<int>(map.rooms.size())) {
      name = map.rooms[problem.index].name;
    } else if (problem.section == "doors" && problem.index < static_cast<int>(map.doors.size())) {
      name = map.doors[problem.index].name;
    } else if (problem.section == "blocks" && problem.index < static_cast<int>(map.blocks.size())) {
      name = map.blocks[problem.index].name;
    }
    if (!name.empty()) where += " (" + name + ")";
  }
  return where + ": " + problem.message;
}

std::vector<MapProblem> check_world_map(const WorldMap& map) {
  std::vector<MapProblem> problems;
  const auto add = [&](const std::string& section, int index, const std::string& message) {
    problems.push_back(MapProblem{section, index, message});
  };
  if (map.width < 1 || map.height < 1 || map.width > kMaxGridSide || map.height > kMaxGridSide) {
    add("grid", -1,
        "size " + std::to_string(map.width) + "x" + std::to_string(map.height) +
            " (expected width and height in [1, " + std::to_string(kMaxGridSide) + "])");
    return problems;  // every later check indexes the grid
  }
  if (!(map.cell_size_m > 0.0) || !std::isfinite(map.cell_size_m)) {
    add("grid", -1, "cell_size_m must be a positive number of metres");
  }

  std::set<std::string> names;
  const auto check_name = [&](const std::string& section, int index, const std::string& name) {
    if (!is_identifier(name)) {
      add(section, index,
          "name '" + name.substr(0, 64) + "' is not an identifier (letters, digits, _)");
    } else if (!names.insert(name).second) {
      add(section, index, "duplicate name '" + name + "' (names must be unique in a world)");
    }
  };

  if (map.rooms.empty()) add("rooms", -1, "a world needs at least one room");
  bool rooms_ok = true;
  for (std::size_t i = 0; i < map.rooms.size(); ++i) {
    const RoomSpec& room = map.rooms[i];
    const int index = static_cast<int>(i);
    check_name("rooms", index, room.name);
    if (!is_colour_word(room.colour)) {
      add("rooms", index,
          "colour '" + room.colour.substr(0, 64) + "' is not a colour word (e.g. red)");
    }
    const Rect& r = room.bounds;
    if (r.top < r.bottom || r.right < r.left) {
      add("rooms", index, rect_text(r) + ": expected top >= bottom and right >= left");
      rooms_ok = false;
    } else if (!rect_in_grid(r, map)) {
      add("rooms", index,
          rect_text(r) + " is outside the " + std::to_string(map.width) + "x" +
              std::to_string(map.height) + " grid");
      rooms_ok = false;
    } else if (r.top - r.bottom < 2 || r.right - r.left < 2) {
      add("rooms", index,
          rect_text(r) + " has no interior (its boundary is wall; expected at least 3x3)");
      rooms_ok = false;
    }
  }
  if (rooms_ok) {
    for (std::size_t i = 0; i < map.rooms.size(); ++i) {
      for (std::size_t j = 0; j < map.rooms.size(); ++j) {
        if (i != j && rects_intersect(interior_of(map.rooms[i].bounds), map.rooms[j].bounds)) {
          add("rooms", static_cast<int>(i),
              "interior overlaps room '" + map.rooms[j].name + "' (rooms may share walls only)");
          break;
        }
      }
    }
  }

  bool doors_ok = true;
  for (std::size_t i = 0; i < map.doors.size(); ++i) {
    const DoorSpec& door = map.doors[i];
    const int index = static_cast<int>(i);
    check_name("doors", index, door.name);
    const Rect& r = door.bounds;
    if (r.top < r.bottom || r.right < r.left) {
      add("doors", index, rect_text(r) + ": expected top >= bottom and right >= left");
      doors_ok = false;
      continue;
    }
    if (!rect_in_grid(r, map)) {
      add("doors", index, rect_text(r) + " is outside the grid");
      doors_ok = false;
      continue;
    }
    if (!rooms_ok) continue;
    bool door_ok = true;
    for (int y = r.bottom; y <= r.top && door_ok; ++y) {
      for (int x = r.left; x <= r.right && door_ok; ++x) {
        if (strictly_in_any_room(map, x, y)) {
          add("doors", index,
              "cell " + cell_text(x, y) + " is inside a room, not on a room boundary");
          door_ok = false;
          continue;
        }
        bool on_boundary = false;
        for (const RoomSpec& room : map.rooms)
          on_boundary = on_boundary || room.bounds.contains(x, y);
        if (!on_boundary) {
          add("doors", index, "cell " + cell_text(x, y) + " is not on any room's boundary");
          door_ok = false;
        }
      }
    }
    for (std::size_t j = 0; j < i && door_ok; ++j) {
      if (map.doors[j].bounds.top >= map.doors[j].bounds.bottom &&
          rects_intersect(r, map.doors[j].bounds)) {
        add("doors", index, "overlaps door '" + map.doors[j].name + "'");
        door_ok = false;
      }
    }
    doors_ok = doors_ok && door_ok;
  }
  if (rooms_ok && doors_ok) check_rooms_are_joined(map, &problems);

  check_name("agent", -1, map.agent.name);
  if (!rooms_ok) return problems;
  if (!walkable(map, map.agent.x, map.agent.y)) {
    add("agent", -1,
        "cell " + cell_text(map.agent.x, map.agent.y) +
            " is a wall or outside the grid (expected a cell inside a room or a door)");
  }
  check_blocks(map, add, check_name);
  return problems;
}

}  // namespace strata::cleanup
