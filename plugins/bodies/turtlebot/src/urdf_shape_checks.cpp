#include "urdf_shape_checks.hpp"

#include <tinyxml.h>

#include <algorithm>
#include <cstring>
#include <map>
#include <vector>

#include "turtlebot_body/robot_description.hpp"

namespace strata::turtlebot {

namespace {

// Limits checked by a linear scan before urdfdom sees the text: its XML parser recurses once
// per nesting level (50,000 levels overflow the stack) and the builder below recurses once per
// link. Real robot descriptions nest fewer than 10 levels and have tens of links.
constexpr std::size_t kMaxXmlDepth = 64;
constexpr std::size_t kMaxXmlElements = 100000;
constexpr std::size_t kMaxLinks = 1000;

std::size_t line_at(const std::string& text, std::size_t offset) {
  return 1 + static_cast<std::size_t>(std::count(
                 text.begin(), text.begin() + static_cast<std::ptrdiff_t>(offset), '\n'));
}

}  // namespace

// Refuses XML that nests too deeply or has too many elements or links, naming the line.
void check_xml_shape(const std::string& xml, const std::string& name) {
  std::size_t depth = 0;
  std::size_t elements = 0;
  std::size_t links = 0;
  const auto fail_at = [&](std::size_t offset, const std::string& what) {
    throw UrdfError(name + ":" + std::to_string(line_at(xml, offset)) + ": " + what);
  };
  const auto skip_past = [&](std::size_t from, const char* end) {
    const std::size_t found = xml.find(end, from);
    return found == std::string::npos ? xml.size() : found + std::strlen(end);
  };
  std::size_t at = 0;
  while ((at = xml.find('<', at)) != std::string::npos) {
    if (xml.compare(at, 4, "<!--") == 0) {
      at = skip_past(at + 4, "-->");
    } else if (xml.compare(at, 9, "<![CDATA[") == 0) {
      at = skip_past(at + 9, "]]>");
    } else if (xml.compare(at, 2, "<?") == 0) {
      at = skip_past(at + 2, "?>");
    } else if (xml.compare(at, 2, "<!") == 0) {  // DOCTYPE, maybe with an internal [subset]
      const std::size_t bracket = xml.find_first_of("[>", at);
      at = bracket != std::string::npos && xml[bracket] == '['
               ? skip_past(skip_past(bracket, "]"), ">")
               : skip_past(at, ">");
    } else if (xml.compare(at, 2, "</") == 0) {
      if (depth > 0) --depth;
      at = skip_past(at, ">");
    } else {
      const std::size_t start = at;
      const std::size_t name_end = xml.find_first_of(" \t\r\n/>", at + 1);
      if (xml.compare(at + 1, name_end == std::string::npos ? 0 : name_end - at - 1, "link") == 0 &&
          ++links > kMaxLinks) {
        fail_at(start, "more than " + std::to_string(kMaxLinks) + " links (a robot has tens)");
      }
      if (++elements > kMaxXmlElements) {
        fail_at(start, "more than " + std::to_string(kMaxXmlElements) + " XML elements");
      }
      // Find the tag's end, stepping over quoted attribute values (they may hold '>').
      char quote = 0;
      for (++at; at < xml.size(); ++at) {
        const char c = xml[at];
        if (quote != 0) {
          if (c == quote) quote = 0;
        } else if (c == '"' || c == '\'') {
          quote = c;
        } else if (c == '>') {
          break;
        }
      }
      const bool self_closing = at < xml.size() && xml[at - 1] == '/';
      if (!self_closing && ++depth > kMaxXmlDepth) {
        fail_at(start, "XML elements nest more than " + std::to_string(kMaxXmlDepth) +
                           " levels deep (a URDF needs fewer than 10)");
      }
    }
  }
}

namespace {

struct JointEnds {
  std::string joint;
  std::string parent;
  std::string child;
  int line;
};

// The <parent link> and <child link> of each <joint> directly under <robot>, as urdfdom reads
// them; joints without both are left to urdfdom, which refuses them.
std::vector<JointEnds> joint_ends(const TiXmlElement& robot) {
  std::vector<JointEnds> joints;
  for (const TiXmlElement* joint = robot.FirstChildElement("joint"); joint != nullptr;
       joint = joint->NextSiblingElement("joint")) {
    const TiXmlElement* const parent = joint->FirstChildElement("parent");
    const TiXmlElement* const child = joint->FirstChildElement("child");
    const char* const parent_link = parent != nullptr ? parent->Attribute("link") : nullptr;
    const char* const child_link = child != nullptr ? child->Attribute("link") : nullptr;
    if (parent_link == nullptr || child_link == nullptr) continue;
    const char* const joint_name = joint->Attribute("name");
    joints.push_back(
        {joint_name != nullptr ? joint_name : "", parent_link, child_link, joint->Row()});
  }
  return joints;
}

}  // namespace

void check_joint_tree(const std::string& xml, const std::string& name) {
  TiXmlDocument document;
  document.Parse(xml.c_str());
  if (document.Error()) return;  // urdfdom says what is wrong with the XML
  const TiXmlElement* const robot = document.FirstChildElement("robot");
  if (robot == nullptr) return;
  const std::vector<JointEnds> joints = joint_ends(*robot);
  const auto fail_at = [&](const JointEnds& joint, const std::string& what) {
    throw UrdfError(name + ":" + std::to_string(joint.line) + ": joint '" + joint.joint + "' " +
                    what + " (a URDF's joints make a tree: each link has at most one parent)");
  };
  std::map<std::string, std::size_t> parent_joint_of;  // child link -> index in joints
  for (std::size_t index = 0; index < joints.size(); ++index) {
    const JointEnds& joint = joints[index];
    if (joint.parent == joint.child) fail_at(joint, "joins link '" + joint.child + "' to itself");
    const auto [earlier, inserted] = parent_joint_of.emplace(joint.child, index);
    if (!inserted) {
      fail_at(joint, "makes link '" + joint.child + "' a child a second time (joint '" +
                         joints[earlier->second].joint + "' on line " +
                         std::to_string(joints[earlier->second].line) + " did first)");
    }
  }
  // Each link has one parent at most, so a loop shows as a walk up from a link that comes back.
  std::map<std::string, int> walked_from;  // link -> the walk that first reached it
  int walk = 0;
  for (const JointEnds& start : joints) {
    ++walk;
    std::string link = start.child;
    std::vector<std::string> path;
    while (true) {
      const auto [seen, inserted] = walked_from.emplace(link, walk);
      if (!inserted) {
        if (seen->second != walk) break;  // joins a walk that ended at a root
        // The path from `link` on walks the loop child to parent; say it parent to child,
        // from the blamed joint's parent: p1 -> link -> pn -> ... -> p1.
        const auto from = std::find(path.begin(), path.end(), link);
        std::string loop = *(from + 1) + " -> " + link;
        for (auto step = path.end() - 1; step != from; --step) loop += " -> " + *step;
        fail_at(joints[parent_joint_of.at(link)], "closes a loop of links (" + loop + ")");
      }
      path.push_back(link);
      const auto parent = parent_joint_of.find(link);
      if (parent == parent_joint_of.end()) break;  // a root
      link = joints[parent->second].parent;
    }
  }
}

}  // namespace strata::turtlebot
