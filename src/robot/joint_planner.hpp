// Joint-space planning for the robot: where following the object path fails (no IK, a
// joint jump, or a collision on the way), a collision-free joint path bridges the gap.
// OMPL with the planner module's DD-RRT-Connect in a RealVectorStateSpace over the
// joint limits, then a deterministic greedy shortcut (OMPL's simplifier draws from the
// process-wide seed, which would break "same seed, same result").
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

namespace dp {

// True when a joint configuration (dof values) is collision-free.
using ConfigValid = std::function<bool(const double *q)>;

// True if every configuration on the straight segment a -> b, at steps of at most
// `resolution` (rad or m, largest joint difference), is valid. a itself is not checked.
bool segment_valid(const std::vector<double> &a, const std::vector<double> &b, double resolution,
                   const ConfigValid &valid);

struct JointPlanOptions {
  std::vector<double> lower, upper;  // the state space's bounds, per joint
  double resolution = 0.01;          // as segment_valid
  uint64_t random_seed = 0;
};

enum class JointPlanStatus { solved, failed, stopped };

struct JointPlan {
  JointPlanStatus status = JointPlanStatus::failed;
  std::vector<std::vector<double>> waypoints;  // a first, b last, when solved
};

// Plans from a to b (both valid and within the bounds) until `stop` returns true (it
// is polled often). Throws INVALID_ARGUMENT for mismatched sizes.
JointPlan plan_joint_path(const std::vector<double> &a, const std::vector<double> &b,
                          const ConfigValid &valid, const JointPlanOptions &options,
                          const std::function<bool()> &stop);

}  // namespace dp
