// The path file (format "demoplan.path", version 1; docs/file-formats.md): the planned
// poses and the planning report, as written by dp_path_write_json and read back by
// dp_path_load_json (and by the robot stage's CLI, which needs only "poses").
#pragma once

#include <array>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "plan/object_planning.hpp"

namespace dp::io {

// The pose numbers a path file holds: those the path's accessors return. A planned path
// makes them from its isometries; a loaded one keeps the file's, so that writing it again
// gives the same numbers bit for bit (rebuilding them from the isometries may change the
// last bits: fuzz_path_json). Sizes: 7 per pose of result.guided.path and .raw_path, one
// row per result.guided.replaced.
struct PathNumbers {
  const std::vector<double> &poses7, &raw7;
  const std::vector<std::array<double, 14>> &replaced7;  // original, replacement
};

nlohmann::ordered_json path_to_json(const plan::ObjectPlanResult &result,
                                    const PathNumbers &numbers);

// Throws dp::Error(DP_ERR_IO) naming the file when it cannot be written.
void write_path_json(const plan::ObjectPlanResult &result, const PathNumbers &numbers,
                     const std::string &file);

// A path file read back (path_json_read.cpp). The pose numbers are also kept exactly as
// written: rebuilding 7 numbers from the isometries in `result` may change last bits.
struct PathFile {
  plan::ObjectPlanResult result;     // everything the file holds (rank_coordinate stays 0)
  std::vector<double> poses7, raw7;  // 7 per pose
  std::vector<std::array<double, 14>> replaced7;  // per replaced: original, replacement
};

// Reads a "demoplan.path" file of version 1. Throws dp::Error naming the file and the
// field: IO (missing, a directory, unreadable), PARSE (not JSON, with line and column;
// another "format"; a missing or mistyped key; a bad waypoint label), UNSUPPORTED
// ("version" other than 1, other "units" or "pose_layout"), UNKNOWN_NAME (status),
// NOT_FINITE (null, as NaN is written), BAD_QUATERNION (non-unit, naming the pose),
// OUT_OF_RANGE (negative times, counts too large).
PathFile read_path_json(const std::string &file);

}  // namespace dp::io
