// Time parameterization: limits at every sample, positions on the (blended) path, the
// analytic optimum on a straight segment, consistency of positions, velocities and
// accelerations, stops at reversals, and bad inputs.
#include "robot/time_parameterization.hpp"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <random>

#include "core/error.hpp"
#include "robot/joint_path.hpp"
#include "robot_data.hpp"

namespace {

using dp_test::expect_error;

dp::TimingOptions limits(int dof, double v, double a) {
  dp::TimingOptions o;
  o.max_velocity.assign(dof, v);
  o.max_acceleration.assign(dof, a);
  return o;
}

// Distance from q to the polyline through the waypoints.
double distance_to_polyline(const std::vector<double> &w, int dof, const double *q) {
  const Eigen::Map<const Eigen::VectorXd> p(q, dof);
  double best = INFINITY;
  for (size_t i = 0; i + 1 < w.size() / dof; ++i) {
    const Eigen::Map<const Eigen::VectorXd> a(&w[i * dof], dof), b(&w[(i + 1) * dof], dof);
    const Eigen::VectorXd d = b - a;
    const double t =
        d.squaredNorm() > 0 ? std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
    best = std::min(best, (a + t * d - p).norm());
  }
  return best;
}

// Every property a delivered trajectory must have.
void expect_valid(const dp::Trajectory &tr, const std::vector<double> &w, int dof,
                  const dp::TimingOptions &o) {
  const size_t n = tr.count();
  ASSERT_GE(n, 2u);
  ASSERT_EQ(tr.positions.size(), n * dof);
  EXPECT_EQ(tr.times.front(), 0.0);
  EXPECT_DOUBLE_EQ(tr.times.back(), tr.duration);
  for (size_t j = 1; j < n; ++j) {
    const double dt = tr.times[j] - tr.times[j - 1];
    EXPECT_GT(dt, 0);
    if (j + 1 < n)
      EXPECT_NEAR(dt, 1 / o.rate_hz, 1e-9);
    else
      EXPECT_LE(dt, 1 / o.rate_hz + 1e-9);
  }
  const size_t last = (n - 1) * dof, m = w.size() / dof;
  for (int i = 0; i < dof; ++i) {
    EXPECT_NEAR(tr.positions[i], w[i], 1e-12);
    EXPECT_NEAR(tr.positions[last + i], w[(m - 1) * dof + i], 1e-9);
    EXPECT_NEAR(tr.velocities[i], 0, 1e-12);
    EXPECT_NEAR(tr.velocities[last + i], 0, 1e-9);
  }
  double worst_v = 0, worst_a = 0, worst_path = 0;
  for (size_t j = 0; j < n; ++j) {
    for (int i = 0; i < dof; ++i) {
      worst_v = std::max(worst_v, std::abs(tr.velocities[j * dof + i]) / o.max_velocity[i]);
      worst_a = std::max(worst_a, std::abs(tr.accelerations[j * dof + i]) / o.max_acceleration[i]);
    }
    worst_path = std::max(worst_path, distance_to_polyline(w, dof, &tr.positions[j * dof]));
  }
  EXPECT_LE(worst_v, 1 + 1e-9);
  EXPECT_LE(worst_a, 1 + 1e-9);
  EXPECT_LE(worst_path, o.path_tolerance + 1e-9);
  // Velocities are the derivative of positions: trapezoidal integration of the sampled
  // velocities between samples reproduces the displacement (to second order in dt).
  double worst_int = 0;
  for (size_t j = 1; j < n; ++j) {
    const double dt = tr.times[j] - tr.times[j - 1];
    for (int i = 0; i < dof; ++i) {
      const double dq = tr.positions[j * dof + i] - tr.positions[(j - 1) * dof + i];
      const double est = 0.5 * dt * (tr.velocities[j * dof + i] + tr.velocities[(j - 1) * dof + i]);
      worst_int = std::max(worst_int, std::abs(dq - est));
    }
  }
  const double amax = *std::max_element(o.max_acceleration.begin(), o.max_acceleration.end());
  EXPECT_LE(worst_int, amax / (o.rate_hz * o.rate_hz) + 1e-12);
}

// One joint, one straight segment: the optimum is the trapezoid (or triangle) profile,
// T = L / v + v / a (or 2 sqrt(L / a)).
TEST(TimeParameterization, StraightSegmentIsTheAnalyticOptimum) {
  for (const auto &[L, v, a] : {std::tuple{1.0, 0.5, 2.0}, std::tuple{0.1, 2.0, 1.0}}) {
    const std::vector<double> w = {0.2, 0.2 + L};
    const dp::TimingOptions o = limits(1, v, a);
    const dp::Trajectory tr = dp::time_parameterize(w.data(), 2, 1, o);
    const double T = L >= v * v / a ? L / v + v / a : 2 * std::sqrt(L / a);
    EXPECT_NEAR(tr.duration, T, 2e-3 * T) << L;
    EXPECT_LE(tr.duration, T * 1.002);
    EXPECT_GE(tr.duration, T * (1 - 1e-9));  // nothing beats the optimum
    EXPECT_LE(tr.time_scaling, 1 + 1e-9);    // rounding only: lines meet limits exactly
    expect_valid(tr, w, 1, o);
  }
}

// The slowest joint governs a straight segment in joint space.
TEST(TimeParameterization, SlowestJointGovernsASegment) {
  const std::vector<double> w = {0, 0, 0, 1.0, -2.0, 0.5};
  dp::TimingOptions o;
  o.max_velocity = {1.0, 1.0, 1.0};
  o.max_acceleration = {10.0, 10.0, 10.0};
  const dp::Trajectory tr = dp::time_parameterize(w.data(), 2, 3, o);
  const double T = 2.0 / 1.0 + 1.0 / 10.0;  // joint 1 moves 2 rad
  EXPECT_NEAR(tr.duration, T, 2e-3 * T);
  expect_valid(tr, w, 3, o);
}

TEST(TimeParameterization, RandomPathsMeetLimitsAndStayOnThePath) {
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> u(-1, 1), pos(0.2, 2.0);
  for (int k = 0; k < 30; ++k) {
    const int dof = 2 + k % 6;
    const int n = 2 + k % 9;
    std::vector<double> w(n * dof);
    for (double &x : w) x = 1.5 * u(rng);
    dp::TimingOptions o;
    for (int i = 0; i < dof; ++i) {
      o.max_velocity.push_back(pos(rng));
      o.max_acceleration.push_back(2 * pos(rng));
    }
    o.path_tolerance = k % 3 == 0 ? 0.0 : 0.05;
    o.rate_hz = k % 2 ? 100 : 250;
    const dp::Trajectory tr = dp::time_parameterize(w.data(), n, dof, o);
    SCOPED_TRACE("path " + std::to_string(k));
    expect_valid(tr, w, dof, o);
    EXPECT_LE(tr.time_scaling, 1.001);
  }
}

// A dense path like IK along an object path: many short segments, small turns.
TEST(TimeParameterization, DensePathDoesNotStopAtEveryWaypoint) {
  const int dof = 6, n = 400;
  std::vector<double> w(n * dof);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < dof; ++i) w[j * dof + i] = std::sin(0.01 * j * (i + 1)) * 0.8;
  dp::TimingOptions o = limits(dof, 1.0, 3.0);
  o.path_tolerance = 0.01;
  const dp::Trajectory tr = dp::time_parameterize(w.data(), n, dof, o);
  expect_valid(tr, w, dof, o);
  // Moving at a fair fraction of the speed limit in the middle: no stop-and-go.
  double peak = 0;
  for (size_t j = tr.count() / 4; j < 3 * tr.count() / 4; ++j) {
    double speed = 0;
    for (int i = 0; i < dof; ++i) speed = std::max(speed, std::abs(tr.velocities[j * dof + i]));
    EXPECT_GT(speed, 0.05) << "stopped at t = " << tr.times[j];
    peak = std::max(peak, speed);
  }
  EXPECT_GT(peak, 0.5);
}

