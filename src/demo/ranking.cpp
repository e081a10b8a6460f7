// Key-pose ranking: the coordinate series, validation of dp_rank_def, resolution of
// DP_COORD_AUTO, the fit and the ordering by |D_n|.
#include "demo/ranking.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numeric>
#include <string>

#include "core/error.hpp"
#include "core/log.hpp"
#include "core/pose.hpp"

namespace dp {
namespace {

constexpr double pi = 3.14159265358979323846;
// AUTO's fallback compares position spans with angle spans at 0.1 m per rad.
constexpr double metres_per_rad = 0.1;
// A pose's weight in a confidence-weighted fit is at least this (a weight must be > 0).
constexpr double min_fit_weight = 1e-3;

// Numbers in messages: "1e+12", "-1e-06", not std::to_string's fixed six decimals.
std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// Polls the call's limits; throws once they say stop.
class Poll {
 public:
  explicit Poll(CallLimits *limits) : limits_(limits) {}
  void now() const {
    if (!limits_) return;
    const dp_status s = limits_->poll();
    if (s != DP_OK)
      throw Error(s, s == DP_ERR_CANCELLED ? "ranking cancelled by should_stop"
                                           : "the time limit ran out while ranking");
  }
  // Every 4096th call: for loops over poses.
  void every(size_t i) const {
    if ((i & 4095) == 0) now();
  }

 private:
  CallLimits *limits_;
};

const char *coordinate_label(int c) {
  static const char *const names[] = {"auto", "x", "y", "z", "roll", "pitch", "yaw", "angle"};
  return names[c];
}

Eigen::Quaterniond quat_at(const Demo &demo, size_t i) {
  const double *q = &demo.poses7[7 * i + 3];
  return Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
}

// Removes 2*pi jumps: each step is replaced by its equivalent in [-pi, pi).
void unwrap(std::vector<double> &v, const std::function<void(size_t)> &every) {
  double previous_raw = v.empty() ? 0.0 : v[0];
  for (size_t i = 1; i < v.size(); ++i) {
    every(i);
    const double raw = v[i];
    const double step = raw - previous_raw;
    const double wrapped = step - 2 * pi * std::floor((step + pi) / (2 * pi));
    v[i] = v[i - 1] + wrapped;
    previous_raw = raw;
  }
}

// Geodesic rotation angle from the first pose, in [0, pi]; |w| picks the shorter way
// round whatever sign each quaternion was given with.
std::vector<double> angle_from_first(const Demo &demo, const std::function<void(size_t)> &every) {
  std::vector<double> out(demo.size());
  const Eigen::Quaterniond q0_inv = quat_at(demo, 0).conjugate();
  for (size_t i = 0; i < demo.size(); ++i) {
    every(i);
    const Eigen::Quaterniond d = q0_inv * quat_at(demo, i);
    out[i] = 2 * std::atan2(d.vec().norm(), std::abs(d.w()));
  }
  return out;
}

void require_finite_field(double v, const char *field) {
  require(std::isfinite(v), DP_ERR_NOT_FINITE,
          std::string("def->") + field + " is " + (std::isnan(v) ? "NaN" : "infinite") +
              "; expected a finite number");
}

void validate_fields(const dp_rank_def &def) {
  require(def.coordinate >= DP_COORD_AUTO && def.coordinate <= DP_COORD_ANGLE, DP_ERR_UNKNOWN_NAME,
          "def->coordinate is " + std::to_string(def.coordinate) +
              "; expected one of DP_COORD_AUTO (0) .. DP_COORD_ANGLE (7)");
  require(def.fit == DP_FIT_POLYNOMIAL || def.fit == DP_FIT_SPLINE, DP_ERR_UNKNOWN_NAME,
          "def->fit is " + std::to_string(def.fit) +
              "; expected DP_FIT_POLYNOMIAL (1) or DP_FIT_SPLINE (2)");
  require(def.degree >= 1 && def.degree <= 30, DP_ERR_OUT_OF_RANGE,
          "def->degree is " + std::to_string(def.degree) + "; expected 1..30");
  require(def.derivative == 1 || def.derivative == 2, DP_ERR_OUT_OF_RANGE,
          "def->derivative is " + std::to_string(def.derivative) + "; expected 1 or 2");
  require_finite_field(def.smoothing, "smoothing");
  require(def.smoothing >= 0, DP_ERR_OUT_OF_RANGE,
          "def->smoothing is " + num(def.smoothing) + "; expected >= 0");
  require_finite_field(def.min_range_m, "min_range_m");
  require(def.min_range_m >= 0, DP_ERR_OUT_OF_RANGE,
          "def->min_range_m is " + num(def.min_range_m) + "; expected >= 0");
  require_finite_field(def.min_range_rad, "min_range_rad");
  require(def.min_range_rad >= 0, DP_ERR_OUT_OF_RANGE,
          "def->min_range_rad is " + num(def.min_range_rad) + "; expected >= 0");
  require_finite_field(def.min_confidence, "min_confidence");
  require(def.min_confidence >= 0 && def.min_confidence <= 1, DP_ERR_OUT_OF_RANGE,
          "def->min_confidence is " + num(def.min_confidence) + "; expected 0..1");
}

// n: the poses the fit gets; left_out: those below def.min_confidence.
void validate_count(const dp_rank_def &def, size_t n, size_t left_out) {
  const std::string of = left_out == 0 ? std::string()
                                       : " (" + std::to_string(left_out) +
                                             " more are below def->min_confidence " +
                                             num(def.min_confidence) + ")";
  if (def.fit == DP_FIT_POLYNOMIAL)
    require(static_cast<size_t>(def.degree) < n, DP_ERR_TOO_FEW_POSES,
            "def->degree is " + std::to_string(def.degree) + " but the demonstration has only " +
                std::to_string(n) + " poses" + of + "; use a degree below " + std::to_string(n) +
                " or more poses");
  else
    require(n >= 3, DP_ERR_TOO_FEW_POSES,
            "def->fit is DP_FIT_SPLINE but the demonstration has only " + std::to_string(n) +
                " poses" + of + "; a smoothing spline needs at least 3");
}

// The poses the fit sees: all of them, or those at or above def.min_confidence; with
// their weights when the fit is confidence-weighted.
struct FitPoints {
  const std::vector<double> *demo_times = nullptr;  // the demonstration's (it outlives this)
  size_t left_out = 0;                              // poses below def.min_confidence
  std::vector<size_t> index;                        // with left_out > 0: the demo index of point k
  std::vector<double> own_times;                    // with left_out > 0: the points' times
  std::vector<double> weights;                      // empty: unweighted

