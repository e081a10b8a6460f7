#include "demo/curve_fit_inputs.hpp"

#include <cmath>
#include <string>

#include "core/error.hpp"

namespace dp {

void require_fit_data(const std::vector<double> &t, const std::vector<double> &y,
                      const std::function<void()> &checkpoint) {
  require(t.size() == y.size(), DP_ERR_INVALID_ARGUMENT,
          "curve fit: " + std::to_string(t.size()) + " times but " + std::to_string(y.size()) +
              " values");
  // Messages are built only on failure: this loop runs over every pose.
  for (size_t i = 0; i < t.size(); ++i) {
    if (i % fit_rows_per_checkpoint == 0) checkpoint();
    if (!std::isfinite(t[i]) || !std::isfinite(y[i]))
      throw Error(DP_ERR_NOT_FINITE,
                  "curve fit: point " + std::to_string(i) + " has a NaN or infinite time or value");
    if (i > 0 && !(t[i] > t[i - 1]))
      throw Error(DP_ERR_BAD_TIMESTAMPS,
                  "curve fit: time " + std::to_string(i) + " is not greater than the previous one");
  }
}

void require_fit_weights(const std::vector<double> &weights, size_t n,
                         const std::function<void()> &checkpoint) {
  if (weights.empty()) return;
  require(weights.size() == n, DP_ERR_INVALID_ARGUMENT,
          "curve fit: " + std::to_string(weights.size()) + " weights for " + std::to_string(n) +
              " points");
  for (size_t i = 0; i < n; ++i) {
    if (i % fit_rows_per_checkpoint == 0) checkpoint();
    if (!std::isfinite(weights[i]))
      throw Error(DP_ERR_NOT_FINITE, "curve fit: weight " + std::to_string(i) + " is not finite");
    if (!(weights[i] > 0))
      throw Error(DP_ERR_OUT_OF_RANGE, "curve fit: weight " + std::to_string(i) + " is not > 0");
  }
}

}  // namespace dp
