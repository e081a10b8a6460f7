#include "robot/time_parameterization.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.hpp"
#include "core/pose.hpp"
#include "core/stop.hpp"
#include "robot/joint_path.hpp"

namespace dp {
namespace {

// Largest turn of an arc within one grid stage (rad).
constexpr double max_stage_turn = 0.01;
constexpr size_t max_samples = 100000000;
constexpr double tiny = 1e-12;

struct Grid {
  std::vector<double> s;      // N + 1 points
  std::vector<size_t> piece;  // piece of stage k = [s_k, s_k+1]
  std::vector<bool> rest;     // x must be 0 at point k
};

Grid make_grid(const JointPath &path, double step, CallLimits *limits) {
  Grid g;
  for (size_t p = 0; p < path.pieces().size(); ++p) {
    stop_every(limits, p, "laying out the timing grid");
    const JointPath::Piece &piece = path.pieces()[p];
    double stages = std::max(2.0, std::ceil(piece.length / step));
    if (piece.arc)
      stages = std::max(stages, std::ceil(piece.length / piece.radius / max_stage_turn));
    const size_t count = static_cast<size_t>(stages);
    for (size_t i = 0; i < count; ++i) {
      stop_every(limits, g.s.size(), "laying out the timing grid");
      g.s.push_back(piece.s0 + piece.length * static_cast<double>(i) / stages);
      g.piece.push_back(p);
      g.rest.push_back(i == 0 && (p == 0 || path.pieces()[p - 1].stop_at_end));
    }
  }
  g.s.push_back(path.length());
  g.piece.push_back(path.pieces().size() - 1);
  g.rest.push_back(true);
  return g;
}

// Bounds u <= a + b x (upper) or u >= a + b x (lower).
struct Bound {
  double a, b;
};

// The constraints of one stage on (u, x): bounds on u affine in x, and a cap on x.
class Stage {
 public:
  Stage(const JointPath &path, const Grid &g, size_t k, const TimingOptions &o) {
    const int n = path.dof();
    delta_ = g.s[k + 1] - g.s[k];
    std::vector<double> dq(n), ddq(n);
    path.evaluate(g.piece[k], g.s[k], nullptr, dq.data(), ddq.data());
    for (int i = 0; i < n; ++i) {
      if (std::abs(dq[i]) > tiny)
        x_cap_ = std::min(x_cap_, o.max_velocity[i] * o.max_velocity[i] / (dq[i] * dq[i]));
      add_acceleration(dq[i], ddq[i], o.max_acceleration[i]);
    }
    if (!path.pieces()[g.piece[k]].arc) return;
    // On an arc the direction turns within the stage: also impose the acceleration at its
    // end, where x = x_k + 2 delta u, i.e. (dq' + 2 delta ddq') u + ddq' x_k.
    path.evaluate(g.piece[k], g.s[k + 1], nullptr, dq.data(), ddq.data());
    for (int i = 0; i < n; ++i)
      add_acceleration(dq[i] + 2 * delta_ * ddq[i], ddq[i], o.max_acceleration[i]);
  }

  // Largest x from which some admissible u reaches [0, next_hi] at the next point.
  double max_x(double next_hi) const {
    double hi = x_cap_;
    const Bound up_next{next_hi / (2 * delta_), -1 / (2 * delta_)}, low_next{0, -1 / (2 * delta_)};
    const auto pair = [&hi](const Bound &up, const Bound &low) {
      // up.a + up.b x >= low.a + low.b x  <=>  (up.b - low.b) x >= low.a - up.a
      const double coef = up.b - low.b, rhs = low.a - up.a;
      if (coef < 0) hi = std::min(hi, rhs / coef);
    };
    for (const Bound &l : lower_) {
      for (const Bound &u : upper_) pair(u, l);
      pair(up_next, l);
    }
    for (const Bound &u : upper_) pair(u, low_next);
    pair(up_next, low_next);
    return std::max(0.0, hi);
  }

  // Largest admissible u at x that keeps the next point within [0, next_hi].
  double max_u(double x, double next_hi) const {
    double u = (next_hi - x) / (2 * delta_);
    for (const Bound &b : upper_) u = std::min(u, b.a + b.b * x);
    return u;
  }

  double delta() const { return delta_; }

