// Certified edge checking for SE(3): consecutive checked poses of an edge are so close
// that no point of the part moves more than the options' resolution between them (a
// bound from the part's radius and the edge's rotation, see Se3Options), whatever the
// size of the bounds (OMPL's DiscreteMotionValidator uses a fraction of the space
// extent instead, which makes the resolution depend on the scene size).
#pragma once

#include <ompl/base/MotionValidator.h>
#include <ompl/base/SpaceInformation.h>

#include <Eigen/Geometry>
#include <cstddef>
#include <memory>

#include "plan/se3_setup.hpp"

namespace dp::plan {

// The pose at t in [0, 1] on the edge a -> b: linear position, slerp (short way) rotation.
Eigen::Isometry3d interpolate_pose(const Eigen::Isometry3d &a, const Eigen::Isometry3d &b,
                                   double t);

// Number of intervals the edge is cut into: max(1, ceil(edge_sweep / resolution)), and
// the optional caps ceil(|dp| / max_step_m), ceil(theta / max_step_rad).
std::size_t edge_steps(const Eigen::Isometry3d &a, const Eigen::Isometry3d &b,
                       const Se3Options &options);

// Largest motion of any point of the part (m) along the whole edge: |dp| + R theta.
double edge_sweep(const Eigen::Isometry3d &a, const Eigen::Isometry3d &b, double radius);
// The same with R = radius_about(options, the edge's rotation axis): what the
// certification uses.
double edge_sweep(const Eigen::Isometry3d &a, const Eigen::Isometry3d &b,
                  const Se3Options &options);

// Checks edge a -> b (a is assumed valid, as in OMPL). Without a clearance function: the
// poses at i / n, i = 1..n, n = edge_steps(). With one (the object planner's case): by
// the clearance, proven down to intervals of 1e-4 x resolution of point motion and
// never looser than the discrete rule: unordered, b first, then intervals halved coarse to fine
// until the clearances at their ends prove them free (sum > the largest point motion across them);
// ordered, conservative advancement from a. ordered = false finds collisions sooner; ordered = true
// gives *last_valid_t (if given), the last pose parameter known free. Returns false on a collision
// or when the checker's interrupt hook fires.
bool check_edge(const PoseChecker &checker, const Eigen::Isometry3d &a, const Eigen::Isometry3d &b,
                bool ordered, double *last_valid_t = nullptr);

// The edge a -> b keeps clear of the obstacles by a margin > 0, certified as by the
// clearance check of check_edge with every clearance reduced by the margin: every pose
// keeps at least the margin, except within intervals of 1e-4 x resolution of point
// motion whose end poses both keep it. False on a pose closer than the margin, out of bounds,
// or an interrupt.
bool check_edge_clear(const PoseChecker &checker, const Eigen::Isometry3d &a,
                      const Eigen::Isometry3d &b, double margin);

class Se3MotionValidator : public ompl::base::MotionValidator {
 public:
  Se3MotionValidator(ompl::base::SpaceInformation *si, std::shared_ptr<const PoseChecker> checker);

  bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const override;
  bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                   std::pair<ompl::base::State *, double> &lastValid) const override;

 private:
  std::shared_ptr<const PoseChecker> checker_;
};

}  // namespace dp::plan
