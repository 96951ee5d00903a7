#pragma once
/// @file
/// The Bullet world of a Cleanup map: floor, walls (room boundaries minus doors) as static
/// boxes, blocks as dynamic boxes, and the URDF robot; fixed-step stepping and contact queries.

#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "strata/body.hpp"
#include "strata/world.hpp"
#include "turtlebot_body/robot_description.hpp"
#include "turtlebot_body/urdf_to_bullet.hpp"

namespace strata::turtlebot {

struct PhysicsWorldOptions {
  double physics_hz = 240.0;
  double floor_friction = 1.0;
  double wall_friction = 0.5;
  double block_mass_kg = 0.3;
  double block_friction = 0.4;
  double block_size_m = 0.24;  ///< edge of the square block footprint
  double block_height_m = 0.20;
  double wall_height_m = 0.25;
};

using Cell = std::pair<int, int>;

/// Who touches whom after a step.
struct ContactSummary {
  std::optional<Cell> robot_wall_cell;    ///< a wall cell the robot touches
  std::vector<bool> robot_touches_block;  ///< per block
  std::vector<std::optional<Cell>>
      block_pressed_at;  ///< per block: wall cell or other block's cell
};

class PhysicsWorld {
 public:
  PhysicsWorld(const WorldMap& map, const PhysicsWorldOptions& options);
  ~PhysicsWorld();
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  /// The wall cells of a map: every room's boundary cells that are in no door.
  static std::vector<Cell> wall_cells(const WorldMap& map);

  /// Places the robot's root link frame on the floor at `pose`.
  void add_robot(const RobotDescription& description, const std::vector<double>& friction_of_body,
                 const BodyPose& pose);
  BulletRobot& robot() { return *robot_; }

  /// One fixed physics step.
  void step();
  double time_s() const { return time_s_; }
  double dt_s() const { return dt_s_; }

  /// Ground truth, projected onto the floor plane.
  BodyPose robot_pose() const;
  std::vector<BodyPose> block_poses() const;
  double block_speed_mps(int block) const;
  double robot_speed_mps() const;
  ContactSummary contacts() const;
  const std::vector<Cell>& walls() const { return walls_; }

 private:
  struct Bullet;
  WorldMap map_;
  PhysicsWorldOptions options_;
  double dt_s_;
  double time_s_ = 0.0;
  std::vector<Cell> walls_;
  std::unique_ptr<Bullet> bullet_;
  std::unique_ptr<BulletRobot> robot_;
};

}  // namespace strata::turtlebot
