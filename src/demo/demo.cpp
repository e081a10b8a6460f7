#include "demo/demo.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.hpp"

namespace dp {

Demo make_demo(const double *poses7, const double *times, size_t n, const char *index_label) {
  require(n >= 2, DP_ERR_TOO_FEW_POSES,
          "a demonstration needs at least 2 poses, got " + std::to_string(n));
  Demo d;
  d.poses7.resize(n * 7);
  d.times.resize(n);
  d.has_times = times != nullptr;
  for (size_t i = 0; i < n; ++i) {
    const std::string what = std::string(index_label) + "[" + std::to_string(i) + "]";
    require_finite(poses7 + 7 * i, 7, what);
    // Keep the caller's quaternion sign; only remove the norm error.
    const Eigen::Quaterniond q = quat_from_wxyz(poses7 + 7 * i + 3, what);
    double *p = &d.poses7[7 * i];
    std::copy(poses7 + 7 * i, poses7 + 7 * i + 3, p);
    p[3] = q.w();
    p[4] = q.x();
    p[5] = q.y();
    p[6] = q.z();
    if (times) {
      require(std::isfinite(times[i]), DP_ERR_NOT_FINITE,
              "times[" + std::to_string(i) + "] (" + what + ") is not finite");
      if (i > 0)
        require(times[i] > times[i - 1], DP_ERR_BAD_TIMESTAMPS,
                "times[" + std::to_string(i) + "] = " + std::to_string(times[i]) + " (" + what +
                    ") is not greater than the previous time " + std::to_string(times[i - 1]));
      d.times[i] = times[i];
    } else {
      d.times[i] = static_cast<double>(i) / DP_DEMO_DEFAULT_RATE_HZ;
    }
  }
  return d;
}

}  // namespace dp
