#pragma once
/// @file
/// The static description of a Cleanup World map and its dynamic state.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "strata/export.hpp"

namespace strata {

/// Cardinal directions; x grows east, y grows north.
enum class Facing : std::uint8_t { kNorth = 0, kSouth = 1, kEast = 2, kWest = 3 };

STRATA_EXPORT std::string to_string(Facing facing);
STRATA_EXPORT std::optional<Facing> parse_facing(const std::string& text);
/// Unit step (dx, dy) of a facing.
STRATA_EXPORT void facing_delta(Facing facing, int* dx, int* dy);

/// Inclusive cell rectangle in the spec's convention (top >= bottom, right >= left).
struct Rect {
  int top = 0;
  int left = 0;
  int bottom = 0;
  int right = 0;
  bool contains(int x, int y) const { return x >= left && x <= right && y >= bottom && y <= top; }
  bool strictly_contains(int x, int y) const {
    return x > left && x < right && y > bottom && y < top;
  }
  bool operator==(const Rect&) const = default;
};

struct RoomSpec {
  std::string name;    ///< e.g. "room0"
  std::string colour;  ///< e.g. "red"; the lifted attribute is "roomIsRed"
  Rect bounds;
  /// Other colour words people use for this room (e.g. the paper's red room was shown pink).
  std::vector<std::string> also_called;
};

struct DoorSpec {
  std::string name;  ///< e.g. "door0"
  Rect bounds;
  bool locked = false;
};

struct BlockSpec {
  std::string name;    ///< e.g. "block0"
  std::string shape;   ///< e.g. "chair"
  std::string colour;  ///< e.g. "red"
  int x = 0;
  int y = 0;
};

struct AgentSpec {
  std::string name = "agent0";
  int x = 0;
  int y = 0;
  Facing facing = Facing::kSouth;
};

/// Everything about a map that does not change while the robot acts.
struct WorldMap {
  std::string name;
  int width = 0;   ///< cells along x
  int height = 0;  ///< cells along y
  double cell_size_m = 1.0;
  std::vector<RoomSpec> rooms;
  std::vector<DoorSpec> doors;
  std::vector<BlockSpec> blocks;  ///< initial block cells are here
  AgentSpec agent;                ///< initial agent pose is here
};

struct AgentState {
  int x = 0;
  int y = 0;
  Facing facing = Facing::kSouth;
  bool operator==(const AgentState&) const = default;
};

struct BlockState {
  int x = 0;
  int y = 0;
  bool operator==(const BlockState&) const = default;
};

/// The discrete (L0) state: the agent and every block, in WorldMap::blocks order.
struct WorldState {
  AgentState agent;
  std::vector<BlockState> blocks;
  bool operator==(const WorldState&) const = default;
};

/// The start state a map describes.
STRATA_EXPORT WorldState initial_state(const WorldMap& map);
/// "agent (6,6) S; block0 (2,2)".
STRATA_EXPORT std::string to_string(const WorldState& state);

}  // namespace strata
