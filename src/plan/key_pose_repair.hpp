// Turning a demonstration pose into a usable key pose. A tracker's poses carry tremor,
// drift and wobble: many touch the obstacles, some lie outside the bounds or outside
// the task constraints. The repair keeps as much of the human's strategy as it can, in
// this order, and stops at the first free pose:
//   1. projection: into the position bounds and the task constraints (locked axes to the
//      start's values, rotation clamped into its ranges);
//   2. nominal orientation: the rotation axes whose allowed range is narrow (at most
//      kNarrowRange wide, e.g. the +-2 degrees of roll and yaw of an insertion) set to 0,
//      since wobble there is noise, not strategy;
//   3. demonstration neighbours: the poses 1, 2, ... frames before and after, projected
//      the same way (tremor differs frame to frame, the strategy does not);
//   4. motion direction: the projected pose moved back and forth along the
//      demonstration's local direction of motion (a part pressed ahead of the contact);
//      then the projected position with the rotation of an anchor (the free waypoints
//      it will sit between): in a straight tunnel wobble, not position, is what collides;
//   5. neighbourhood search around the projected pose (free_pose_search.hpp), inside the
//      constraints.
// How far the result lies from the original demonstration pose is reported.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "core/stop_check.hpp"
#include "plan/free_pose_search.hpp"
#include "plan/se3_setup.hpp"

namespace dp::plan {

struct KeyPoseRepair {
  bool found = false;
  bool stopped = false;
  bool changed = false;  // false: the pose was usable as it is
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  std::string method;  // "projection", "nominal orientation", "neighbour -3", ...
  double distance = 0, translation_m = 0, rotation_rad = 0;  // from the original
};

constexpr double kNarrowRange = 10.0 * M_PI / 180.0;
constexpr int kNeighbourFrames = 8;

// The pose projected into the bounds (clamped, a hair inside) and the constraints.
Eigen::Isometry3d project_into_task(const Se3Setup &setup, const Eigen::Isometry3d &pose);

// demo: every demonstration pose by index (may be empty: steps 3 and 4 are skipped);
// index: the pose's index in it.
// anchors: free poses whose rotation may be borrowed (step 4; may be empty).
KeyPoseRepair repair_key_pose(const Se3Setup &setup, const Eigen::Isometry3d &pose,
                              const std::vector<Eigen::Isometry3d> &demo, std::size_t index,
                              std::uint64_t seed, const FreePoseSearchOptions &options,
                              const StopCheck &stop,
                              const std::vector<Eigen::Isometry3d> &anchors = {});

}  // namespace dp::plan
