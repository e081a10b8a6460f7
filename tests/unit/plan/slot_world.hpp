// A toy narrow passage with exact, analytic collision checking: a 2 x 2 x 10 cm bar
// (long along its local z) must pass through a 3 cm high, 12 cm wide slot in an 8 cm
// thick wall (the plane x = 0). Upright, as at the start and the goal, the bar is taller
// than the slot: it has to lie down (tilt within about 7 degrees of horizontal) and keep
// its centre within about 5 mm of the slot's mid-height while it is inside.
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "plan/guided_planner.hpp"
#include "plan/se3_setup.hpp"

namespace dp::test {

struct Aabb {
  Eigen::Vector3d lo, hi;
};

// Exact oriented-box vs axis-aligned-box overlap by the 15 separating axes (touching
// counts as overlap).
bool box_overlaps(const Eigen::Isometry3d &T, const Eigen::Vector3d &half, const Aabb &box);

struct SlotWorld {
  Eigen::Vector3d bar_half{0.01, 0.01, 0.05};
  double wall_half_thickness = 0.04;
  double slot_half_width = 0.06;    // along y
  double slot_half_height = 0.015;  // along z
  std::vector<Aabb> blocks;         // the wall as four boxes around the slot
  mutable long calls = 0;

  SlotWorld();
  bool valid(const Eigen::Isometry3d &T) const;
  // Same test with the wall shrunk by `margin` on every face (a looser world).
  bool valid_with_margin(const Eigen::Isometry3d &T, double margin) const;

  plan::Se3Options options() const;
  Eigen::Isometry3d start() const;  // upright, 12 cm before the wall
  Eigen::Isometry3d goal() const;   // upright, 12 cm behind it
  // A hand-made "demonstration" through the slot: lie down, slide through, stand up.
  // Poses at 30 Hz; demo index = position in the vector.
  std::vector<plan::Candidate> demonstration() const;
  // The demonstration's poses in a plausible rank order (see the definition).
  std::vector<plan::Candidate> ranked_candidates() const;
  plan::PoseValidity validity() const;
  // The exact distance between the bar and the wall (FCL's box-box distance, less 1e-8 m):
  // with it, edges are certified by clearance as in the object planner.
  double clearance(const Eigen::Isometry3d &T) const;
  plan::PoseClearance clearance_fn() const;
};

Eigen::Isometry3d pose(double x, double y, double z, double roll, double pitch, double yaw);

}  // namespace dp::test
