// Checks run on a URDF's text before urdfdom parses it: shapes urdfdom or the body builder
// cannot take safely (they would overflow the stack or leak), refused with the line they start.
#pragma once

#include <string>

namespace strata::turtlebot {

/// Throws UrdfError when elements nest too deeply or there are too many elements or links.
void check_xml_shape(const std::string& xml, const std::string& name);

/// Throws UrdfError when the joints do not make a tree: a joint joining a link to itself, a link
/// that is the child of two joints, or joints that form a loop. urdfdom does not check these; a
/// loop makes its links own each other (leaked when the model is refused) and the body builder
/// walk them forever.
void check_joint_tree(const std::string& xml, const std::string& name);

}  // namespace strata::turtlebot
