#pragma once
/// @file
/// Generated buildings: a ROWS x COLS grid of rooms, 4 x 4 free cells each, one door in the
/// middle of every shared wall, the agent and the blocks starting in and near the corner room.

#include <string>

#include "strata/export.hpp"

namespace strata {

struct BuildingOptions {
  int rows = 2;    ///< rooms along y, 1..20
  int cols = 2;    ///< rooms along x, 1..20
  int blocks = 1;  ///< 0..3
};

/// Free cells along one side of a generated room.
inline constexpr int kBuildingRoomCells = 4;

/// The world file (YAML) of a building: rooms room<i> (row-major from the bottom-left corner)
/// with distinct colours, doors door<j>, blocks block<b> (chair, basket, lamp), agent0 at (1,1)
/// facing north, and the planners amdp, nh and base. Throws std::invalid_argument naming the
/// option that is out of range.
STRATA_EXPORT std::string building_world_yaml(const BuildingOptions& options);

/// The room a block starts in: block b sits in room b (row-major), or room 0 on a smaller map.
STRATA_EXPORT int building_block_room(const BuildingOptions& options, int block);

}  // namespace strata