// A path that turns back on itself must come to rest at the turn.
TEST(TimeParameterization, ReversalStopsAtTheTurn) {
  const std::vector<double> w = {0, 1, 0.5};
  const dp::TimingOptions o = limits(1, 1.0, 4.0);
  const dp::Trajectory tr = dp::time_parameterize(w.data(), 3, 1, o);
  expect_valid(tr, w, 1, o);
  const double peak = *std::max_element(tr.positions.begin(), tr.positions.end());
  EXPECT_NEAR(peak, 1.0, 1e-4);
  // Two optimal segments: 1 rad (1/1 + 1/4 s) and 0.5 rad (0.5 + 0.25 s).
  EXPECT_NEAR(tr.duration, 1.25 + 0.75, 5e-3);
}

TEST(TimeParameterization, BlendsStayWithinTheTolerance) {
  const std::vector<double> w = {0, 0, 1, 0, 1, 1};
  for (double tol : {0.001, 0.02, 0.1}) {
    dp::TimingOptions o = limits(2, 1.0, 1.0);
    o.path_tolerance = tol;
    o.rate_hz = 1000;
    const dp::Trajectory tr = dp::time_parameterize(w.data(), 3, 2, o);
    expect_valid(tr, w, 2, o);
    // The corner (1, 0) is cut by at most tol, and actually approached that closely.
    double nearest = INFINITY;
    for (size_t j = 0; j < tr.count(); ++j)
      nearest = std::min(nearest, std::hypot(tr.positions[2 * j] - 1, tr.positions[2 * j + 1]));
    EXPECT_LE(nearest, tol + 1e-3);
  }
}

