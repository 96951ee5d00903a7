#include "turtlebot_body/drive_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace strata::turtlebot {

namespace {

// Reference-link frames of every body in the root link frame, with all joints at zero.
std::vector<Eigen::Isometry3d> body_frames_at_zero(const RobotDescription& description) {
  std::vector<Eigen::Isometry3d> frames(description.bodies.size(), Eigen::Isometry3d::Identity());
  for (std::size_t index = 1; index < description.bodies.size(); ++index) {
    const RigidBodyDescription& body = description.bodies[index];
    frames[index] = frames[body.parent] * body.parent_link_to_joint;
  }
  return frames;
}

std::vector<Eigen::Vector3d> solid_corners(const CollisionSolid& solid) {
  Eigen::Vector3d half;
  switch (solid.kind) {
    case CollisionSolid::Kind::kBox: half = solid.box_size * 0.5; break;
    case CollisionSolid::Kind::kCylinder:
      half = Eigen::Vector3d(solid.radius_m, solid.radius_m, 0.5 * solid.length_m);
      break;
    case CollisionSolid::Kind::kSphere: half = Eigen::Vector3d::Constant(solid.radius_m); break;
  }
  std::vector<Eigen::Vector3d> corners;
  for (int sx = -1; sx <= 1; sx += 2) {
    for (int sy = -1; sy <= 1; sy += 2) {
      for (int sz = -1; sz <= 1; sz += 2)
        corners.emplace_back(sx * half.x(), sy * half.y(), sz * half.z());
    }
  }
  return corners;
}

}  // namespace

DriveGeometry derive_drive_geometry(const RobotDescription& description,
                                    const std::string& left_wheel_joint,
                                    const std::string& right_wheel_joint) {
  const std::string where = description.file.string();
  DriveGeometry geometry;
  geometry.left_wheel_body = description.body_of_joint(left_wheel_joint);
  geometry.right_wheel_body = description.body_of_joint(right_wheel_joint);
  const std::vector<Eigen::Isometry3d> frames = body_frames_at_zero(description);

  Eigen::Vector3d wheel_centres[2];
  double radii[2];
  double signs[2];
  const int wheel_bodies[2] = {geometry.left_wheel_body, geometry.right_wheel_body};
  for (int side = 0; side < 2; ++side) {
    const RigidBodyDescription& wheel = description.bodies[wheel_bodies[side]];
    if (wheel.joint_type != JointType::kContinuous && wheel.joint_type != JointType::kRevolute) {
      throw UrdfError(where + ": wheel joint '" + wheel.joint + "' must be continuous");
    }
    const auto cylinder = std::find_if(
        wheel.solids.begin(), wheel.solids.end(),
        [](const CollisionSolid& solid) { return solid.kind == CollisionSolid::Kind::kCylinder; });
    if (cylinder == wheel.solids.end()) {
      throw UrdfError(where + ": wheel link '" + wheel.reference_link +
                      "' has no cylinder collision");
    }
    radii[side] = cylinder->radius_m;
    wheel_centres[side] = frames[wheel_bodies[side]].translation();
    const Eigen::Vector3d axis = frames[wheel_bodies[side]].linear() * wheel.joint_axis;
    if (std::abs(axis.y()) < 0.99) {
      throw UrdfError(where + ": wheel joint '" + wheel.joint +
                      "' must turn about the robot's lateral (y) axis");
    }
    // Rolling without slip: the robot moves at r * rate * axis_y along x.
    signs[side] = axis.y() > 0.0 ? 1.0 : -1.0;
  }
  if (std::abs(radii[0] - radii[1]) > 1e-6) {
    throw UrdfError(where + ": the wheels have different radii (" + std::to_string(radii[0]) +
                    " and " + std::to_string(radii[1]) + " m)");
  }
  if (wheel_centres[0].y() <= wheel_centres[1].y()) {
    throw UrdfError(where + ": joint '" + left_wheel_joint +
                    "' is not on the robot's left (+y) of '" + right_wheel_joint + "'");
  }
  geometry.wheel_radius_m = radii[0];
  geometry.wheel_separation_m = wheel_centres[0].y() - wheel_centres[1].y();
  geometry.left_forward_sign = signs[0];
  geometry.right_forward_sign = signs[1];

  for (std::size_t index = 0; index < description.bodies.size(); ++index) {
    const RigidBodyDescription& body = description.bodies[index];
    for (const CollisionSolid& solid : body.solids) {
      const Eigen::Isometry3d solid_in_root = frames[index] * body.link_to_com * solid.com_to_solid;
      for (const Eigen::Vector3d& corner : solid_corners(solid)) {
        const Eigen::Vector3d point = solid_in_root * corner;
        geometry.front_extent_m = std::max(geometry.front_extent_m, point.x());
        geometry.rear_extent_m = std::max(geometry.rear_extent_m, -point.x());
        geometry.half_width_m = std::max(geometry.half_width_m, std::abs(point.y()));
        geometry.footprint_radius_m =
            std::max(geometry.footprint_radius_m, std::hypot(point.x(), point.y()));
      }
    }
  }
  return geometry;
}

}  // namespace strata::turtlebot
