// Per-cell tables of a Cleanup World map (see cleanup_geometry.hpp).
#include "cleanup_geometry.hpp"

#include <algorithm>

namespace strata::cleanup {

Geometry Geometry::build(const WorldMap& map) {
  Geometry geometry;
  geometry.width = map.width;
  geometry.height = map.height;
  geometry.num_rooms = static_cast<int>(map.rooms.size());
  geometry.num_doors = static_cast<int>(map.doors.size());
  const int cells = geometry.num_cells();
  // Walls: the spec's "boundary of the reference room and in no door". With room interiors
  // disjoint from other rooms (checked), that is every cell neither strictly inside a room nor
  // in a door; cells outside every room are walls too (there is nothing to stand on).
  geometry.wall.assign(cells, 1);
  geometry.region.assign(cells, -1);
  for (int y = 0; y < map.height; ++y) {
    for (int x = 0; x < map.width; ++x) {
      const int cell = geometry.cell(x, y);
      for (int r = 0; r < geometry.num_rooms; ++r) {
        if (map.rooms[r].bounds.strictly_contains(x, y)) {
          geometry.region[cell] = static_cast<std::int16_t>(r);
          break;
        }
      }
      if (geometry.region[cell] < 0) {
        for (int d = 0; d < geometry.num_doors; ++d) {
          if (map.doors[d].bounds.contains(x, y)) {
            geometry.region[cell] = static_cast<std::int16_t>(geometry.num_rooms + d);
            break;
          }
        }
      }
      geometry.wall[cell] = geometry.region[cell] < 0 ? 1 : 0;
    }
  }
  geometry.neighbour.assign(static_cast<std::size_t>(cells) * kNumDirections, -1);
  for (int y = 0; y < map.height; ++y) {
    for (int x = 0; x < map.width; ++x) {
      for (int direction = 0; direction < kNumDirections; ++direction) {
        int dx = 0;
        int dy = 0;
        facing_delta(static_cast<Facing>(direction), &dx, &dy);
        if (!geometry.is_wall(x + dx, y + dy)) {
          geometry.neighbour[geometry.cell(x, y) * kNumDirections + direction] =
              geometry.cell(x + dx, y + dy);
        }
      }
    }
  }
  // A door connects to the rooms whose rectangles (boundary included) hold one of its cells.
  geometry.doors_of_room.assign(geometry.num_rooms, {});
  geometry.rooms_of_door.assign(geometry.num_doors, {});
  for (int d = 0; d < geometry.num_doors; ++d) {
    const Rect& door = map.doors[d].bounds;
    for (int r = 0; r < geometry.num_rooms; ++r) {
      const Rect& room = map.rooms[r].bounds;
      const bool touches = door.left <= room.right && room.left <= door.right &&
                           door.bottom <= room.top && room.bottom <= door.top;
      if (touches) {
        geometry.doors_of_room[r].push_back(d);
        geometry.rooms_of_door[d].push_back(r);
      }
    }
  }
  geometry.rooms_next_to_room.assign(geometry.num_rooms, {});
  for (int r = 0; r < geometry.num_rooms; ++r) {
    std::vector<int>& next = geometry.rooms_next_to_room[r];
    for (const int d : geometry.doors_of_room[r]) {
      for (const int other : geometry.rooms_of_door[d]) {
        if (other != r && std::find(next.begin(), next.end(), other) == next.end()) {
          next.push_back(other);
        }
      }
    }
    std::sort(next.begin(), next.end());
  }
  return geometry;
}

int room_for_region(const Geometry& geometry, int region_id, int preferred_room) {
  if (geometry.region_is_room(region_id)) return region_id;
  const std::vector<int>& rooms = geometry.rooms_of_door[region_id - geometry.num_rooms];
  for (const int room : rooms) {
    if (room == preferred_room) return room;
  }
  return rooms.empty() ? 0 : rooms.front();
}

}  // namespace strata::cleanup
