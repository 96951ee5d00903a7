#pragma once
// Shared by the turtlebot tests: the paper's map and the body made through the real loader.

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "strata/body.hpp"
#include "strata/runtime/plugin_loader.hpp"

namespace strata::turtlebot::test {

/// The paper's 9x9 map (cleanup-domain.md section 1) with 1 ft cells.
WorldMap classic_map(double cell_size_m = 0.3048);

/// A single open room (walls on its border) of `size` x `size` cells, no doors, no blocks.
WorldMap open_room(int size, double cell_size_m = 0.3048);

/// A loader plus a turtlebot body made by it (the loader outlives the body).
struct LoadedBody {
  std::unique_ptr<PluginLoader> loader;
  PluginPtr<Body> body;
};
LoadedBody load_turtlebot(const std::map<std::string, ParameterValue>& parameters = {});

/// Runs primitives in order; stops at the first failure (returned, else empty).
std::string run_primitives(Body& body, const std::vector<PrimitiveAction>& actions);

/// Parses "F F L R B" (forward, backward, left, right).
std::vector<PrimitiveAction> primitives_of(const std::string& text);

}  // namespace strata::turtlebot::test