  // No pointer into this struct itself: it is returned and may be moved.
  const std::vector<double> &times() const { return left_out > 0 ? own_times : *demo_times; }
  size_t size() const { return times().size(); }
  size_t demo_index(size_t k) const { return left_out > 0 ? index[k] : k; }
  // The values of a per-pose series at the points (the series itself when all are kept).
  std::vector<double> gather(const std::vector<double> &series, const Poll &poll) const {
    if (left_out == 0) return series;
    std::vector<double> out(index.size());
    for (size_t k = 0; k < index.size(); ++k) {
      poll.every(k);
      out[k] = series[index[k]];
    }
    return out;
  }
};

FitPoints fit_points(const Demo &demo, const dp_rank_def &def, const Poll &poll) {
  FitPoints p;
  p.demo_times = &demo.times;
  if (!demo.has_confidence()) return p;
  const size_t n = demo.size();
  if (def.min_confidence > 0) {
    for (size_t i = 0; i < n; ++i) {
      poll.every(i);
      if (demo.confidence[i] < def.min_confidence) ++p.left_out;
    }
  }
  if (p.left_out > 0) {
    p.index.reserve(n - p.left_out);
    p.own_times.reserve(n - p.left_out);
    for (size_t i = 0; i < n; ++i) {
      poll.every(i);
      if (demo.confidence[i] < def.min_confidence) continue;
      p.index.push_back(i);
      p.own_times.push_back(demo.times[i]);
    }
  }
  if (def.weight_by_confidence) {
    p.weights.resize(p.size());
    for (size_t k = 0; k < p.size(); ++k) {
      poll.every(k);
      p.weights[k] = std::max(demo.confidence[p.demo_index(k)], min_fit_weight);
    }
  }
  return p;
}

std::shared_ptr<const FittedCurve> fit(const FitPoints &points, const std::vector<double> &y,
                                       const dp_rank_def &def, const Poll &poll) {
  const auto checkpoint = [&poll] { poll.now(); };
  if (def.fit == DP_FIT_SPLINE)
    return fit_smoothing_spline(points.times(), y, def.smoothing, checkpoint, points.weights);
  return fit_polynomial(points.times(), y, def.degree, checkpoint, points.weights);
}

// curve.evaluate over every time, in chunks with a poll between them.
void evaluate_polled(const FittedCurve &curve, const std::vector<double> &t, int order, double *out,
                     const Poll &poll) {
  constexpr size_t chunk = 4096;
  for (size_t i = 0; i < t.size(); i += chunk) {
    poll.now();
    curve.evaluate(t.data() + i, std::min(chunk, t.size() - i), order, out + i);
  }
}

struct Candidate {
  int coordinate = DP_COORD_X;
  std::vector<double> values;  // at every pose
  std::shared_ptr<const FittedCurve> curve;
  std::vector<double> fitted;  // at the fit's points
};

Candidate make_candidate(const Demo &demo, const FitPoints &points, int coordinate,
                         const dp_rank_def &def, const Poll &poll) {
  poll.now();
  Candidate c{coordinate,
              coordinate_series(demo, coordinate, [&poll](size_t i) { poll.every(i); }),
              nullptr,
              {}};
  poll.now();
  c.curve = fit(points, points.gather(c.values, poll), def, poll);
  poll.now();
  c.fitted.resize(points.size());
  evaluate_polled(*c.curve, points.times(), 0, c.fitted.data(), poll);
  poll.now();
  return c;
}

// DP_COORD_AUTO as documented in dp_rank_def: the coordinate whose change is most
// concentrated in time, among those that move enough to matter.
Candidate resolve_auto(const Demo &demo, const FitPoints &points, const dp_rank_def &def,
                       const Poll &poll) {
  Candidate best, widest;
  double best_score = -1, widest_span = -1;
  std::vector<double> slope(points.size());
  for (int c = DP_COORD_X; c <= DP_COORD_YAW; ++c) {
    Candidate cand = make_candidate(demo, points, c, def, poll);
    double lo = INFINITY, hi = -INFINITY;
    for (size_t i = 0; i < cand.fitted.size(); ++i) {
      poll.every(i);
      lo = std::min(lo, cand.fitted[i]);
      hi = std::max(hi, cand.fitted[i]);
    }
    const double span = hi - lo;
    const bool angle = c >= DP_COORD_ROLL;
    const double comparable_span = angle ? span : span / metres_per_rad;
    const bool wide = span > 0 && span >= (angle ? def.min_range_rad : def.min_range_m);
    double score = -1;
    if (wide) {
      evaluate_polled(*cand.curve, points.times(), 1, slope.data(), poll);
      double peak = 0;
      for (size_t i = 0; i < slope.size(); ++i) {
        poll.every(i);
        peak = std::max(peak, std::abs(slope[i]));
      }
      score = peak / span;
    }
    // Strict comparisons keep the earlier coordinate on ties.
    const bool is_best = wide && score > best_score;
    const bool is_widest = comparable_span > widest_span;
    if (is_best) best_score = score;
    if (is_widest) widest_span = comparable_span;
    if (is_best && is_widest)
      best = widest = std::move(cand);
    else if (is_best)
      best = std::move(cand);
    else if (is_widest)
      widest = std::move(cand);
  }
  if (best_score >= 0) return best;
  // A still demonstration (a frozen tracker, the fixed part tracked against itself)
  // ranks its noise: say so, the ranking is still returned as documented.
  const bool angle = widest.coordinate >= DP_COORD_ROLL;
  log(DP_LOG_WARNING, "ranking: no coordinate of the demonstration spans min_range_m (" +
                          num(def.min_range_m) + " m) or min_range_rad (" + num(def.min_range_rad) +
                          " rad); ranked by the widest, " + coordinate_label(widest.coordinate) +
                          " (span " + num(angle ? widest_span : widest_span * metres_per_rad) +
                          (angle ? " rad" : " m") +
                          "): the key poses of a demonstration this still reflect its noise");
  return widest;
}

}  // namespace

std::vector<double> coordinate_series(const Demo &demo, int coordinate,
                                      const std::function<void(size_t)> &every_or_empty) {
  const std::function<void(size_t)> every = every_or_empty ? every_or_empty : [](size_t) {};
  const size_t n = demo.size();
  std::vector<double> v(n);
  switch (coordinate) {
    case DP_COORD_X:
    case DP_COORD_Y:
    case DP_COORD_Z:
      for (size_t i = 0; i < n; ++i) {
        every(i);
        v[i] = demo.poses7[7 * i + (coordinate - DP_COORD_X)];
      }
      return v;
    case DP_COORD_ROLL:
    case DP_COORD_PITCH:
    case DP_COORD_YAW:
      for (size_t i = 0; i < n; ++i) {
        every(i);
        v[i] = matrix_to_rpy(quat_at(demo, i).toRotationMatrix())[coordinate - DP_COORD_ROLL];
      }
      unwrap(v, every);
      return v;
    case DP_COORD_ANGLE:
      return angle_from_first(demo, every);
    default:
      throw Error(DP_ERR_UNKNOWN_NAME, "coordinate " + std::to_string(coordinate) +
                                           " has no series; expected DP_COORD_X .. DP_COORD_ANGLE");
  }
}

Ranking rank_demo(const Demo &demo, const dp_rank_def &def, CallLimits *limits) {
  validate_fields(def);
  const Poll poll(limits);
  const FitPoints points = fit_points(demo, def, poll);
  const size_t n = points.size();
  validate_count(def, n, points.left_out);
  Candidate chosen = def.coordinate == DP_COORD_AUTO
                         ? resolve_auto(demo, points, def, poll)
                         : make_candidate(demo, points, def.coordinate, def, poll);

  // d, fitted and the RMS are over the fit's points; k is a point, i its pose.
  std::vector<double> d(n);
  evaluate_polled(*chosen.curve, points.times(), def.derivative, d.data(), poll);
  double sq = 0;
  for (size_t k = 0; k < n; ++k) {
    poll.every(k);
    const size_t i = points.demo_index(k);
    if (!std::isfinite(d[k]) || !std::isfinite(chosen.fitted[k]))
      throw Error(DP_ERR_NOT_FINITE, std::string("the fitted ") +
                                         coordinate_label(chosen.coordinate) +
                                         " curve is not finite at pose " + std::to_string(i) +
                                         "; lower def->degree or def->smoothing");
    const double r = chosen.values[i] - chosen.fitted[k];
    sq += r * r;
  }

  std::vector<size_t> order(n);
  std::iota(order.begin(), order.end(), size_t{0});
  // The sort (n log n comparisons) polls too; throwing out of it is allowed.
  size_t comparisons = 0;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    poll.every(++comparisons);
    return std::abs(d[a]) > std::abs(d[b]);
  });

  Ranking r;
  r.coordinate = chosen.coordinate;
  r.derivative_order = def.derivative;
  r.times = demo.times;
  r.fit_rms = std::sqrt(sq / static_cast<double>(n));
  r.keyposes.reserve(n);
  for (size_t k : order) {
    poll.every(r.keyposes.size());
    const size_t i = points.demo_index(k);
    r.keyposes.push_back(KeyPose{i, demo.times[i], chosen.values[i], chosen.fitted[k], d[k]});
  }
  r.values = std::move(chosen.values);
  r.curve = std::move(chosen.curve);
  return r;
}

}  // namespace dp
