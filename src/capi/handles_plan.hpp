// Handle struct behind the opaque dp_path: the planning result and its C views, built
// once when the path is made (the path is immutable afterwards).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "demoplan.h"
#include "io/path_json.hpp"
#include "plan/object_planning.hpp"

struct dp_path {
  dp::plan::ObjectPlanResult result;
  std::vector<double> poses7, raw7;
  std::vector<uint64_t> used, candidates;
  std::vector<std::string> segment_planners;  // dp_path_segment.planner points here
  std::vector<dp_path_segment> segments;
  std::vector<dp_replaced_keypose> replaced;
};

namespace dp::capi {

// Builds a path's C views once (capi_plan.cpp). The pose arrays are taken as given:
// planning makes them from the isometries, a loaded file keeps its numbers exactly.
std::unique_ptr<dp_path> make_path(dp::io::PathFile &&file);

}  // namespace dp::capi