TEST(TimeParameterization, JointPathGeometry) {
  const std::vector<double> w = {0, 0, 1, 0, 1, 1};
  const dp::JointPath path(w.data(), 3, 2, 0.05);
  ASSERT_EQ(path.pieces().size(), 3u);
  EXPECT_TRUE(path.pieces()[1].arc);
  // Continuous position and tangent at every piece boundary.
  for (size_t p = 0; p + 1 < path.pieces().size(); ++p) {
    const double s = path.pieces()[p + 1].s0;
    double q0[2], q1[2], d0[2], d1[2];
    path.evaluate(p, s, q0, d0, nullptr);
    path.evaluate(p + 1, s, q1, d1, nullptr);
    EXPECT_NEAR(std::hypot(q0[0] - q1[0], q0[1] - q1[1]), 0, 1e-12);
    EXPECT_NEAR(std::hypot(d0[0] - d1[0], d0[1] - d1[1]), 0, 1e-12);
  }
  double mid[2];
  const auto &arc = path.pieces()[1];
  path.evaluate(1, arc.s0 + arc.length / 2, mid, nullptr, nullptr);
  EXPECT_NEAR(std::hypot(mid[0] - 1, mid[1]), 0.05, 1e-12);  // deviation = tolerance
}

TEST(TimeParameterization, SinglePointPathStaysPut) {
  const std::vector<double> w = {0.3, 0.4, 0.3, 0.4};
  const dp::Trajectory tr = dp::time_parameterize(w.data(), 2, 2, limits(2, 1, 1));
  ASSERT_EQ(tr.count(), 1u);
  EXPECT_EQ(tr.duration, 0.0);
  EXPECT_EQ(tr.positions, std::vector<double>({0.3, 0.4}));
}

TEST(TimeParameterization, BadInputs) {
  const std::vector<double> w = {0, 0, 1, 1};
  expect_error([&] { dp::time_parameterize(w.data(), 1, 2, limits(2, 1, 1)); },
               DP_ERR_TOO_FEW_POSES, "at least 2 waypoints");
  dp::TimingOptions o = limits(2, 1, 1);
  o.max_velocity[1] = 0;
  expect_error([&] { dp::time_parameterize(w.data(), 2, 2, o); }, DP_ERR_OUT_OF_RANGE,
               "max_velocity[1] is 0.000000; every joint needs a limit > 0");
  o = limits(2, 1, 1);
  o.max_acceleration = {1};
  expect_error([&] { dp::time_parameterize(w.data(), 2, 2, o); }, DP_ERR_INVALID_ARGUMENT,
               "max_acceleration has 1 values, expected 2");
  o = limits(2, 1, 1);
  o.max_acceleration[0] = NAN;
  expect_error([&] { dp::time_parameterize(w.data(), 2, 2, o); }, DP_ERR_NOT_FINITE,
               "max_acceleration");
  o = limits(2, 1, 1);
  o.rate_hz = 0;
  expect_error([&] { dp::time_parameterize(w.data(), 2, 2, o); }, DP_ERR_OUT_OF_RANGE, "rate_hz");
  o = limits(2, 1e-9, 1);
  expect_error([&] { dp::time_parameterize(w.data(), 2, 2, o); }, DP_ERR_OUT_OF_RANGE,
               "10^8 samples");
  const std::vector<double> nan_w = {0, 0, NAN, 1};
  expect_error([&] { dp::time_parameterize(nan_w.data(), 2, 2, limits(2, 1, 1)); },
               DP_ERR_NOT_FINITE, "waypoints");
}

}  // namespace
