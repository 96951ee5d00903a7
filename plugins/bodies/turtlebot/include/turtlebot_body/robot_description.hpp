#pragma once
/// @file
/// A URDF robot as rigid bodies: links joined by fixed joints merged, mass properties in each
/// body's COM principal frame, primitive collision solids. The input of the Bullet builder.

#include <Eigen/Geometry>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace strata::turtlebot {

/// A URDF that cannot be simulated; the message names the file and the link or joint.
class UrdfError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One collision solid, placed in its body's COM principal frame.
struct CollisionSolid {
  enum class Kind { kBox, kCylinder, kSphere };
  Kind kind = Kind::kBox;
  std::string link;  ///< the URDF link it came from
  Eigen::Isometry3d com_to_solid = Eigen::Isometry3d::Identity();
  Eigen::Vector3d box_size = Eigen::Vector3d::Zero();  ///< full edge lengths (box)
  double radius_m = 0.0;                               ///< cylinder, sphere
  double length_m = 0.0;  ///< cylinder, along the solid's z (URDF convention)
};

enum class JointType { kRevolute, kContinuous, kPrismatic };

/// A rigid body: one URDF link (its reference link) and every link fixed to it.
struct RigidBodyDescription {
  std::string reference_link;
  std::vector<std::string> links;  ///< reference link first, then the merged fixed links
  double mass_kg = 0.0;
  Eigen::Vector3d principal_inertia = Eigen::Vector3d::Zero();  ///< kg m^2, in the COM frame
  /// The COM principal frame in the reference link frame.
  Eigen::Isometry3d link_to_com = Eigen::Isometry3d::Identity();
  std::vector<CollisionSolid> solids;

  // The joint to the parent body (not for the root, body 0).
  int parent = -1;
  std::string joint;
  JointType joint_type = JointType::kContinuous;
  /// The joint frame (= this body's reference link frame at joint position 0) in the parent
  /// body's reference link frame.
  Eigen::Isometry3d parent_link_to_joint = Eigen::Isometry3d::Identity();
  Eigen::Vector3d joint_axis = Eigen::Vector3d::UnitZ();  ///< unit, in the joint frame
  double lower_limit = 0.0;                               ///< revolute / prismatic
  double upper_limit = 0.0;
};

struct RobotDescription {
  std::string name;
  std::filesystem::path file;
  /// Parents come before their children; bodies[0] is the root (a floating base).
  std::vector<RigidBodyDescription> bodies;

  double total_mass_kg() const;
  /// Index of the body moved by a joint; throws UrdfError naming the joint if there is none.
  int body_of_joint(const std::string& joint) const;
  /// Index of the body a link belongs to; throws UrdfError if there is none.
  int body_of_link(const std::string& link) const;
};

/// Parses and checks a URDF file. Throws UrdfError for a missing or unparsable file, a broken
/// joint tree, mesh (or no) geometry where a solid is needed, zero or negative masses,
/// non-physical inertias, and floating / planar joints.
RobotDescription load_robot_description(const std::filesystem::path& urdf_file);

/// Same from URDF text; `name` is used in messages in place of the file.
RobotDescription parse_robot_description(const std::string& urdf_xml, const std::string& name);

}  // namespace strata::turtlebot
