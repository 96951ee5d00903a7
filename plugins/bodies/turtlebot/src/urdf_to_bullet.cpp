#include "turtlebot_body/urdf_to_bullet.hpp"

#include <stdexcept>

namespace strata::turtlebot {

namespace {

btTransform to_bullet(const Eigen::Isometry3d& transform) {
  const Eigen::Quaterniond rotation(transform.linear());
  const Eigen::Vector3d& origin = transform.translation();
  return btTransform(btQuaternion(rotation.x(), rotation.y(), rotation.z(), rotation.w()),
                     btVector3(origin.x(), origin.y(), origin.z()));
}

btVector3 to_bullet(const Eigen::Vector3d& vector) {
  return btVector3(vector.x(), vector.y(), vector.z());
}

// Thin solids get thin margins: Bullet's 4 cm default would round a 14 cm chassis visibly.
constexpr double kCollisionMargin = 0.001;

std::unique_ptr<btCollisionShape> make_solid_shape(const CollisionSolid& solid) {
  std::unique_ptr<btCollisionShape> shape;
  switch (solid.kind) {
    case CollisionSolid::Kind::kBox:
      shape = std::make_unique<btBoxShape>(to_bullet(solid.box_size * 0.5));
      break;
    case CollisionSolid::Kind::kCylinder:
      // URDF cylinders run along z; Bullet's default cylinder runs along y.
      shape = std::make_unique<btCylinderShapeZ>(
          btVector3(solid.radius_m, solid.radius_m, solid.length_m * 0.5));
      break;
    case CollisionSolid::Kind::kSphere:
      shape = std::make_unique<btSphereShape>(solid.radius_m);
      break;
  }
  if (solid.kind != CollisionSolid::Kind::kSphere) shape->setMargin(kCollisionMargin);
  return shape;
}

}  // namespace

BulletRobot::BulletRobot(const RobotDescription& description, const BulletRobotOptions& options,
                         btMultiBodyDynamicsWorld* world, const btTransform& root_link_pose)
    : world_(world) {
  const std::vector<RigidBodyDescription>& bodies = description.bodies;
  if (bodies.empty()) throw std::invalid_argument("robot description has no bodies");
  if (options.friction_of_body.size() != bodies.size()) {
    throw std::invalid_argument("friction_of_body must have one entry per body");
  }
  for (const auto& body : bodies) com_of_link_frame_.push_back(to_bullet(body.link_to_com));
  motor_of_body_.assign(bodies.size(), -1);

  const int link_count = static_cast<int>(bodies.size()) - 1;
  multibody_ = std::make_unique<btMultiBody>(link_count, bodies[0].mass_kg,
                                             to_bullet(bodies[0].principal_inertia),
                                             /*fixedBase=*/false, /*canSleep=*/false);
  multibody_->setBaseWorldTransform(root_link_pose * com_of_link_frame_[0]);
  for (int body_index = 1; body_index <= link_count; ++body_index) {
    const RigidBodyDescription& body = bodies[body_index];
    const RigidBodyDescription& parent = bodies[body.parent];
    // Joint frame in the parent's COM frame, and in this body's COM frame.
    const Eigen::Isometry3d joint_in_parent_com =
        parent.link_to_com.inverse() * body.parent_link_to_joint;
    const Eigen::Isometry3d joint_in_com = body.link_to_com.inverse();
    const Eigen::Matrix3d parent_to_this =
        joint_in_com.linear() * joint_in_parent_com.linear().transpose();
    const Eigen::Quaterniond rotation(parent_to_this);
    const btQuaternion rot_parent_to_this(rotation.x(), rotation.y(), rotation.z(), rotation.w());
    const btVector3 axis = to_bullet(joint_in_com.linear() * body.joint_axis);
    const btVector3 parent_com_to_pivot = to_bullet(joint_in_parent_com.translation());
    const btVector3 pivot_to_com = to_bullet(-joint_in_com.translation());
    const int link = body_index - 1;
    const int parent_link = body.parent - 1;
    if (body.joint_type == JointType::kPrismatic) {
      multibody_->setupPrismatic(link, body.mass_kg, to_bullet(body.principal_inertia), parent_link,
                                 rot_parent_to_this, axis, parent_com_to_pivot, pivot_to_com, true);
    } else {
      multibody_->setupRevolute(link, body.mass_kg, to_bullet(body.principal_inertia), parent_link,
                                rot_parent_to_this, axis, parent_com_to_pivot, pivot_to_com, true);
    }
  }
  multibody_->finalizeMultiDof();
  multibody_->setLinearDamping(0.0);
  multibody_->setAngularDamping(0.0);
  multibody_->setHasSelfCollision(false);
  world_->addMultiBody(multibody_.get());

  for (int body_index = 0; body_index <= link_count; ++body_index) {
    const RigidBodyDescription& body = bodies[body_index];
    if (body.solids.empty()) continue;
    auto compound = std::make_unique<btCompoundShape>();
    for (const CollisionSolid& solid : body.solids) {
      shapes_.push_back(make_solid_shape(solid));
      compound->addChildShape(to_bullet(solid.com_to_solid), shapes_.back().get());
    }
    auto collider = std::make_unique<btMultiBodyLinkCollider>(multibody_.get(), body_index - 1);
    collider->setCollisionShape(compound.get());
    collider->setFriction(options.friction_of_body[body_index]);
    collider->setRollingFriction(0.0);
    collider->setSpinningFriction(0.0);
    collider->setUserIndex(options.user_index);
    world_->addCollisionObject(collider.get(), btBroadphaseProxy::DefaultFilter,
                               btBroadphaseProxy::AllFilter);
    if (body_index == 0) {
      multibody_->setBaseCollider(collider.get());
    } else {
      multibody_->getLink(body_index - 1).m_collider = collider.get();
    }
    shapes_.push_back(std::move(compound));
    colliders_.push_back(std::move(collider));
  }
  btAlignedObjectArray<btQuaternion> world_to_local;
  btAlignedObjectArray<btVector3> local_origin;
  multibody_->forwardKinematics(world_to_local, local_origin);
  multibody_->updateCollisionObjectWorldTransforms(world_to_local, local_origin);
}

BulletRobot::~BulletRobot() {
  for (auto& motor : motors_) world_->removeMultiBodyConstraint(motor.get());
  for (auto& collider : colliders_) world_->removeCollisionObject(collider.get());
  world_->removeMultiBody(multibody_.get());
}

btTransform BulletRobot::root_link_pose() const {
  return multibody_->getBaseWorldTransform() * com_of_link_frame_[0].inverse();
}

double BulletRobot::joint_position(int body_index) const {
  return multibody_->getJointPos(body_index - 1);
}

double BulletRobot::joint_velocity(int body_index) const {
  return multibody_->getJointVel(body_index - 1);
}

void BulletRobot::add_velocity_motor(int body_index) {
  if (body_index < 1 || body_index >= static_cast<int>(motor_of_body_.size())) {
    throw std::invalid_argument("no joint moves body " + std::to_string(body_index));
  }
  if (motor_of_body_[body_index] >= 0) return;
  motors_.push_back(
      std::make_unique<btMultiBodyJointMotor>(multibody_.get(), body_index - 1, 0.0, 0.0));
  world_->addMultiBodyConstraint(motors_.back().get());
  motor_of_body_[body_index] = static_cast<int>(motors_.size()) - 1;
}

void BulletRobot::set_motor(int body_index, double rate, double max_torque, double dt) {
  btMultiBodyJointMotor& motor = *motors_.at(motor_of_body_.at(body_index));
  motor.setVelocityTarget(rate);
  motor.setMaxAppliedImpulse(max_torque * dt);
}

bool BulletRobot::owns(const btCollisionObject* object) const {
  for (const auto& collider : colliders_) {
    if (collider.get() == object) return true;
  }
  return false;
}

}  // namespace strata::turtlebot
