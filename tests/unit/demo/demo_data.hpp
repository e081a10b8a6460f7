// Synthetic demonstrations for the demo tests: poses from x, y, z, roll, pitch, yaw
// profiles, a paper-like L insertion, and a portable seeded Gaussian (std::mt19937_64
// is fully specified by the standard, std::normal_distribution is not, so Box-Muller is
// done here to get the same data on every platform).
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/pose.hpp"
#include "demo/demo.hpp"

namespace dp_test {

constexpr double kPi = 3.14159265358979323846;

class Gaussian {
 public:
  explicit Gaussian(uint64_t seed) : rng_(seed) {}
  double operator()(double sigma) {
    const double u1 = (static_cast<double>(rng_() >> 11) + 1.0) * 0x1.0p-53;  // (0, 1]
    const double u2 = static_cast<double>(rng_() >> 11) * 0x1.0p-53;          // [0, 1)
    return sigma * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * kPi * u2);
  }
  double uniform() { return static_cast<double>(rng_() >> 11) * 0x1.0p-53; }

 private:
  std::mt19937_64 rng_;
};

// Six coordinates of a pose at time t: x, y, z (m), roll, pitch, yaw (rad).
using Profile = std::function<void(double t, double c[6])>;

inline dp::Demo demo_from_profile(const std::vector<double> &times, const Profile &profile) {
  std::vector<double> poses(7 * times.size());
  for (size_t i = 0; i < times.size(); ++i) {
    double c[6];
    profile(times[i], c);
    const Eigen::Quaterniond q(dp::rpy_to_matrix(c[3], c[4], c[5]));
    double *p = &poses[7 * i];
    p[0] = c[0], p[1] = c[1], p[2] = c[2];
    p[3] = q.w(), p[4] = q.x(), p[5] = q.y(), p[6] = q.z();
  }
  return dp::make_demo(poses.data(), times.data(), times.size());
}

inline std::vector<double> uniform_times(size_t n, double rate_hz = 30.0) {
  std::vector<double> t(n);
  for (size_t i = 0; i < n; ++i) t[i] = static_cast<double>(i) / rate_hz;
  return t;
}

// Spacing drawn uniformly in [0.5, 1.5] / rate: a tracker that drops and bunches frames.
inline std::vector<double> jittered_times(size_t n, uint64_t seed, double rate_hz = 30.0) {
  Gaussian g(seed);
  std::vector<double> t(n);
  double now = 0;
  for (size_t i = 0; i < n; ++i, now += (0.5 + g.uniform()) / rate_hz) t[i] = now;
  return t;
}

inline double sigmoid(double u) { return 1.0 / (1.0 + std::exp(-u)); }

// The paper's L insertion over [0, T]: tilt and slide towards the groove, a sharp
// pitch rotation about the contact point (the hard step 2, centred off the middle so
// that the derivative profile has no mirror symmetry), then a slower push down in z.
// Noise: sigma_m on positions, sigma_rad on angles (seeded).
inline Profile l_insertion(double T, double sigma_m = 0, double sigma_rad = 0, uint64_t seed = 1) {
  auto g = std::make_shared<Gaussian>(seed);
  return [=](double t, double c[6]) {
    const double u = t / T;
    c[0] = 0.08 * u + 0.01 * u * u + (*g)(sigma_m);
    c[1] = 0.004 * std::sin(1.3 * u) + (*g)(sigma_m);
    c[2] = 0.03 - 0.025 * sigmoid((u - 0.72) / 0.15) + (*g)(sigma_m);
    c[3] = 0.02 * u + (*g)(sigma_rad);
    c[4] = 0.6 * (1.0 - sigmoid((u - 0.43) / 0.08)) + 0.05 * u * u + (*g)(sigma_rad);
    c[5] = 0.3 + 0.01 * u + (*g)(sigma_rad);
  };
}

// Calls f and checks it throws dp::Error with `status` and a message containing `text`.
inline void expect_error(const std::function<void()> &f, dp_status status,
                         const std::string &text) {
  try {
    f();
    ADD_FAILURE() << "expected dp::Error " << status << " (" << text << ")";
  } catch (const dp::Error &e) {
    EXPECT_EQ(e.status(), status) << e.what();
    EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
  }
}

}  // namespace dp_test
