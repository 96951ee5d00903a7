#include "turtlebot_body/state_discretiser.hpp"

#include <cmath>
#include <sstream>

#include "turtlebot_body/odometry.hpp"

namespace strata::turtlebot {

double yaw_of(Facing facing) {
  switch (facing) {
    case Facing::kEast: return 0.0;
    case Facing::kNorth: return 0.5 * M_PI;
    case Facing::kWest: return M_PI;
    case Facing::kSouth: return -0.5 * M_PI;
  }
  return 0.0;
}

std::optional<Facing> cardinal_of(double yaw_rad, double tolerance_rad) {
  for (const Facing facing : {Facing::kEast, Facing::kNorth, Facing::kWest, Facing::kSouth}) {
    if (std::abs(wrap_angle(yaw_rad - yaw_of(facing))) <= tolerance_rad) return facing;
  }
  return std::nullopt;
}

int cell_of(double metres, double cell_size_m) {
  return static_cast<int>(std::floor(metres / cell_size_m));
}

BodyPose cell_centre_pose(int x, int y, Facing facing, double cell_size_m) {
  return BodyPose{(x + 0.5) * cell_size_m, (y + 0.5) * cell_size_m, yaw_of(facing)};
}

Discretisation discretise(const BodyPose& robot, const std::vector<BodyPose>& blocks,
                          const WorldMap& map, double cardinal_tolerance_rad) {
  Discretisation result;
  std::ostringstream problems;
  const auto on_grid = [&map](int x, int y) {
    return x >= 0 && y >= 0 && x < map.width && y < map.height;
  };
  result.state.agent.x = cell_of(robot.x_m, map.cell_size_m);
  result.state.agent.y = cell_of(robot.y_m, map.cell_size_m);
  const std::optional<Facing> facing = cardinal_of(robot.yaw_rad, cardinal_tolerance_rad);
  if (facing) {
    result.state.agent.facing = *facing;
  } else {
    // Report the nearest cardinal direction, and say it is not one.
    result.state.agent.facing = *cardinal_of(robot.yaw_rad, 0.25 * M_PI + 1e-9);
    problems << "robot heading " << robot.yaw_rad * 180.0 / M_PI << " deg is not cardinal (within "
             << cardinal_tolerance_rad * 180.0 / M_PI << " deg)";
  }
  if (!on_grid(result.state.agent.x, result.state.agent.y)) {
    problems << (problems.tellp() > 0 ? "; " : "") << "robot at (" << robot.x_m << ", " << robot.y_m
             << ") m is off the grid";
  }
  for (std::size_t index = 0; index < blocks.size(); ++index) {
    BlockState block{cell_of(blocks[index].x_m, map.cell_size_m),
                     cell_of(blocks[index].y_m, map.cell_size_m)};
    if (!on_grid(block.x, block.y)) {
      const std::string name =
          index < map.blocks.size() ? map.blocks[index].name : "block" + std::to_string(index);
      problems << (problems.tellp() > 0 ? "; " : "") << name << " at (" << blocks[index].x_m << ", "
               << blocks[index].y_m << ") m is off the grid";
    }
    result.state.blocks.push_back(block);
  }
  result.problem = problems.str();
  return result;
}

}  // namespace strata::turtlebot
