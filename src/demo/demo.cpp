#include "demo/demo.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "core/error.hpp"

namespace dp {
namespace {

// True when the 7 numbers are finite and the quaternion's norm is within 1e-6 of 1.
// Checked without building any message, since demonstrations reach 10^5 poses.
bool pose_ok(const double *p, double *norm) {
  for (int k = 0; k < 7; ++k)
    if (!std::isfinite(p[k])) return false;
  *norm = std::sqrt(p[3] * p[3] + p[4] * p[4] + p[5] * p[5] + p[6] * p[6]);
  return std::abs(*norm - 1.0) <= 1e-6;
}

}  // namespace

Demo make_demo(const double *poses7, const double *times, size_t n, const char *index_label,
               const double *confidence) {
  require(n >= 2, DP_ERR_TOO_FEW_POSES,
          "a demonstration needs at least 2 poses, got " + std::to_string(n));
  // n * 7 doubles must be a size at all (n = SIZE_MAX wraps around).
  constexpr size_t max_poses = std::numeric_limits<size_t>::max() / (8 * sizeof(double));
  require(n <= max_poses, DP_ERR_OUT_OF_RANGE,
          "n = " + std::to_string(n) + " poses is more than any buffer can hold (at most " +
              std::to_string(max_poses) + ")");
  Demo d;
  d.poses7.resize(n * 7);
  d.times.resize(n);
  d.has_times = times != nullptr;
  auto label = [&](size_t i) { return std::string(index_label) + "[" + std::to_string(i) + "]"; };
  for (size_t i = 0; i < n; ++i) {
    const double *in = poses7 + 7 * i;
    double norm = 0;
    if (!pose_ok(in, &norm)) {
      pose_from7(in, label(i));  // throws with the precise reason
      throw Error(DP_ERR_INTERNAL, label(i) + ": pose rejected without a reason");
    }
    // Keep the caller's quaternion sign; only remove the norm error.
    double *p = &d.poses7[7 * i];
    std::copy(in, in + 3, p);
    for (int k = 3; k < 7; ++k) p[k] = in[k] / norm;
    if (!times) {
      d.times[i] = static_cast<double>(i) / DP_DEMO_DEFAULT_RATE_HZ;
      continue;
    }
    if (!std::isfinite(times[i]))
      throw Error(DP_ERR_NOT_FINITE,
                  "times[" + std::to_string(i) + "] (" + label(i) + ") is not finite");
    if (i > 0 && !(times[i] > times[i - 1]))
      throw Error(DP_ERR_BAD_TIMESTAMPS, "times[" + std::to_string(i) +
                                             "] = " + std::to_string(times[i]) + " (" + label(i) +
                                             ") is not greater than the previous time " +
                                             std::to_string(times[i - 1]));
    d.times[i] = times[i];
  }
  if (confidence) {
    d.confidence.assign(confidence, confidence + n);
    for (size_t i = 0; i < n; ++i) {
      const double c = confidence[i];
      if (!std::isfinite(c))
        throw Error(DP_ERR_NOT_FINITE,
                    "confidence[" + std::to_string(i) + "] (" + label(i) + ") is not finite");
      if (!(c >= 0 && c <= 1)) {
        char value[32];
        std::snprintf(value, sizeof value, "%g", c);
        throw Error(DP_ERR_OUT_OF_RANGE, "confidence[" + std::to_string(i) + "] (" + label(i) +
                                             ") is " + value + "; expected 0..1");
      }
    }
  }
  return d;
}

}  // namespace dp
