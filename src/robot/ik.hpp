// Inverse kinematics of a chain: Levenberg-Marquardt on the 6-D pose error with joint
// limits, first from the caller's seed, then from seeded random restarts. Works for any
// number of joints (fewer than 6 gives a least-squares pose, more than 6 a solution near
// the seed). Deterministic: the restarts come from options.random_seed only.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "core/pose.hpp"
#include "robot/chain.hpp"
#include "robot/kinematics.hpp"

namespace dp {

struct IkOptions {
  double position_tolerance = 1e-5;     // m, |p - p_target|
  double orientation_tolerance = 1e-5;  // rad, angle of R_target R^T
  int max_iterations = 60;              // per attempt
  int max_attempts = 200;               // the seed, then random restarts
  uint64_t random_seed = 0;
  // > 1: keep restarting until this many distinct solutions are found (or attempts run
  // out); they are returned nearest to the seed first.
  int max_solutions = 1;
  double distinct_distance = 1e-3;  // solutions closer than this (joint-space norm) are one
  // Polled before every attempt after the seed's and every 32 LM steps inside one (an
  // attempt may take up to max_iterations steps, far more than a millisecond); true
  // ends the search with what was found. May be empty.
  std::function<bool()> should_stop;
};

struct IkSolution {
  JointVector q;
  double position_error = 0.0;
  double orientation_error = 0.0;
  double distance_to_seed = 0.0;
};

struct IkResult {
  bool success = false;
  std::vector<IkSolution> solutions;  // nearest to the seed first; empty on failure
  // Without success: the attempt that came closest, and its residual (the pose cannot
  // be reached within the tolerances, or not within the attempts).
  IkSolution closest;
  int attempts = 0;
  int iterations = 0;
};

// Solves for base_T_tool = target. seed: n = chain.dof() values inside the limits.
// Throws INVALID_ARGUMENT (wrong n, chain without joints), NOT_FINITE, OUT_OF_RANGE (seed
// outside limits, options out of range). An unreachable target is not an exception:
// success is false and `closest` holds the residual.
IkResult solve_ik(const Chain &chain, const Isometry &target, const double *seed, size_t n,
                  const IkOptions &options);

}  // namespace dp
