// Shortening and smoothing of a valid path without ever accepting an edge that was not
// checked at the motion validator's resolution, then a dense re-validation of the
// result; if anything fails or time runs out, the (validated) input path is returned.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "core/stop_check.hpp"
#include "plan/se3_setup.hpp"

namespace dp::plan {

using Path = std::vector<Eigen::Isometry3d>;

struct PostprocessOptions {
  int shortcut_attempts = 200;  // random shortcuts between points on the path
  int smoothing_passes = 2;     // corner cutting (Chaikin, 1/4 - 3/4), each edge checked
  // Every edge a shortcut or a cut corner creates keeps at least this distance (m) from
  // the obstacles (check_edge_clear); the edges kept from the planned path are only
  // certified collision-free. 0: shortcuts may graze like the planned path.
  double clearance_margin = 1e-4;
  // Post-processing polishes a path that is already valid, so it gets at most this
  // multiple of the planning time (but at least min_time, s) before it stops and
  // returns what it has (every intermediate path is certified). 0: no such cap.
  double time_factor = 1.0;
  double min_time = 0.05;
};

struct PostprocessResult {
  Path path;
  bool simplified = false;                     // false: the input path came back unchanged
  std::string note;                            // why not, when not
  double length_before = 0, length_after = 0;  // sum of |dp| + L theta
};

// Length of a path in the planning distance.
double path_length(const Se3Setup &setup, const Path &path);

// Every pose valid and every edge valid at the validator's resolution. `stop` may end
// the check early: then *complete (if given) is false and the result is false.
bool validate_path(const Se3Setup &setup, const Path &path, const StopCheck &stop,
                   bool *complete = nullptr, std::size_t *bad_index = nullptr);

// Shortcuts (greedy vertex skipping, then seeded random shortcuts between points inside
// edges), corner cutting, and a final dense validation. `path` must already be valid.
// `budget` (optional) ends the simplification early, keeping what it achieved; `stop`
// (the call's limit or cancel) returns the input path.
PostprocessResult postprocess_path(Se3Setup &setup, const Path &path, std::uint64_t seed,
                                   const StopCheck &stop,
                                   const PostprocessOptions &options = PostprocessOptions(),
                                   const StopCheck *budget = nullptr);

}  // namespace dp::plan
