// The world a grounder grounds for, and the paper corpus's own world.
#include "strata/grounder.hpp"

namespace strata {

GroundingWorld grounding_world(const WorldMap& map) {
  return GroundingWorld{map, initial_state(map)};
}

// Kept equal to worlds/cleanup.yaml (a test compares them): the map the corpus describes.
GroundingWorld paper_grounding_world() {
  WorldMap map;
  map.name = "cleanup";
  map.width = 9;
  map.height = 9;
  map.cell_size_m = 0.3048;
  map.rooms = {RoomSpec{"room0", "red", Rect{4, 0, 0, 8}, {"pink", "orange"}},
               RoomSpec{"room1", "green", Rect{8, 0, 4, 4}, {}},
               RoomSpec{"room2", "blue", Rect{8, 4, 4, 8}, {"purple"}}};
  map.doors = {DoorSpec{"door0", Rect{4, 6, 4, 6}, false},
               DoorSpec{"door1", Rect{4, 2, 4, 2}, false}};
  map.blocks = {BlockSpec{"block0", "chair", "red", 2, 2}};
  map.agent = AgentSpec{"agent0", 6, 6, Facing::kSouth};
  return grounding_world(map);
}

std::vector<GroundedGoal> goals_of(const GroundingHypothesis& hypothesis) {
  std::vector<GroundedGoal> goals;
  goals.reserve(1 + hypothesis.then.size());
  goals.push_back(GroundedGoal{hypothesis.level, hypothesis.label});
  goals.insert(goals.end(), hypothesis.then.begin(), hypothesis.then.end());
  return goals;
}

}  // namespace strata
