// The path file (format "demoplan.path", version 1; docs/file-formats.md): the planned
// poses and the planning report, as written by dp_path_write_json and read by the
// robot stage's CLI (which needs only "poses").
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "plan/object_planning.hpp"

namespace dp::plan {

nlohmann::ordered_json path_to_json(const ObjectPlanResult &result);

// Throws dp::Error(DP_ERR_IO) naming the file when it cannot be written.
void write_path_json(const ObjectPlanResult &result, const std::string &file);

}  // namespace dp::plan
