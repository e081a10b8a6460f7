// Time-optimal timing of a joint path under per-joint velocity and acceleration limits.
//
// What is implemented: the waypoints become a JointPath (lines joined by circular blends,
// robot/joint_path.hpp), parameterized by arc length s. The timing is TOPP by
// reachability analysis (Pham and Pham, "A new approach to time-optimal path
// parameterization based on reachability analysis", IEEE T-RO 2018): on a grid s_0..s_N
// (every piece boundary is a grid point), with x = sdot^2 and a constant u = sddot per
// stage, a backward pass computes the largest x reachable at each grid point from which
// the end can still be reached at rest, and a forward pass takes the largest admissible
// u from rest at the start. Each stage's set is an exact 1-D linear program, because
// for a fixed x every constraint bounds u from one side. On lines the constraints are
// constant and exactly met; on arcs they are imposed at both ends of every stage, and a
// last check on the delivered samples stretches time uniformly if an arc interior still
// exceeds a limit (the factor is reported; it stays within about 1e-4 of 1).
//
// The trajectory starts and ends at rest, is sampled every 1/rate seconds plus a last
// sample at the end time, and its positions lie on the blended path.
#pragma once

#include <cstddef>
#include <vector>

#include "core/deadline.hpp"

namespace dp {

struct TimingOptions {
  std::vector<double> max_velocity;      // per joint, > 0 (rad/s or m/s)
  std::vector<double> max_acceleration;  // per joint, > 0 (rad/s^2 or m/s^2)
  double path_tolerance = 0.01;          // blend deviation from each corner; 0: stop at corners
  double rate_hz = 100.0;                // sampling rate, (0, 1e6]
  double grid_step = 0.0;                // arc-length step of the TOPP grid; 0: path length / 2000
  CallLimits *limits = nullptr;          // polled at least every ~1024 steps; null: none
};

struct Trajectory {
  int dof = 0;
  std::vector<double> times;          // count, seconds from 0
  std::vector<double> positions;      // count * dof, row-major
  std::vector<double> velocities;     // count * dof
  std::vector<double> accelerations;  // count * dof
  double duration = 0.0;
  double time_scaling = 1.0;  // >= 1: the uniform stretch applied by the final check
  size_t count() const { return times.size(); }
};

// waypoints: n * dof doubles, row-major. Throws TOO_FEW_POSES (n < 2), INVALID_ARGUMENT
// (dof < 1, limit vectors of another length), NOT_FINITE (waypoints, limits, options),
// OUT_OF_RANGE (a limit <= 0 naming the joint, rate, tolerance, grid step, more than
// 10^8 samples), TIMEOUT / CANCELLED (options.limits).
Trajectory time_parameterize(const double *waypoints, size_t n, int dof,
                             const TimingOptions &options);

}  // namespace dp
