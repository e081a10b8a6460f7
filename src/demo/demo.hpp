// A demonstration: validated poses of the moving part with strictly increasing times.
#pragma once

#include <vector>

#include "core/pose.hpp"

namespace dp {

struct Demo {
  std::vector<double> poses7;      // n * 7, quaternions normalised, qw sign as given
  std::vector<double> times;       // n, strictly increasing, seconds
  bool has_times = false;          // false: default 1/30 s spacing
  std::vector<double> confidence;  // n values in [0, 1], or empty: no confidences
  size_t size() const { return times.size(); }
  bool has_confidence() const { return !confidence.empty(); }
  // Pose i's confidence; 1 without confidences.
  double confidence_at(size_t i) const { return confidence.empty() ? 1.0 : confidence[i]; }
};

// Validates and copies; `index_label` names pose i in messages ("poses7[i]"; the CSV
// reader turns "pose[i]" into its line). times and confidence may be null. Throws
// dp::Error.
Demo make_demo(const double *poses7, const double *times, size_t n,
               const char *index_label = "poses7", const double *confidence = nullptr);

}  // namespace dp
