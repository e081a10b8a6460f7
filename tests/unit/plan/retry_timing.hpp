// Wall-clock checks on a shared, loaded machine: a run can be descheduled for 100 ms
// through no fault of the code, so a time bound counts as met when one of up to
// `tries` runs meets it. Every measurement is returned for the report.
#pragma once

#include <algorithm>
#include <vector>

namespace dp::test {

// run() returns the measured overshoot (s); stops at the first one <= bound.
template <class Run>
std::vector<double> measure_until_within(double bound, int tries, Run run) {
  std::vector<double> all;
  for (int i = 0; i < tries; ++i) {
    all.push_back(run());
    if (all.back() <= bound) break;
  }
  return all;
}

inline double best(const std::vector<double> &v) { return *std::min_element(v.begin(), v.end()); }

}  // namespace dp::test
