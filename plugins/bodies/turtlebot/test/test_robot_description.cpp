// The URDF loader against the shipped file, and its refusals of bad URDFs.
#include <gtest/gtest.h>

#include <cmath>

#include "turtlebot_body/drive_geometry.hpp"
#include "turtlebot_body/robot_description.hpp"

namespace strata::turtlebot {
namespace {

const std::string kRobotDir = TURTLEBOT_TEST_ROBOT_DIR;
const std::string kUrdf = kRobotDir + "/turtlebot3_burger.urdf";

TEST(RobotDescription, ShippedUrdfHasTheBurgersMassesAndJoints) {
  const RobotDescription robot = load_robot_description(kUrdf);
  EXPECT_EQ(robot.name, "turtlebot3_burger");
  // Root body = base_footprint + base_link + caster + lidar (fixed joints merged); two wheels.
  ASSERT_EQ(robot.bodies.size(), 3u);
  const RigidBodyDescription& base = robot.bodies[0];
  EXPECT_EQ(base.reference_link, "base_footprint");
  EXPECT_NEAR(base.mass_kg, 0.8257 + 0.005 + 0.114, 1e-9);
  EXPECT_NEAR(robot.total_mass_kg(), 1.0017, 1e-9);
  for (const char* joint : {"wheel_left_joint", "wheel_right_joint"}) {
    const RigidBodyDescription& wheel = robot.bodies[robot.body_of_joint(joint)];
    EXPECT_EQ(wheel.joint_type, JointType::kContinuous) << joint;
    EXPECT_EQ(wheel.parent, 0) << joint;
    EXPECT_NEAR(wheel.mass_kg, 0.0285, 1e-12) << joint;
    // <axis xyz="0 0 1"> in a joint frame rolled by -90 deg about x: the robot's +y.
    EXPECT_NEAR(wheel.joint_axis.z(), 1.0, 1e-12) << joint;
    const Eigen::Vector3d axis_in_base = wheel.parent_link_to_joint.linear() * wheel.joint_axis;
    EXPECT_NEAR(axis_in_base.y(), 1.0, 1e-9) << joint;
    ASSERT_EQ(wheel.solids.size(), 1u);
    EXPECT_EQ(wheel.solids[0].kind, CollisionSolid::Kind::kCylinder);
    EXPECT_NEAR(wheel.solids[0].radius_m, 0.033, 1e-12);
    EXPECT_NEAR(wheel.solids[0].length_m, 0.018, 1e-12);
  }
  // The merged COM lies behind the axle (chassis at x = -0.032, caster at -0.081) and well
  // above the floor; inertias are positive.
  EXPECT_LT(base.link_to_com.translation().x(), -0.02);
  EXPECT_GT(base.link_to_com.translation().z(), 0.05);
  EXPECT_GT(base.principal_inertia.minCoeff(), 1e-4);
  EXPECT_EQ(base.solids.size(), 3u);  // chassis box, caster sphere, lidar cylinder
}

TEST(RobotDescription, DriveGeometryMatchesTheBurgerSpec) {
  const RobotDescription robot = load_robot_description(kUrdf);
  const DriveGeometry geometry =
      derive_drive_geometry(robot, "wheel_left_joint", "wheel_right_joint");
  EXPECT_NEAR(geometry.wheel_radius_m, 0.033, 1e-9);
  EXPECT_NEAR(geometry.wheel_separation_m, 0.160, 1e-9);
  EXPECT_EQ(geometry.left_forward_sign, 1.0);
  EXPECT_EQ(geometry.right_forward_sign, 1.0);
  EXPECT_NEAR(geometry.front_extent_m, 0.038, 1e-6);  // chassis box front
  EXPECT_NEAR(geometry.rear_extent_m, 0.102, 1e-6);
  EXPECT_NEAR(geometry.half_width_m, 0.089, 1e-6);  // wheel outer faces
  EXPECT_THROW(derive_drive_geometry(robot, "wheel_right_joint", "wheel_left_joint"), UrdfError);
  EXPECT_THROW(derive_drive_geometry(robot, "no_such_joint", "wheel_left_joint"), UrdfError);
}

std::string error_of(const std::string& xml) {
  try {
    parse_robot_description(xml, "bad.urdf");
  } catch (const UrdfError& error) {
    return error.what();
  }
  return "no error";
}

const char* kWheel = R"(
  <link name="base"><inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><geometry><box size="0.2 0.2 0.1"/></geometry></collision></link>
  <joint name="wheel_joint" type="continuous"><parent link="base"/><child link="wheel"/>
    <origin xyz="0 0.1 0" rpy="-1.5708 0 0"/><axis xyz="0 0 1"/></joint>)";

std::string repeated(const std::string& text, int count) {
  std::string out;
  out.reserve(text.size() * static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) out += text;
  return out;
}

const char* kInertial =
    R"(<inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>)";

TEST(RobotDescription, Issue11Item7DeepNestingIsRefusedBeforeTheXmlParserRecurses) {
  // 50,000 nested elements overflowed the stack inside urdfdom's XML parser (SIGSEGV).
  const std::string xml =
      "<robot name='r'>\n" + repeated("<a>\n", 50000) + repeated("</a>", 50000) + "</robot>";
  const std::string message = error_of(xml);
  // <robot> is level 1 on line 1; the 64th <a> (line 65) is level 65.
  EXPECT_EQ(message.rfind("bad.urdf:65: XML elements nest more than 64 levels deep", 0), 0u)
      << message;
}

TEST(RobotDescription, Issue11Item7ElementAndLinkCountsAreBounded) {
  std::string message = error_of("<robot name='r'>" + repeated("<a/>", 100001) + "</robot>");
  EXPECT_NE(message.find("more than 100000 XML elements"), std::string::npos) << message;
  // A chain of 2000 links would recurse 2000 deep in the body builder.
  std::string chain = "<robot name='r'>";
  for (int i = 0; i < 2000; ++i) {
    chain += "<link name='l" + std::to_string(i) + "'>" + kInertial + "</link>";
    if (i > 0) {
      chain += "<joint name='j" + std::to_string(i) + "' type='fixed'><parent link='l" +
               std::to_string(i - 1) + "'/><child link='l" + std::to_string(i) + "'/></joint>";
    }
  }
  message = error_of(chain + "</robot>");
  EXPECT_NE(message.find("more than 1000 links"), std::string::npos) << message;
}

TEST(RobotDescription, Issue11Item7TheScanSkipsCommentsQuotesAndDeclarations) {
  // '>' and '<' inside comments, CDATA-free attribute values and the declaration count nothing.
  const std::string xml = "<?xml version='1.0'?>\n<!-- <a><a><a> -->\n<robot name='a > b'>" +
                          repeated("<!-- <x><x> -->", 100) + "<link name='base'>" + kInertial +
                          "</link></robot>";
  EXPECT_EQ(error_of(xml), "no error");
}

TEST(RobotDescription, Issue11Item16EmptyUrdfSaysEmptyNotTinyXmlsMessage) {
  for (const std::string& empty : {std::string(), std::string(" \n\t")}) {
    const std::string message = error_of(empty);
    EXPECT_EQ(message, "bad.urdf: the URDF is empty (expected a <robot> description)");
  }
}

TEST(RobotDescription, Issue11Item16MassThatIsNotANumberIsRefusedNamingLinkAndValue) {
  // urdfdom logged "not a float" and returned the link with mass 0: the robot ran, then drifted.
  for (const char* mass : {"heavy", "nan", "inf"}) {
    const std::string message = error_of(
        std::string("<robot name='r'><link name='base_link'><inertial><mass value='") + mass +
        "'/><inertia ixx='0.01' iyy='0.01' izz='0.01' ixy='0' ixz='0' iyz='0'/></inertial>"
        "</link></robot>");
    EXPECT_NE(message.find("bad.urdf: not a valid URDF"), std::string::npos) << message;
    EXPECT_NE(message.find(std::string("mass [") + mass + "]"), std::string::npos) << message;
    EXPECT_NE(message.find("base_link"), std::string::npos) << message;
  }
}

TEST(RobotDescription, Issue11Item16NanOrInfInertiaIsRefusedNamingTheEntry) {
  for (const char* value : {"nan", "inf", "-inf"}) {
    const std::string message = error_of(
        std::string("<robot name='r'><link name='base_link'><inertial><mass value='1'/>"
                    "<inertia ixx='") +
        value + "' iyy='0.01' izz='0.01' ixy='0' ixz='0' iyz='0'/></inertial></link></robot>");
    EXPECT_NE(message.find("base_link"), std::string::npos) << message;
    EXPECT_NE(message.find("bad.urdf: not a valid URDF"), std::string::npos) << message;
    EXPECT_NE(message.find("ixx is not a valid double"), std::string::npos) << message;
    EXPECT_EQ(message.find("moments 0, 0, 0"), std::string::npos) << message;
  }
}

TEST(RobotDescription, Issue11Item16ZeroMassBaseLinkIsRefusedEvenWithHeavyFixedParts) {
  // base_link weighs 0 but a fixed lidar gives the root body mass: accepted before.
  const std::string message = error_of(std::string(R"(<robot name='r'>
    <link name="base_link"><inertial><mass value="0"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
    <link name="lidar">)") + kInertial +
                                       R"(</link>
    <joint name="lidar_joint" type="fixed"><parent link="base_link"/><child link="lidar"/></joint></robot>)");
  EXPECT_EQ(message,
            "bad.urdf: link 'base_link': <mass value> is 0 (expected a positive, finite mass in "
            "kg; leave <inertial> out for a massless link)");
}

TEST(RobotDescription, Issue11Item9DevZeroAsUrdfIsRefusedAtOnce) {
  try {
    load_robot_description("/dev/zero");
    FAIL() << "no error";
  } catch (const UrdfError& error) {
    EXPECT_EQ(std::string(error.what()),
              "/dev/zero: cannot read the URDF file: it is a character device, expected a "
              "regular file");
  }
}

TEST(RobotDescription, MissingFileIsNamed) {
  try {
    load_robot_description("/nonexistent/robot.urdf");
    FAIL() << "no error";
  } catch (const UrdfError& error) {
    EXPECT_NE(std::string(error.what()).find("/nonexistent/robot.urdf"), std::string::npos)
        << error.what();
  }
}

TEST(RobotDescription, MeshOnlyLinkIsRefusedNamingTheLink) {
  const std::string message = error_of(std::string("<robot name='r'>") + kWheel + R"(
    <link name="wheel"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial>
      <collision><geometry><mesh filename="package://r/wheel.stl"/></geometry></collision></link></robot>)");
  EXPECT_NE(message.find("link 'wheel'"), std::string::npos) << message;
  EXPECT_NE(message.find("mesh"), std::string::npos) << message;
  EXPECT_NE(message.find("wheel.stl"), std::string::npos) << message;
}

TEST(RobotDescription, ZeroMassWheelIsRefused) {
  const std::string message = error_of(std::string("<robot name='r'>") + kWheel + R"(
    <link name="wheel"><collision><geometry><cylinder radius="0.03" length="0.02"/></geometry></collision></link></robot>)");
  EXPECT_NE(message.find("link 'wheel'"), std::string::npos) << message;
  EXPECT_NE(message.find("mass 0"), std::string::npos) << message;
  EXPECT_NE(message.find("wheel_joint"), std::string::npos) << message;
}

TEST(RobotDescription, NonPhysicalInertiaIsRefused) {
  const std::string message = error_of(std::string("<robot name='r'>") + kWheel + R"(
    <link name="wheel"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="-1e-4" ixy="0" ixz="0" iyz="0"/></inertial>
      <collision><geometry><cylinder radius="0.03" length="0.02"/></geometry></collision></link></robot>)");
  EXPECT_NE(message.find("link 'wheel'"), std::string::npos) << message;
  EXPECT_NE(message.find("inertia"), std::string::npos) << message;
}

TEST(RobotDescription, BrokenJointTreesAreRefusedWithUrdfdomsReason) {
  // A joint whose child link does not exist.
  std::string message = error_of(std::string("<robot name='r'>") + kWheel + "</robot>");
  EXPECT_NE(message.find("bad.urdf: not a valid URDF"), std::string::npos) << message;
  EXPECT_NE(message.find("wheel"), std::string::npos) << message;
  // Two roots: links not joined.
  message = error_of(R"(<robot name='r'>
    <link name="a"><inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
    <link name="b"><inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
    </robot>)");
  EXPECT_NE(message.find("not a valid URDF"), std::string::npos) << message;
  EXPECT_NE(message.find("root"), std::string::npos) << message;
  // Not XML at all.
  message = error_of("<robot name='r'><link name='a'>");
  EXPECT_NE(message.find("not a valid URDF"), std::string::npos) << message;
}

TEST(RobotDescription, JointsThatAreNotATreeAreRefusedNamingTheJointAndLine) {
  // urdfdom takes these: a loop leaked its links and overflowed the stack in the body builder.
  const std::string links = std::string("<robot name='r'>\n<link name='r0'>") + kInertial +
                            "</link><link name='a'/><link name='b'/><link name='c'/>\n";
  const auto joint = [](const std::string& name, const std::string& parent,
                        const std::string& child) {
    return "<joint name='" + name + "' type='fixed'><parent link='" + parent + "'/><child link='" +
           child + "'/></joint>\n";
  };
  std::string message = error_of(links + joint("twist", "a", "a") + "</robot>");
  EXPECT_EQ(message.rfind("bad.urdf:3: joint 'twist' joins link 'a' to itself", 0), 0u) << message;
  message = error_of(links + joint("j0", "r0", "a") + joint("j1", "r0", "b") +
                     joint("j2", "b", "a") + "</robot>");
  EXPECT_EQ(message.rfind("bad.urdf:5: joint 'j2' makes link 'a' a child a second time (joint "
                          "'j0' on line 3 did first)",
                          0),
            0u)
      << message;
  message = error_of(links + joint("j0", "r0", "a") + joint("j1", "b", "c") +
                     joint("j2", "c", "b") + "</robot>");
  EXPECT_NE(message.find("closes a loop of links (b -> c -> b)"), std::string::npos) << message;
  EXPECT_NE(message.find("each link has at most one parent"), std::string::npos) << message;
  // A tree with the same joints in another order is taken.
  EXPECT_EQ(error_of(links + joint("j2", "b", "c") + joint("j0", "r0", "a") +
                     joint("j1", "a", "b") + "</robot>"),
            "no error");
}

TEST(RobotDescription, FloatingJointIsRefused) {
  const std::string message = error_of(R"(<robot name='r'>
    <link name="a"><inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
    <link name="b"><inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
    <joint name="free" type="floating"><parent link="a"/><child link="b"/></joint></robot>)");
  EXPECT_NE(message.find("joint 'free'"), std::string::npos) << message;
  EXPECT_NE(message.find("floating"), std::string::npos) << message;
}

TEST(RobotDescription, OffDiagonalInertiaIsDiagonalisedKeepingTheTensor) {
  const RobotDescription robot = parse_robot_description(R"(<robot name='r'>
    <link name="a"><inertial><origin xyz="0.1 0 0.2" rpy="0 0 0.3"/><mass value="2"/>
      <inertia ixx="0.03" iyy="0.02" izz="0.04" ixy="0.005" ixz="0.001" iyz="0.002"/></inertial></link></robot>)",
                                                         "offdiag.urdf");
  const RigidBodyDescription& body = robot.bodies[0];
  EXPECT_NEAR(body.link_to_com.translation().x(), 0.1, 1e-12);
  EXPECT_NEAR(body.link_to_com.translation().z(), 0.2, 1e-12);
  EXPECT_NEAR(body.link_to_com.linear().determinant(), 1.0, 1e-9);
  // The trace is invariant under rotation.
  EXPECT_NEAR(body.principal_inertia.sum(), 0.09, 1e-12);
}

}  // namespace
}  // namespace strata::turtlebot
