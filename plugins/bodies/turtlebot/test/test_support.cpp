#include "test_support.hpp"

#include <sstream>
#include <stdexcept>

namespace strata::turtlebot::test {

WorldMap classic_map(double cell_size_m) {
  WorldMap map;
  map.name = "classic";
  map.width = 9;
  map.height = 9;
  map.cell_size_m = cell_size_m;
  map.rooms = {RoomSpec{"room0", "red", Rect{4, 0, 0, 8}, {}},
               RoomSpec{"room1", "green", Rect{8, 0, 4, 4}, {}},
               RoomSpec{"room2", "blue", Rect{8, 4, 4, 8}, {}}};
  map.doors = {DoorSpec{"door0", Rect{4, 6, 4, 6}, false},
               DoorSpec{"door1", Rect{4, 2, 4, 2}, false}};
  map.blocks = {BlockSpec{"block0", "chair", "red", 2, 2}};
  map.agent = AgentSpec{"agent0", 6, 6, Facing::kSouth};
  return map;
}

WorldMap open_room(int size, double cell_size_m) {
  WorldMap map;
  map.name = "open";
  map.width = size;
  map.height = size;
  map.cell_size_m = cell_size_m;
  map.rooms = {RoomSpec{"room0", "yellow", Rect{size - 1, 0, 0, size - 1}, {}}};
  map.agent = AgentSpec{"agent0", size / 2, size / 2, Facing::kEast};
  return map;
}

LoadedBody load_turtlebot(const std::map<std::string, ParameterValue>& parameters) {
  LoadedBody loaded;
  loaded.loader = std::make_unique<PluginLoader>();
  PluginContext context;
  context.instance_id = "turtlebot";
  loaded.body =
      loaded.loader->instantiate_as<Body>(PluginKind::kBody, "turtlebot", parameters, context);
  return loaded;
}

std::string run_primitives(Body& body, const std::vector<PrimitiveAction>& actions) {
  for (std::size_t index = 0; index < actions.size(); ++index) {
    const BodyStepResult result = body.execute(actions[index]);
    if (!result.ok())
      return "step " + std::to_string(index) + " (" + to_string(actions[index]) +
             "): " + result.failure.detail;
  }
  return {};
}

std::vector<PrimitiveAction> primitives_of(const std::string& text) {
  std::vector<PrimitiveAction> actions;
  std::istringstream words(text);
  std::string word;
  while (words >> word) {
    for (const char letter : word) {
      switch (letter) {
        case 'F': actions.push_back(PrimitiveAction::kForward); break;
        case 'B': actions.push_back(PrimitiveAction::kBackward); break;
        case 'L': actions.push_back(PrimitiveAction::kTurnLeft); break;
        case 'R': actions.push_back(PrimitiveAction::kTurnRight); break;
        default:
          throw std::invalid_argument(std::string("primitives_of: unknown letter ") + letter);
      }
    }
  }
  return actions;
}

}  // namespace strata::turtlebot::test
