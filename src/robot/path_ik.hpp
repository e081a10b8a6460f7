// IK along a path of the held object: with a fixed grasp (object_T_tool) every object
// pose gives a tool pose, solved warm-started from the previous sample so that the
// joints follow one IK branch. A sample without solution, or a joint jump above a
// threshold between neighbours (a branch switch, or the arm swinging round), is a break:
// joint interpolation across it would not follow the object path, so a joint-space
// planner has to bridge it.
#pragma once

#include <cstdint>
#include <vector>

#include "core/deadline.hpp"
#include "core/pose.hpp"
#include "robot/chain.hpp"
#include "robot/ik.hpp"

namespace dp {

// Inserts poses between consecutive ones (linear in position, slerp in rotation) so that
// no step exceeds max_translation (m) or max_rotation (rad); both > 0. Keeps the inputs.
// Throws OUT_OF_RANGE (the steps; more than 10^7 poses between two), TIMEOUT / CANCELLED
// (limits, polled every 1024 poses; null: no limit).
std::vector<Isometry> densify_poses(const std::vector<Isometry> &poses, double max_translation,
                                    double max_rotation, CallLimits *limits = nullptr);

struct PathIkOptions {
  IkOptions ik;                 // per sample; its attempts beyond the first are restarts
  double max_joint_step = 0.2;  // rad or m, largest |dq_i| between neighbours; > 0
};

struct PathIkResult {
  int dof = 0;
  std::vector<double> joints;   // count * dof: the solution, or the closest configuration
  std::vector<uint8_t> solved;  // per sample
  std::vector<size_t> breaks;   // samples i > 0 whose step from i - 1 is a break, and unsolved ones
  bool complete() const { return breaks.empty(); }
  size_t count() const { return solved.size(); }
};

// world_T_object: the object path. world_T_base places the chain's base in the world.
// seed: dof values within the limits for the first sample. Throws as solve_ik for the
// seed and options, INVALID_ARGUMENT for an empty path, OUT_OF_RANGE for max_joint_step.
PathIkResult ik_along_path(const Chain &chain, const std::vector<Isometry> &world_T_object,
                           const Isometry &object_T_tool, const Isometry &world_T_base,
                           const double *seed, size_t n, const PathIkOptions &options);

}  // namespace dp
