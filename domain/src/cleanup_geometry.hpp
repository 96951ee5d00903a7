#pragma once
// Precomputed per-cell tables of a Cleanup World map: walls, L1 regions, neighbours, and the
// room-door adjacency. Built once per hierarchy and shared read-only by its level MDPs.

#include <cstdint>
#include <vector>

#include "strata/world.hpp"

namespace strata::cleanup {

/// Direction index = static_cast<int>(Facing): north, south, east, west.
inline constexpr int kNumDirections = 4;

inline int opposite_direction(int direction) {
  static constexpr int kOpposite[kNumDirections] = {1, 0, 3, 2};
  return kOpposite[direction];
}

struct Geometry {
  int width = 0;
  int height = 0;
  int num_rooms = 0;
  int num_doors = 0;
  /// Per cell: 1 when the agent and blocks cannot be there.
  std::vector<std::uint8_t> wall;
  /// Per cell: L1 region id (room r -> r, door d -> num_rooms + d), -1 on walls.
  std::vector<std::int16_t> region;
  /// Per cell and direction: the walkable neighbour cell, or -1 (wall or outside the grid).
  std::vector<std::int32_t> neighbour;
  std::vector<std::vector<int>> doors_of_room;
  std::vector<std::vector<int>> rooms_of_door;
  /// Rooms reachable from a room through one door (no duplicates, no self).
  std::vector<std::vector<int>> rooms_next_to_room;

  int num_cells() const { return width * height; }
  int num_regions() const { return num_rooms + num_doors; }
  int cell(int x, int y) const { return y * width + x; }
  int x_of(int cell) const { return cell % width; }
  int y_of(int cell) const { return cell / width; }
  bool in_grid(int x, int y) const { return x >= 0 && y >= 0 && x < width && y < height; }
  bool is_wall(int x, int y) const { return !in_grid(x, y) || wall[cell(x, y)] != 0; }
  bool region_is_room(int region_id) const { return region_id >= 0 && region_id < num_rooms; }
  int next(int cell_index, int direction) const {
    return neighbour[cell_index * kNumDirections + direction];
  }

  /// The map must have passed check_world_map.
  static Geometry build(const WorldMap& map);
};

/// The room an L1 region stands for at L2: a room is itself; a door maps to `preferred_room` if
/// connected, else to the first connected room (by room index).
int room_for_region(const Geometry& geometry, int region_id, int preferred_room);

}  // namespace strata::cleanup
