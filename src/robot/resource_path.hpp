// Resolution of the file names that URDF meshes use: package://<pkg>/<rest>, file://,
// absolute and relative paths. ROS finds packages through its environment; demoplan
// only searches the folders it is given, so results never depend on the process.
#pragma once

#include <string>
#include <vector>

namespace dp {

// Returns the existing file `uri` names, or "" when no candidate exists; `tried` (may be
// null) receives every candidate looked at. package:// searches package_dirs, then
// base_dir and its ancestors (see UrdfOptions::package_dirs). Relative paths are
// relative to base_dir. Throws UNSUPPORTED for another scheme (http://, ...) and PARSE
// for a package:// URI without a package name or path.
std::string resolve_resource(const std::string &uri, const std::string &base_dir,
                             const std::vector<std::string> &package_dirs,
                             std::vector<std::string> *tried);

}  // namespace dp
