// Edge checking for SE(3) at a resolution in metres and radians: consecutive checked
// poses are at most max_step_m apart in position and max_step_rad in rotation, whatever
// the size of the bounds (OMPL's DiscreteMotionValidator uses a fraction of the space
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

// Number of intervals the edge is cut into: max(1, ceil(|dp| / step_m), ceil(theta / step_rad)).
std::size_t edge_steps(const Eigen::Isometry3d &a, const Eigen::Isometry3d &b, double step_m,
                       double step_rad);

// Checks the poses at i / n, i = 1..n, of edge a -> b (a is assumed valid, as in OMPL).
// ordered = false: b first, then the interior coarse to fine (finds collisions sooner).
// ordered = true: from a towards b; *last_valid_t (if given) gets the last valid i / n.
// Returns false on a collision or when the checker's interrupt hook fires.
bool check_edge(const PoseChecker &checker, const Eigen::Isometry3d &a, const Eigen::Isometry3d &b,
                bool ordered, double *last_valid_t = nullptr);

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
