// Names and messages of the handle check (capi/handle_registry.hpp): no state, so both
// the core and libdemoplan-vision link them.
#include "capi/handle_registry.hpp"

namespace dp::capi {

const char *handle_type_name(int32_t kind) {
  switch (kind) {
    case kDemoHandle:
      return "dp_demo";
    case kRankingHandle:
      return "dp_ranking";
    case kMeshHandle:
      return "dp_mesh";
    case kSceneHandle:
      return "dp_scene";
    case kPathHandle:
      return "dp_path";
    case kRobotHandle:
      return "dp_robot";
    case kTrajectoryHandle:
      return "dp_trajectory";
    case kTrackerHandle:
      return "dp_tracker";
    case kTaskHandle:
      return "dp_task";
    case kTaskResultHandle:
      return "dp_task_result";
    default:
      return "no handle";
  }
}

std::string handle_problem(const void *handle, int32_t kind, const char *name) {
  const int32_t actual = live_handle_kind(handle);
  if (actual == kind) return "";
  const std::string expected = handle_type_name(kind);
  if (actual != kNoHandle)
    return std::string(name) + " is a " + handle_type_name(actual) + ", not a " + expected;
  return std::string(name) + " is not a live " + expected +
         " (already destroyed, or not made by this library)";
}

}  // namespace dp::capi
