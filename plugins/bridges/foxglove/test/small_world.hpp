#pragma once
// The 5 x 5 one-room world the live-view and recording tests stream.

#include "strata/world.hpp"

namespace strata::foxglove_test {

inline WorldMap small_map() {
  WorldMap map;
  map.name = "small";
  map.width = 5;
  map.height = 5;
  map.cell_size_m = 0.5;
  map.rooms = {{"room0", "red", Rect{4, 0, 0, 4}, {}}};
  map.blocks = {{"block0", "chair", "blue", 2, 2}};
  map.agent = {"agent0", 1, 1, Facing::kNorth};
  return map;
}

}  // namespace strata::foxglove_test
