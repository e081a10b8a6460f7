// The XML pass that runs before urdfdom: urdfdom answers most structural faults with a
// null model and a console message, so the tree is checked here first, where each fault
// gets its own message (missing links, cycles, several roots, bad mimic references), and
// xacro leftovers are removed.
#pragma once

#include <string>
#include <vector>

namespace dp {

struct UrdfXml {
  std::string cleaned;                   // the document without xacro:* elements
  std::vector<std::string> link_names;   // in document order
  std::vector<std::string> joint_names;  // in document order
  size_t skipped_xacro = 0;
};

// Throws PARSE naming the line of the fault. `source` prefixes messages.
UrdfXml check_urdf_xml(const std::string &xml, const std::string &source);

}  // namespace dp
