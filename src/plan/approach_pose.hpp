// The straight slide out of an assembled pose: where an insertion's last motion most
// likely came from.
//
// Assembly planning's classic move ("assembly by disassembly"): from the goal, the part
// can usually be withdrawn along one axis (out of the mortise, back along the groove)
// for some distance before anything blocks it. The end of the longest such slide, along
// the axes of the part's frame and of the scene, is a waypoint the demonstration cannot
// give with this precision (a tracker's wobble of a degree is more than a 0.35 mm fit
// allows), and the slide itself is a certified straight edge. The guided loop offers it
// when a segment ending at the goal (or starting at the start) keeps failing.
#pragma once

#include <Eigen/Geometry>
#include <optional>

#include "plan/se3_setup.hpp"

namespace dp::plan {

struct ApproachOptions {
  double max_distance = 0.1;   // m: the longest slide looked at (also clipped by the bounds)
  double min_distance = 1e-3;  // m: shorter free slides are not worth a waypoint
  double back_off = 0.1;       // the waypoint stops this fraction short of the blocking contact
  // Only a pose nearer than this (m) to an obstacle is "assembled"; a pose in the open has
  // no approach worth a waypoint. Applies when the checker has a clearance function.
  double engaged_clearance = 2e-3;
};

struct Approach {
  Eigen::Isometry3d pose;     // the waypoint: `from` slid along `direction`
  Eigen::Vector3d direction;  // unit, scene frame
  double free_distance = 0;   // m the part can slide before it touches (or max_distance)
};

// The longest free straight slide from `from` (valid) along +-x, +-y, +-z of the part's
// frame and of the scene's, staying in the bounds and the task constraints; nullopt when
// `from` is not engaged, no slide reaches min_distance or the checker's interrupt hook
// ends the search. Every pose between
// `from` and the result's pose is certified free (ordered clearance check).
std::optional<Approach> find_approach(const Se3Setup &setup, const Eigen::Isometry3d &from,
                                      const ApproachOptions &options = {});

}  // namespace dp::plan
