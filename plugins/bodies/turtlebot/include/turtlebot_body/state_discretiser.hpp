#pragma once
/// @file
/// Continuous -> discrete: the cell under a point, the cardinal facing of a heading, and the
/// whole WorldState of the robot and the blocks.

#include <optional>
#include <string>
#include <vector>

#include "strata/body.hpp"
#include "strata/world.hpp"

namespace strata::turtlebot {

/// Heading (yaw from east) of a cardinal facing: east 0, north pi/2, west pi, south -pi/2.
double yaw_of(Facing facing);

/// The cardinal facing within `tolerance_rad` of `yaw_rad`, or nullopt ("not cardinal").
std::optional<Facing> cardinal_of(double yaw_rad, double tolerance_rad);

/// Cell index of a coordinate: floor(metres / cell size).
int cell_of(double metres, double cell_size_m);

/// Centre of cell (x, y): ((x + 0.5) cell, (y + 0.5) cell), heading of `facing`.
BodyPose cell_centre_pose(int x, int y, Facing facing, double cell_size_m);

struct Discretisation {
  WorldState state;
  std::string problem;  ///< empty when the continuous state maps cleanly
};

/// Maps the robot pose and block positions onto the map's cells. A problem is reported (and
/// the closest reading still returned) when the heading is not cardinal or something is off
/// the grid.
Discretisation discretise(const BodyPose& robot, const std::vector<BodyPose>& blocks,
                          const WorldMap& map, double cardinal_tolerance_rad);

}  // namespace strata::turtlebot
