// Temporal smoothing of a pose sequence: a Gaussian kernel over time (positions
// averaged, quaternions averaged after aligning their signs, which is accurate for the
// small spreads inside one kernel). Gaps are never filled: only the given samples are
// smoothed, each from its neighbours within 3 sigma.
#pragma once

#include <vector>

#include "core/pose.hpp"

namespace dp::vision {

// sigma_s <= 0 returns the poses unchanged. times must be increasing.
std::vector<Isometry> smooth_poses(const std::vector<double> &times,
                                   const std::vector<Isometry> &poses, double sigma_s);

}  // namespace dp::vision
