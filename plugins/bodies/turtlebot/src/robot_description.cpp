#include "turtlebot_body/robot_description.hpp"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <mutex>
#include <sstream>

#include "strata/input_file.hpp"
#include "urdf_shape_checks.hpp"

namespace strata::turtlebot {

namespace {

// urdfdom reports why a file is invalid only through console_bridge; collect those lines so
// the exception can say it.
class CollectingOutputHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN)
      messages_ += (messages_.empty() ? "" : "; ") + text;
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) any_error_ = true;
  }
  const std::string& messages() const { return messages_; }
  bool any_error() const { return any_error_; }

 private:
  std::string messages_;
  bool any_error_ = false;
};

std::mutex& console_bridge_mutex() {
  static std::mutex mutex;
  return mutex;
}

urdf::ModelInterfaceSharedPtr parse_urdf_text(const std::string& xml, std::string* messages) {
  const std::lock_guard<std::mutex> lock(console_bridge_mutex());
  CollectingOutputHandler handler;
  console_bridge::OutputHandler* const previous = console_bridge::getOutputHandler();
  console_bridge::useOutputHandler(&handler);
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(xml);
  } catch (const std::exception& error) {
    console_bridge::useOutputHandler(previous);
    *messages = error.what();
    return nullptr;
  }
  console_bridge::useOutputHandler(previous);
  *messages = handler.messages();
  // urdfdom logs an error and still returns a model when an element fails to parse (a mass
  // "heavy" or "nan" becomes an <inertial> of zeros): an error is a refusal.
  if (handler.any_error()) return nullptr;
  return model;
}

std::string number_text(double value) {
  std::ostringstream text;
  text << value;
  return text.str();
}

Eigen::Isometry3d to_isometry(const urdf::Pose& pose) {
  double qx = 0, qy = 0, qz = 0, qw = 1;
  pose.rotation.getQuaternion(qx, qy, qz, qw);
  Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();
  transform.linear() = Eigen::Quaterniond(qw, qx, qy, qz).normalized().toRotationMatrix();
  transform.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return transform;
}

// Mass properties of one body while its links are being merged.
struct MassAccumulator {
  struct Part {
    double mass;
    Eigen::Vector3d com;      // in the reference link frame
    Eigen::Matrix3d inertia;  // about the part's COM, axes of the reference link frame
  };
  std::vector<Part> parts;
};

class DescriptionBuilder {
 public:
  explicit DescriptionBuilder(std::string name) : name_(std::move(name)) {}

