#include "turtlebot_body/physics_world.hpp"

#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>

#include <cmath>
#include <set>

namespace strata::turtlebot {

namespace {

// Collision-object tags (user index): what a contact is between.
constexpr int kFloorTag = 1;
constexpr int kWallTag = 2;
constexpr int kRobotTag = 3;
constexpr int kFirstBlockTag = 100;
// Contacts closer than this count as touching.
constexpr double kTouchingDistanceM = 0.002;

BodyPose planar_pose(const btTransform& transform) {
  const btMatrix3x3& basis = transform.getBasis();
  return BodyPose{transform.getOrigin().x(), transform.getOrigin().y(),
                  std::atan2(basis[1][0], basis[0][0])};
}

}  // namespace

struct PhysicsWorld::Bullet {
  btDefaultCollisionConfiguration configuration;
  btCollisionDispatcher dispatcher{&configuration};
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  btMultiBodyDynamicsWorld world{&dispatcher, &broadphase, &solver, &configuration};
  std::unique_ptr<btStaticPlaneShape> floor_shape;
  std::unique_ptr<btBoxShape> wall_shape;
  std::unique_ptr<btBoxShape> block_shape;
  std::vector<std::unique_ptr<btCollisionObject>> statics;  // floor and walls
  std::vector<std::unique_ptr<btDefaultMotionState>> block_states;
  std::vector<std::unique_ptr<btRigidBody>> blocks;
};

std::vector<Cell> PhysicsWorld::wall_cells(const WorldMap& map) {
  std::set<Cell> walls;
  for (const RoomSpec& room : map.rooms) {
    const Rect& r = room.bounds;
    for (int x = r.left; x <= r.right; ++x) {
      walls.insert({x, r.bottom});
      walls.insert({x, r.top});
    }
    for (int y = r.bottom; y <= r.top; ++y) {
      walls.insert({r.left, y});
      walls.insert({r.right, y});
    }
  }
  for (const DoorSpec& door : map.doors) {
    for (int x = door.bounds.left; x <= door.bounds.right; ++x) {
      for (int y = door.bounds.bottom; y <= door.bounds.top; ++y) walls.erase({x, y});
    }
  }
  return {walls.begin(), walls.end()};
}

PhysicsWorld::PhysicsWorld(const WorldMap& map, const PhysicsWorldOptions& options)
    : map_(map),
      options_(options),
      dt_s_(1.0 / options.physics_hz),
      walls_(wall_cells(map)),
      bullet_(std::make_unique<Bullet>()) {
  btMultiBodyDynamicsWorld& world = bullet_->world;
  world.setGravity(btVector3(0, 0, -9.81));  // Bullet defaults to y-up
  // Two friction directions instead of the implicit cone: cheaper per contact, and in our
  // measurements the turns-in-place track the wheel kinematics more closely.
  world.getSolverInfo().m_solverMode |= SOLVER_DISABLE_IMPLICIT_CONE_FRICTION;
  const double cell = map.cell_size_m;

  bullet_->floor_shape = std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0);
  auto floor = std::make_unique<btCollisionObject>();
  floor->setCollisionShape(bullet_->floor_shape.get());
  floor->setFriction(options.floor_friction);
  floor->setUserIndex(kFloorTag);
  world.addCollisionObject(floor.get());
  bullet_->statics.push_back(std::move(floor));

  bullet_->wall_shape =
      std::make_unique<btBoxShape>(btVector3(0.5 * cell, 0.5 * cell, 0.5 * options.wall_height_m));
  bullet_->wall_shape->setMargin(0.002);
  for (const Cell& wall_cell : walls_) {
    auto wall = std::make_unique<btCollisionObject>();
    wall->setCollisionShape(bullet_->wall_shape.get());
    wall->setWorldTransform(
        btTransform(btQuaternion::getIdentity(),
                    btVector3((wall_cell.first + 0.5) * cell, (wall_cell.second + 0.5) * cell,
                              0.5 * options.wall_height_m)));
    wall->setFriction(options.wall_friction);
    wall->setUserIndex(kWallTag);
    world.addCollisionObject(wall.get());
    bullet_->statics.push_back(std::move(wall));
  }

