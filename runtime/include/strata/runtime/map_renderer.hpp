#pragma once
/// @file
/// Top-down pictures of a world and a run: rooms in their colours, walls, doors, blocks, the
/// agent's trajectory (OpenCV).

#include <filesystem>
#include <string>
#include <vector>

#include "strata/body.hpp"
#include "strata/export.hpp"
#include "strata/world.hpp"

namespace strata {

class CleanupHierarchy;

struct RenderOptions {
  int cell_px = 56;
  std::string title;  ///< drawn above the map, e.g. the goal
};

/// Writes a PNG of the map with the run: the start and final states, the agent's path through
/// `states` (cell centres) or, when given, the continuous `trajectory` (metres). Throws
/// std::runtime_error when the file cannot be written or OpenCV is not built in.
STRATA_EXPORT void render_run_png(const std::filesystem::path& file, const CleanupHierarchy& hierarchy,
                                  const std::vector<WorldState>& states, const std::vector<BodyPose>& trajectory,
                                  const RenderOptions& options);

/// An RGB colour for a colour name ("red", "blue", ... ; unknown names get grey).
STRATA_EXPORT void colour_of(const std::string& name, int* red, int* green, int* blue);

}  // namespace strata