  RobotDescription build(const urdf::ModelInterface& model) {
    RobotDescription description;
    description.name = model.getName();
    const urdf::LinkConstSharedPtr root = model.getRoot();
    if (!root) fail("the URDF has no root link");
    new_body(root->name, -1, nullptr, Eigen::Isometry3d::Identity());
    visit(*root, 0, Eigen::Isometry3d::Identity());
    for (std::size_t index = 0; index < bodies_.size(); ++index) finish_body(index);
    description.bodies = std::move(bodies_);
    return description;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const { throw UrdfError(name_ + ": " + what); }

  void new_body(const std::string& link, int parent, const urdf::Joint* joint,
                const Eigen::Isometry3d& parent_link_to_joint) {
    RigidBodyDescription body;
    body.reference_link = link;
    body.parent = parent;
    if (joint != nullptr) {
      body.joint = joint->name;
      body.parent_link_to_joint = parent_link_to_joint;
      const Eigen::Vector3d axis(joint->axis.x, joint->axis.y, joint->axis.z);
      if (axis.norm() < 1e-9) fail("joint '" + joint->name + "' has a zero axis");
      body.joint_axis = axis.normalized();
      switch (joint->type) {
        case urdf::Joint::CONTINUOUS: body.joint_type = JointType::kContinuous; break;
        case urdf::Joint::REVOLUTE: body.joint_type = JointType::kRevolute; break;
        case urdf::Joint::PRISMATIC: body.joint_type = JointType::kPrismatic; break;
        default: fail("joint '" + joint->name + "' has an unsupported type");
      }
      if (body.joint_type != JointType::kContinuous) {
        if (!joint->limits) fail("joint '" + joint->name + "' needs <limit lower upper>");
        body.lower_limit = joint->limits->lower;
        body.upper_limit = joint->limits->upper;
        if (body.lower_limit > body.upper_limit) {
          fail("joint '" + joint->name + "': lower limit " + std::to_string(body.lower_limit) +
               " is above the upper limit " + std::to_string(body.upper_limit));
        }
      }
    }
    bodies_.push_back(std::move(body));
    accumulators_.emplace_back();
  }

  // Adds `link` (at `body_link_to_link` in its body's reference frame) and walks its children.
  void visit(const urdf::Link& link, int body_index, const Eigen::Isometry3d& body_link_to_link) {
    add_link(link, body_index, body_link_to_link);
    for (const urdf::LinkSharedPtr& child : link.child_links) {
      const urdf::JointSharedPtr& joint = child->parent_joint;
      if (!joint) fail("link '" + child->name + "' has no parent joint");
      const Eigen::Isometry3d link_to_child = to_isometry(joint->parent_to_joint_origin_transform);
      switch (joint->type) {
        case urdf::Joint::FIXED:
          visit(*child, body_index, body_link_to_link * link_to_child);
          break;
        case urdf::Joint::CONTINUOUS:
        case urdf::Joint::REVOLUTE:
        case urdf::Joint::PRISMATIC: {
          new_body(child->name, body_index, joint.get(), body_link_to_link * link_to_child);
          visit(*child, static_cast<int>(bodies_.size()) - 1, Eigen::Isometry3d::Identity());
          break;
        }
        case urdf::Joint::FLOATING:
          fail("joint '" + joint->name + "' is floating; only the root may float");
        case urdf::Joint::PLANAR:
          fail("joint '" + joint->name + "' is planar, which is not supported");
        default: fail("joint '" + joint->name + "' has an unknown type");
      }
    }
  }

  void add_link(const urdf::Link& link, int body_index,
                const Eigen::Isometry3d& body_link_to_link) {
    RigidBodyDescription& body = bodies_[body_index];
    if (body.links.empty() || body.links.back() != link.name) body.links.push_back(link.name);
    if (link.inertial) {
      const urdf::Inertial& inertial = *link.inertial;
      // A written <inertial> with mass 0 is a mistake, not a massless link (leave it out for
      // that): accepting it lets a robot with a weightless base drive, and drift, later.
      if (!std::isfinite(inertial.mass) || !(inertial.mass > 0.0)) {
        fail("link '" + link.name + "': <mass value> is " + number_text(inertial.mass) +
             " (expected a positive, finite mass in kg; leave <inertial> out for a massless "
             "link)");
      }
      const std::pair<const char*, double> moments[] = {
          {"ixx", inertial.ixx}, {"ixy", inertial.ixy}, {"ixz", inertial.ixz},
          {"iyy", inertial.iyy}, {"iyz", inertial.iyz}, {"izz", inertial.izz}};
      for (const auto& [key, value] : moments) {
        if (!std::isfinite(value)) {
          fail("link '" + link.name + "': <inertia " + key + "> is " + number_text(value) +
               " (expected a finite number in kg m^2)");
        }
      }
      Eigen::Matrix3d inertia;
      inertia << inertial.ixx, inertial.ixy, inertial.ixz, inertial.ixy, inertial.iyy, inertial.iyz,
          inertial.ixz, inertial.iyz, inertial.izz;
      check_inertia(link.name, inertia);
      const Eigen::Isometry3d body_link_to_inertial =
          body_link_to_link * to_isometry(inertial.origin);
      const Eigen::Matrix3d rotation = body_link_to_inertial.linear();
      accumulators_[body_index].parts.push_back({inertial.mass, body_link_to_inertial.translation(),
                                                 rotation * inertia * rotation.transpose()});
    }
    for (const urdf::CollisionSharedPtr& collision : link.collision_array) {
      if (!collision || !collision->geometry)
        fail("link '" + link.name + "' has a collision without geometry");
      CollisionSolid solid;
      solid.link = link.name;
      solid.com_to_solid =
          body_link_to_link * to_isometry(collision->origin);  // made relative later
      const urdf::Geometry& geometry = *collision->geometry;
      switch (geometry.type) {
        case urdf::Geometry::BOX: {
          const auto& box = static_cast<const urdf::Box&>(geometry);
          solid.kind = CollisionSolid::Kind::kBox;
          solid.box_size = Eigen::Vector3d(box.dim.x, box.dim.y, box.dim.z);
          if (solid.box_size.minCoeff() <= 0.0)
            fail("link '" + link.name + "': box size must be positive");
          break;
        }
        case urdf::Geometry::CYLINDER: {
          const auto& cylinder = static_cast<const urdf::Cylinder&>(geometry);
          solid.kind = CollisionSolid::Kind::kCylinder;
          solid.radius_m = cylinder.radius;
          solid.length_m = cylinder.length;
          if (solid.radius_m <= 0.0 || solid.length_m <= 0.0) {
            fail("link '" + link.name + "': cylinder radius and length must be positive");
          }
          break;
        }
        case urdf::Geometry::SPHERE: {
          solid.kind = CollisionSolid::Kind::kSphere;
          solid.radius_m = static_cast<const urdf::Sphere&>(geometry).radius;
          if (solid.radius_m <= 0.0)
            fail("link '" + link.name + "': sphere radius must be positive");
          break;
        }
        case urdf::Geometry::MESH: {
          const auto& mesh = static_cast<const urdf::Mesh&>(geometry);
          fail("link '" + link.name + "': mesh collision geometry ('" + mesh.filename +
               "') is not supported; use box, cylinder or sphere");
        }
        default: fail("link '" + link.name + "' has an unknown collision geometry");
      }
      body.solids.push_back(solid);
    }
  }

  void check_inertia(const std::string& link, const Eigen::Matrix3d& inertia) const {
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(inertia);
    const Eigen::Vector3d moments = solver.eigenvalues();
    const bool positive = moments.minCoeff() > 0.0;
    // A real body's principal moments obey the triangle inequality (a + b >= c).
    const bool physical = moments(0) + moments(1) >= moments(2) * (1.0 - 1e-6);
    if (!positive || !physical) {
      std::ostringstream text;
      text << "link '" << link << "' has a non-physical inertia (principal moments " << moments(0)
           << ", " << moments(1) << ", " << moments(2) << "; expected all positive and a + b >= c)";
      fail(text.str());
    }
  }

  void finish_body(std::size_t index) {
    RigidBodyDescription& body = bodies_[index];
    const std::vector<MassAccumulator::Part>& parts = accumulators_[index].parts;
    double mass = 0.0;
    Eigen::Vector3d weighted = Eigen::Vector3d::Zero();
    for (const auto& part : parts) {
      mass += part.mass;
      weighted += part.mass * part.com;
    }
    if (!(mass > 0.0)) {
      if (index == 0) {
        fail("the root body (link '" + body.reference_link +
             "' and the links fixed to it) has no mass; a floating robot needs mass");
      }
      fail("link '" + body.reference_link + "' (moved by joint '" + body.joint +
           "') has mass 0; a moving link needs a positive <inertial> mass and inertia");
    }
    const Eigen::Vector3d com = weighted / mass;
    Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
    for (const auto& part : parts) {
      const Eigen::Vector3d offset = part.com - com;
      inertia += part.inertia + part.mass * (offset.squaredNorm() * Eigen::Matrix3d::Identity() -
                                             offset * offset.transpose());
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(inertia);
    Eigen::Matrix3d axes = solver.eigenvectors();
    // Keep the principal frame close to the link frame when the tensor is already diagonal.
    if ((inertia - Eigen::Matrix3d(inertia.diagonal().asDiagonal())).norm() <
        1e-12 * inertia.norm()) {
      axes = Eigen::Matrix3d::Identity();
    } else if (axes.determinant() < 0.0) {
      axes.col(2) = -axes.col(2);
    }
    const Eigen::Vector3d moments = (axes.transpose() * inertia * axes).diagonal();
    if (moments.minCoeff() <= 0.0) {
      fail("body of link '" + body.reference_link + "' has a zero principal inertia");
    }
    body.mass_kg = mass;
    body.principal_inertia = moments;
    body.link_to_com = Eigen::Isometry3d::Identity();
    body.link_to_com.linear() = axes;
    body.link_to_com.translation() = com;
    const Eigen::Isometry3d com_to_link = body.link_to_com.inverse();
    for (CollisionSolid& solid : body.solids) solid.com_to_solid = com_to_link * solid.com_to_solid;
  }

  std::string name_;
  std::vector<RigidBodyDescription> bodies_;
  std::vector<MassAccumulator> accumulators_;
};

}  // namespace

double RobotDescription::total_mass_kg() const {
  double total = 0.0;
  for (const auto& body : bodies) total += body.mass_kg;
  return total;
}

int RobotDescription::body_of_joint(const std::string& joint) const {
  for (std::size_t index = 1; index < bodies.size(); ++index) {
    if (bodies[index].joint == joint) return static_cast<int>(index);
  }
  throw UrdfError(file.string() + ": no movable joint named '" + joint + "'");
}

int RobotDescription::body_of_link(const std::string& link) const {
  for (std::size_t index = 0; index < bodies.size(); ++index) {
    for (const std::string& name : bodies[index].links) {
      if (name == link) return static_cast<int>(index);
    }
  }
  throw UrdfError(file.string() + ": no link named '" + link + "'");
}

RobotDescription parse_robot_description(const std::string& urdf_xml, const std::string& name) {
  if (urdf_xml.find_first_not_of(" \t\r\n") == std::string::npos) {
    throw UrdfError(name + ": the URDF is empty (expected a <robot> description)");
  }
  check_xml_shape(urdf_xml, name);
  check_joint_tree(urdf_xml, name);
  std::string messages;
  const urdf::ModelInterfaceSharedPtr model = parse_urdf_text(urdf_xml, &messages);
  if (!model) {
    throw UrdfError(name + ": not a valid URDF" + (messages.empty() ? "" : ": " + messages));
  }
  RobotDescription description = DescriptionBuilder(name).build(*model);
  description.file = name;
  return description;
}

RobotDescription load_robot_description(const std::filesystem::path& urdf_file) {
  std::string text;
  try {
    text = read_bounded_file(urdf_file, kMaxUrdfFileBytes, "URDF file");
  } catch (const InputFileError& error) {
    throw UrdfError(error.what());
  }
  return parse_robot_description(text, urdf_file.string());
}

}  // namespace strata::turtlebot
