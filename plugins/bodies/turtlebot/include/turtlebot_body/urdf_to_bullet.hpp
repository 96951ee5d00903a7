#pragma once
/// @file
/// Builds a Bullet btMultiBody (Featherstone) from a RobotDescription: one multibody link per
/// movable joint, compound collision shapes in the COM principal frames, velocity motors.

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <btBulletDynamicsCommon.h>

#include <memory>
#include <vector>

#include "turtlebot_body/robot_description.hpp"

namespace strata::turtlebot {

/// Friction per body (index as in RobotDescription::bodies) and the collision filter group.
struct BulletRobotOptions {
  std::vector<double> friction_of_body;
  int user_index = 0;  ///< stored on every collider, to recognise the robot in contacts
};

/// A robot living in a btMultiBodyDynamicsWorld; removes itself from the world on destruction.
class BulletRobot {
 public:
  /// Adds the robot to `world` with its root link frame at `root_link_pose`.
  BulletRobot(const RobotDescription& description, const BulletRobotOptions& options,
              btMultiBodyDynamicsWorld* world, const btTransform& root_link_pose);
  ~BulletRobot();
  BulletRobot(const BulletRobot&) = delete;
  BulletRobot& operator=(const BulletRobot&) = delete;

  /// World pose of the root link frame (not its COM frame).
  btTransform root_link_pose() const;
  /// Joint position / rate of the joint that moves body `body_index` (>= 1).
  double joint_position(int body_index) const;
  double joint_velocity(int body_index) const;
  /// A velocity motor on the joint of `body_index`; target 0 until set.
  void add_velocity_motor(int body_index);
  /// Sets a motor's target rate and its torque limit (applied as torque * dt per step).
  void set_motor(int body_index, double rate, double max_torque, double dt);
  /// True if the collision object belongs to this robot.
  bool owns(const btCollisionObject* object) const;
  btMultiBody& multibody() { return *multibody_; }

 private:
  btMultiBodyDynamicsWorld* world_;
  std::vector<btTransform> com_of_link_frame_;  // per body: reference link frame -> COM frame
  std::unique_ptr<btMultiBody> multibody_;
  std::vector<std::unique_ptr<btCollisionShape>> shapes_;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders_;
  std::vector<std::unique_ptr<btMultiBodyJointMotor>> motors_;
  std::vector<int> motor_of_body_;  // index into motors_, -1 = none
};

}  // namespace strata::turtlebot
