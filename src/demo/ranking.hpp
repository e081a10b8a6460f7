// Key-pose ranking (paper, section IV.B): fit a smooth curve to one pose coordinate,
// take its derivative D_n at every demonstration pose, order the poses by descending
// |D_n| (ties: earlier index first).
#pragma once

#include <functional>
#include <memory>
#include <vector>

#include "core/deadline.hpp"
#include "demo/curve_fit.hpp"
#include "demo/demo.hpp"
#include "demoplan.h"

namespace dp {

struct KeyPose {
  size_t index;
  double t, value, fitted, derivative;
};

struct Ranking {
  int coordinate = DP_COORD_X;  // resolved, never AUTO
  int derivative_order = 1;
  std::vector<double> times;   // the demonstration's
  std::vector<double> values;  // the coordinate series (angles unwrapped)
  std::shared_ptr<const FittedCurve> curve;
  std::vector<KeyPose> keyposes;  // best first
  double fit_rms = 0;
};

// The coordinate series of a demonstration: positions as they are, RPY angles unwrapped
// along time, DP_COORD_ANGLE as the rotation angle from the first pose.
// `every(i)` (may be empty) is called at every pose i, for the caller's limits.
std::vector<double> coordinate_series(const Demo &demo, int coordinate,
                                      const std::function<void(size_t)> &every = {});

// Validates def (already defaulted) and ranks. Throws dp::Error naming the field.
// limits (optional) are polled between the fits and every few thousand poses of every
// loop, and between the spline solver's phases; once they say stop, throws
// Error(DP_ERR_TIMEOUT or DP_ERR_CANCELLED). Every O(n) loop polls, the spline fit
// included (its banded solver polls every 4096 rows); the polynomial's QR is one
// uninterrupted step (about 0.1 s at 10^6 poses, degree 7), which bounds its overshoot.
Ranking rank_demo(const Demo &demo, const dp_rank_def &def, CallLimits *limits = nullptr);

}  // namespace dp