  bullet_->block_shape = std::make_unique<btBoxShape>(btVector3(
      0.5 * options.block_size_m, 0.5 * options.block_size_m, 0.5 * options.block_height_m));
  bullet_->block_shape->setMargin(0.002);
  btVector3 block_inertia;
  bullet_->block_shape->calculateLocalInertia(options.block_mass_kg, block_inertia);
  for (std::size_t index = 0; index < map.blocks.size(); ++index) {
    const BlockSpec& spec = map.blocks[index];
    const btTransform start(
        btQuaternion::getIdentity(),
        btVector3((spec.x + 0.5) * cell, (spec.y + 0.5) * cell, 0.5 * options.block_height_m));
    bullet_->block_states.push_back(std::make_unique<btDefaultMotionState>(start));
    btRigidBody::btRigidBodyConstructionInfo info(options.block_mass_kg,
                                                  bullet_->block_states.back().get(),
                                                  bullet_->block_shape.get(), block_inertia);
    info.m_friction = options.block_friction;
    info.m_rollingFriction = 0.0;
    info.m_spinningFriction = 0.0;
    auto block = std::make_unique<btRigidBody>(info);
    block->setUserIndex(kFirstBlockTag + static_cast<int>(index));
    world.addRigidBody(block.get());
    bullet_->blocks.push_back(std::move(block));
  }
}

PhysicsWorld::~PhysicsWorld() {
  robot_.reset();
  for (auto& block : bullet_->blocks) bullet_->world.removeRigidBody(block.get());
  for (auto& object : bullet_->statics) bullet_->world.removeCollisionObject(object.get());
}

void PhysicsWorld::add_robot(const RobotDescription& description,
                             const std::vector<double>& friction_of_body, const BodyPose& pose) {
  BulletRobotOptions options;
  options.friction_of_body = friction_of_body;
  options.user_index = kRobotTag;
  const btTransform root(btQuaternion(btVector3(0, 0, 1), pose.yaw_rad),
                         btVector3(pose.x_m, pose.y_m, 0.0));
  robot_ = std::make_unique<BulletRobot>(description, options, &bullet_->world, root);
}

void PhysicsWorld::step() {
  // maxSubSteps 0: exactly one step of dt (Bullet's default would run at 60 Hz and interpolate).
  bullet_->world.stepSimulation(dt_s_, 0);
  time_s_ += dt_s_;
}

BodyPose PhysicsWorld::robot_pose() const {
  return planar_pose(robot_->root_link_pose());
}

std::vector<BodyPose> PhysicsWorld::block_poses() const {
  std::vector<BodyPose> poses;
  for (const auto& block : bullet_->blocks)
    poses.push_back(planar_pose(block->getWorldTransform()));
  return poses;
}

double PhysicsWorld::block_speed_mps(int block) const {
  return bullet_->blocks.at(block)->getLinearVelocity().length();
}

double PhysicsWorld::robot_speed_mps() const {
  return robot_->multibody().getBaseVel().length();
}

ContactSummary PhysicsWorld::contacts() const {
  ContactSummary summary;
  const std::size_t block_count = bullet_->blocks.size();
  summary.robot_touches_block.assign(block_count, false);
  summary.block_pressed_at.assign(block_count, std::nullopt);
  const double cell = map_.cell_size_m;
  const auto cell_of_object = [cell](const btCollisionObject* object) {
    const btVector3& origin = object->getWorldTransform().getOrigin();
    return Cell{static_cast<int>(std::floor(origin.x() / cell)),
                static_cast<int>(std::floor(origin.y() / cell))};
  };
  btDispatcher* dispatcher = bullet_->world.getDispatcher();
  for (int index = 0; index < dispatcher->getNumManifolds(); ++index) {
    const btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(index);
    bool touching = false;
    for (int point = 0; point < manifold->getNumContacts(); ++point) {
      if (manifold->getContactPoint(point).getDistance() < kTouchingDistanceM) touching = true;
    }
    if (!touching) continue;
    const btCollisionObject* a = manifold->getBody0();
    const btCollisionObject* b = manifold->getBody1();
    for (int pass = 0; pass < 2; ++pass, std::swap(a, b)) {
      const int tag_a = a->getUserIndex();
      const int tag_b = b->getUserIndex();
      if (tag_a == kRobotTag && tag_b == kWallTag) summary.robot_wall_cell = cell_of_object(b);
      if (tag_a == kRobotTag && tag_b >= kFirstBlockTag) {
        summary.robot_touches_block[tag_b - kFirstBlockTag] = true;
      }
      if (tag_a >= kFirstBlockTag && (tag_b == kWallTag || tag_b >= kFirstBlockTag)) {
        summary.block_pressed_at[tag_a - kFirstBlockTag] = cell_of_object(b);
      }
    }
  }
  return summary;
}

}  // namespace strata::turtlebot