 private:
  // |c u + d x| <= limit, as two one-sided constraints.
  void add_acceleration(double c, double d, double limit) {
    if (std::abs(c) <= tiny) {
      if (std::abs(d) > tiny) x_cap_ = std::min(x_cap_, limit / std::abs(d));
      return;
    }
    const Bound plus{limit / c, -d / c}, minus{-limit / c, -d / c};
    (c > 0 ? upper_ : lower_).push_back(plus);
    (c > 0 ? lower_ : upper_).push_back(minus);
  }

  double delta_ = 0.0;
  double x_cap_ = INFINITY;
  std::vector<Bound> upper_, lower_;
};

// x at every grid point: backward reachability, then the greedy forward pass.
std::vector<double> topp(const JointPath &path, const Grid &g, const TimingOptions &o) {
  const size_t N = g.s.size() - 1;
  std::vector<Stage> stages;
  stages.reserve(N);
  for (size_t k = 0; k < N; ++k) {
    stop_every(o.limits, k, "building the timing constraints");
    stages.emplace_back(path, g, k, o);
  }
  std::vector<double> hi(N + 1, 0.0);
  for (size_t k = N; k-- > 0;) {
    stop_every(o.limits, k, "the backward timing pass");
    hi[k] = g.rest[k] ? 0.0 : stages[k].max_x(hi[k + 1]);
  }
  std::vector<double> x(N + 1, 0.0);
  for (size_t k = 0; k < N; ++k) {
    stop_every(o.limits, k, "the forward timing pass");
    const double u = stages[k].max_u(x[k], hi[k + 1]);
    x[k + 1] = std::clamp(x[k] + 2 * stages[k].delta() * u, 0.0, hi[k + 1]);
  }
  return x;
}

void check_inputs(const double *waypoints, size_t n, int dof, const TimingOptions &o) {
  require(dof >= 1, DP_ERR_INVALID_ARGUMENT, "dof must be >= 1");
  require(n >= 2, DP_ERR_TOO_FEW_POSES,
          "a joint path needs at least 2 waypoints, got " + std::to_string(n));
  require(waypoints != nullptr, DP_ERR_NULL_POINTER, "waypoints is NULL");
  require_finite(waypoints, n * static_cast<size_t>(dof), "waypoints");
  const auto check_limits = [dof](const std::vector<double> &v, const char *name) {
    require(v.size() == static_cast<size_t>(dof), DP_ERR_INVALID_ARGUMENT,
            std::string(name) + " has " + std::to_string(v.size()) + " values, expected " +
                std::to_string(dof));
    require_finite(v.data(), v.size(), name);
    for (size_t i = 0; i < v.size(); ++i)
      require(v[i] > 0, DP_ERR_OUT_OF_RANGE,
              std::string(name) + "[" + std::to_string(i) + "] is " + std::to_string(v[i]) +
                  "; every joint needs a limit > 0");
  };
  check_limits(o.max_velocity, "max_velocity");
  check_limits(o.max_acceleration, "max_acceleration");
  require(std::isfinite(o.path_tolerance) && o.path_tolerance >= 0, DP_ERR_OUT_OF_RANGE,
          "path_tolerance must be finite and >= 0");
  require(std::isfinite(o.rate_hz) && o.rate_hz > 0 && o.rate_hz <= 1e6, DP_ERR_OUT_OF_RANGE,
          "rate_hz must be in (0, 1e6]");
  require(std::isfinite(o.grid_step) && o.grid_step >= 0, DP_ERR_OUT_OF_RANGE,
          "grid_step must be finite and >= 0");
}

// The profile: x at grid points and the time at each point.
struct Profile {
  std::vector<double> x, t;
};

Profile timed(const Grid &g, std::vector<double> x, CallLimits *limits) {
  Profile p;
  p.t.assign(x.size(), 0.0);
  for (size_t k = 0; k + 1 < x.size(); ++k) {
    stop_every(limits, k, "timing the profile");
    const double v = std::sqrt(x[k]) + std::sqrt(x[k + 1]);
    require(v > 0, DP_ERR_INTERNAL,
            "time parameterization stalled at s = " + std::to_string(g.s[k]));
    p.t[k + 1] = p.t[k] + 2 * (g.s[k + 1] - g.s[k]) / v;
  }
  p.x = std::move(x);
  return p;
}

// Samples the profile; returns the largest ratio of a velocity or sqrt(acceleration)
// ratio to its limit, which is the time stretch that would bring every sample in.
double sample(const JointPath &path, const Grid &g, const Profile &p, const TimingOptions &o,
              Trajectory &out) {
  const int n = path.dof();
  const double T = p.t.back();
  const double dt = 1.0 / o.rate_hz;
  require(T * o.rate_hz < static_cast<double>(max_samples), DP_ERR_OUT_OF_RANGE,
          "the trajectory lasts " + std::to_string(T) + " s: at " + std::to_string(o.rate_hz) +
              " Hz that is more than 10^8 samples");
  // Emptied but not freed: a later round writes into the pages this one touched.
  out.times.clear();
  out.positions.clear();
  out.velocities.clear();
  out.accelerations.clear();
  out.time_scaling = 1.0;
  out.dof = n;
  // The first sample is t = 0 at any rate: at 1e-300 Hz the tolerance 1e-9 dt alone
  // would exceed T (no t = 0), and dt = inf would make 0 * dt NaN.
  const double tolerance = 1e-9 * std::min(dt, T);
  // Arrays are reserved, not resized: resizing zero-fills them (3*10^5 samples of 15
  // joints are 108 MB, 50 ms of page faults no limit could interrupt); appending touches
  // each page inside the polled loop instead.
  out.times.reserve(static_cast<size_t>(T * o.rate_hz) + 2);
  for (size_t j = 0;; ++j) {
    stop_every(o.limits, j, "laying out the samples");
    const double t = j == 0 ? 0.0 : static_cast<double>(j) * dt;
    if (j > 0 && t >= T - tolerance) break;
    out.times.push_back(t);
  }
  out.times.push_back(T);
  const size_t count = out.times.size();
  out.positions.reserve(count * n);
  out.velocities.reserve(count * n);
  out.accelerations.reserve(count * n);
  std::vector<double> q(n), dq(n), ddq(n);
  double worst = 0.0;
  size_t k = 0;
  for (size_t j = 0; j < count; ++j) {
    stop_every(o.limits, j, "sampling the trajectory");
    const double t = out.times[j];
    while (k + 2 < p.t.size() && p.t[k + 1] <= t) ++k;
    const double delta = g.s[k + 1] - g.s[k];
    const double u = (p.x[k + 1] - p.x[k]) / (2 * delta);
    const double tau = std::min(t - p.t[k], p.t[k + 1] - p.t[k]);
    const double v0 = std::sqrt(p.x[k]);
    const double s = std::min(g.s[k] + v0 * tau + 0.5 * u * tau * tau, g.s[k + 1]);
    const double sdot = std::max(0.0, v0 + u * tau);
    path.evaluate(g.piece[k], s, q.data(), dq.data(), ddq.data());
    out.positions.insert(out.positions.end(), q.begin(), q.end());
    for (int i = 0; i < n; ++i) {
      const double v = dq[i] * sdot, a = dq[i] * u + ddq[i] * sdot * sdot;
      out.velocities.push_back(v);
      out.accelerations.push_back(a);
      worst = std::max(
          {worst, std::abs(v) / o.max_velocity[i], std::sqrt(std::abs(a) / o.max_acceleration[i])});
    }
  }
  out.duration = T;
  return worst;
}

}  // namespace

Trajectory time_parameterize(const double *waypoints, size_t n, int dof,
                             const TimingOptions &options) {
  check_inputs(waypoints, n, dof, options);
  const JointPath path(waypoints, n, dof, options.path_tolerance, options.limits);
  Trajectory out;
  if (path.pieces().empty()) {  // every waypoint is the same: stay there
    out.dof = dof;
    out.times = {0.0};
    out.positions.assign(path.first().data(), path.first().data() + dof);
    out.velocities.assign(dof, 0.0);
    out.accelerations.assign(dof, 0.0);
    return out;
  }
  const double step = options.grid_step > 0 ? options.grid_step : path.length() / 2000;
  const Grid grid = make_grid(path, step, options.limits);
  Profile profile = timed(grid, topp(path, grid, options), options.limits);
  // Stretch time until the delivered samples meet every limit (arc interiors only).
  double scaling = 1.0;
  for (int round = 0; round < 20; ++round) {
    const double worst = sample(path, grid, profile, options, out);
    if (worst <= 1.0) break;
    const double k = worst * (1 + 1e-12);
    scaling *= k;
    stop_if(options.limits, "stretching the profile");
    for (double &x : profile.x) x /= k * k;
    for (double &t : profile.t) t *= k;
  }
  out.time_scaling = scaling;
  return out;
}

}  // namespace dp
