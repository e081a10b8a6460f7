// URDF text (dp_robot_from_urdf_string); the collision model is not built, so mesh
// names are resolved but no mesh is loaded. FK at zero on whatever chain loads.
#include <string>
#include <vector>

#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  const std::string xml(reinterpret_cast<const char *>(data),
                        size);  // stops at a NUL, as C callers do
  dp_robot *robot = nullptr;
  const dp_status s = dp_robot_from_urdf_string(xml.c_str(), fuzz::dir().c_str(), nullptr, &robot);
  fuzz::require_expected(s, "dp_robot_from_urdf_string");
  fuzz::require((s == DP_OK) == (robot != nullptr), "handle and status disagree");
  if (robot) {
    const size_t dof = dp_robot_dof(robot);
    std::vector<double> q(dof, 0.0);
    double pose[7];
    fuzz::require_expected(dp_robot_fk(robot, q.data(), dof, pose), "dp_robot_fk");
    dp_robot_destroy(robot);
  }
  return 0;
}
