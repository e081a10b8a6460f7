// Input checks shared by both curve fits (they are also called directly by tests and
// benchmarks, so each checks its own inputs).
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

namespace dp {

// Points between two calls of a fit's checkpoint: about 50 us of work.
constexpr size_t fit_rows_per_checkpoint = 4096;

// t and y of equal size, finite, t strictly increasing. Throws dp::Error
// (INVALID_ARGUMENT, NOT_FINITE, BAD_TIMESTAMPS) naming the point.
void require_fit_data(const std::vector<double> &t, const std::vector<double> &y,
                      const std::function<void()> &checkpoint);

// weights empty (unweighted) or n finite values > 0. Throws dp::Error
// (INVALID_ARGUMENT, NOT_FINITE, OUT_OF_RANGE) naming the point.
void require_fit_weights(const std::vector<double> &weights, size_t n,
                         const std::function<void()> &checkpoint);

}  // namespace dp
