// A demonstration: validated poses of the moving part with strictly increasing times.
#pragma once

#include <vector>

#include "core/pose.hpp"

namespace dp {

struct Demo {
  std::vector<double> poses7;  // n * 7, quaternions normalised, qw sign as given
  std::vector<double> times;   // n, strictly increasing, seconds
  bool has_times = false;      // false: default 1/30 s spacing
  size_t size() const { return times.size(); }
};

// Validates and copies; `row_label` turns an index into a message prefix (e.g. for CSV
// rows: "row 14"). times may be null. Throws dp::Error.
Demo make_demo(const double *poses7, const double *times, size_t n,
               const char *index_label = "poses7");

}  // namespace dp
