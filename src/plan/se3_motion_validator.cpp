#include "plan/se3_motion_validator.hpp"

#include <algorithm>
#include <cmath>

namespace dp::plan {

namespace {

// Poses between two polls of the interrupt hook: a poll is a clock read, a pose check
// is a collision query; 8 keeps the poll cost negligible and the latency tiny.
constexpr std::size_t kPollEvery = 8;

struct Edge {
  Eigen::Vector3d p0, dp;
  Eigen::Quaterniond q0, q1;  // q1 on q0's hemisphere: slerp takes the short way
  std::size_t n;
  double sweep;  // largest point motion along the edge (m)

  Edge(const Eigen::Isometry3d &a, const Eigen::Isometry3d &b, const Se3Options &o)
      : p0(a.translation()),
        dp(b.translation() - a.translation()),
        q0(a.rotation()),
        q1(b.rotation()),
        n(edge_steps(a, b, o)),
        sweep(edge_sweep(a, b, o)) {
    if (q0.dot(q1) < 0) q1.coeffs() = -q1.coeffs();
  }

  Eigen::Isometry3d at(std::size_t i) const {
    if (i == n) return compose(p0 + dp, q1);
    return at_t(static_cast<double>(i) / static_cast<double>(n));
  }
  Eigen::Isometry3d at_t(double t) const { return compose(p0 + t * dp, q0.slerp(t, q1)); }

  static Eigen::Isometry3d compose(const Eigen::Vector3d &p, const Eigen::Quaterniond &q) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = q.normalized().toRotationMatrix();
    T.translation() = p;
    return T;
  }
};

// Point motion between the poses of the boolean pre-pass that runs before a clearance
// certification: a collision query costs a fraction of a distance query near contact,
// so an edge that collides is usually rejected without any distance query.
constexpr double kPrepassSpacing = 2e-3;

// Boolean checks of the interior of e at spacing kPrepassSpacing, coarse to fine.
bool prepass(const PoseChecker &checker, const Edge &e, std::size_t &checked) {
  const std::size_t n = static_cast<std::size_t>(std::ceil(e.sweep / kPrepassSpacing));
  if (n < 2) return true;
  std::size_t stride = 1;
  while (stride * 2 < n) stride *= 2;
  for (; stride >= 1; stride /= 2) {
    for (std::size_t i = stride; i < n; i += 2 * stride) {
      if (++checked % kPollEvery == 0 && checker.poll_interrupt()) return false;
      if (!checker.valid_inside(e.at_t(static_cast<double>(i) / static_cast<double>(n))))
        return false;
    }
    if (stride == 1) break;
  }
  return true;
}

// The finest interval (m of point motion) the clearance certification splits: below it
// two free end poses are accepted. 1e-4 x resolution (10 nm at the default 0.1 mm): an
// edge that grazes a corner for a few micrometres of its motion (a contact-following
// slide does that) is still proven free or found colliding, not passed by a discrete
// rule; the extra distance queries are spent only where the clearance is that small.
double finest_interval(const Se3Options &o) { return o.resolution * 1e-4; }

// The cap of a clearance query whose answer only has to exceed `need` (m): a hair above
// it, so that an answer at the cap passes the strict test, and never below a micrometre
// (far above the collision world's touching tolerance). The query skips every pair of
// triangles farther apart than the cap, which is most of them where the clearance is
// ample for the interval at hand.
double cap_for(double need) { return std::max(need, 0.0) * (1 + 1e-6) + 1e-6; }

// Certifies the edge by the clearance at its poses, each reduced by `margin`: an
// interval whose end clearances add up to more than the largest point motion across it
// is free (no point can come closer than the margin from either end); other intervals
// are halved, coarse first, down to finest_interval(). Exact wherever the clearance
// exceeds that, and never looser than the discrete rule at the resolution. A pose is
// admissible with clearance > 0 (margin 0) or >= margin (margin > 0).
bool bisect_by_clearance(const PoseChecker &checker, const Edge &e, const Eigen::Isometry3d &a,
                         const Eigen::Isometry3d &b, double margin, std::size_t &checked) {
  const double finest = finest_interval(checker.options());
  // d: the clearance less the margin, or at least `need` when it reaches that.
  auto reduced = [&](const Eigen::Isometry3d &T, double need, double &d) {
    d = checker.clearance(T, cap_for(need) + margin) - margin;
    return margin > 0 ? d >= 0 : d > 0;
  };
  struct Interval {
    double ta, da, tb, db;
  };
  if (!prepass(checker, e, checked)) return false;
  // A clearance of the whole sweep at a certifies the edge with any free b.
  double d0 = 0, d1 = 0;
  if (!reduced(a, e.sweep, d0) || !reduced(b, e.sweep - d0, d1)) return false;
  std::vector<Interval> todo{{0.0, d0, 1.0, d1}};
  while (!todo.empty()) {
    const Interval v = todo.back();
    todo.pop_back();
    const double motion = e.sweep * (v.tb - v.ta);
    if (v.da + v.db > motion || motion <= finest) continue;
    if (++checked % kPollEvery == 0 && checker.poll_interrupt()) return false;
    const double tm = 0.5 * (v.ta + v.tb);
    // Enough at the midpoint to pass both halves: no need to measure more.
    double dm = 0;
    if (!reduced(e.at_t(tm), 0.5 * motion - std::min(v.da, v.db), dm)) return false;
    // Depth first, the later half pushed first: the stack stays O(log n).
    todo.push_back({tm, dm, v.tb, v.db});
    todo.push_back({v.ta, v.da, tm, dm});
  }
  return true;
}

// The clearance certification of check_edge: b (at e.n) was found valid by the caller.
bool certify_by_clearance(const PoseChecker &checker, const Edge &e, const Eigen::Isometry3d &a,
                          std::size_t &checked) {
  if (!(e.sweep > 0)) return true;
  return bisect_by_clearance(checker, e, a, e.at(e.n), 0.0, checked);
}

// From a towards b by conservative advancement: from a pose with clearance d the next
// one lies max(d, finest_interval()) of point motion further. *last_valid_t gets the
// last pose known free.
bool advance_by_clearance(const PoseChecker &checker, const Edge &e, const Eigen::Isometry3d &a,
                          const Eigen::Isometry3d &b, double *last_valid_t, std::size_t &checked) {
  const Se3Options &o = checker.options();
  const double finest = finest_interval(o);
  // Clearance beyond the rest of the edge's sweep is not needed: the cap.
  double t = 0, d = checker.clearance(a, cap_for(e.sweep));
  while (true) {
    if (!(d > 0)) break;
    if (e.sweep <= 0) {
      t = 1.0;
    } else {
      const double next = std::min(1.0, t + std::max(d, finest) / e.sweep);
      if (++checked % kPollEvery == 0 && checker.poll_interrupt()) break;
      const Eigen::Isometry3d T = next >= 1.0 ? b : e.at_t(next);
      if (next >= 1.0 && !checker.in_bounds(T.translation())) break;
      const double dn = checker.clearance(T, cap_for((1.0 - next) * e.sweep));
      if (!(dn > 0)) break;
      t = next;
      d = dn;
    }
    if (t >= 1.0) {
      if (last_valid_t) *last_valid_t = 1.0;
      return true;
    }
  }
  if (last_valid_t) *last_valid_t = t;
  return false;
}

}  // namespace

Eigen::Isometry3d interpolate_pose(const Eigen::Isometry3d &a, const Eigen::Isometry3d &b,
                                   double t) {
  Eigen::Quaterniond q0(a.rotation()), q1(b.rotation());
  if (q0.dot(q1) < 0) q1.coeffs() = -q1.coeffs();
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = q0.slerp(t, q1).normalized().toRotationMatrix();
  T.translation() = a.translation() + t * (b.translation() - a.translation());
  return T;
}

double edge_sweep(const Eigen::Isometry3d &a, const Eigen::Isometry3d &b, double radius) {
  const double dt = (b.translation() - a.translation()).norm();
  const double dr =
      Eigen::Quaterniond(a.rotation()).angularDistance(Eigen::Quaterniond(b.rotation()));
  return dt + radius * dr;
}

double edge_sweep(const Eigen::Isometry3d &a, const Eigen::Isometry3d &b, const Se3Options &o) {
  const double dt = (b.translation() - a.translation()).norm();
  // Slerp turns about one axis, fixed in the part's frame.
  const Eigen::AngleAxisd turn(a.linear().transpose() * b.linear());
  const double dr = turn.angle();
  return dt + (dr > 0 ? radius_about(o, turn.axis()) * dr : 0.0);
}

std::size_t edge_steps(const Eigen::Isometry3d &a, const Eigen::Isometry3d &b,
                       const Se3Options &o) {
  const double dt = (b.translation() - a.translation()).norm();
  const double dr =
      Eigen::Quaterniond(a.rotation()).angularDistance(Eigen::Quaterniond(b.rotation()));
  double n = std::max(1.0, std::ceil(edge_sweep(a, b, o) / o.resolution));
  if (o.max_step_m > 0) n = std::max(n, std::ceil(dt / o.max_step_m));
  if (o.max_step_rad > 0) n = std::max(n, std::ceil(dr / o.max_step_rad));
  // An edge longer than the bounds' diagonal times 1e9 steps cannot be meant: clamp so
  // the count stays representable (the interrupt hook still ends such a check).
  return static_cast<std::size_t>(std::min(n, 1e15));
}

bool check_edge(const PoseChecker &checker, const Eigen::Isometry3d &a, const Eigen::Isometry3d &b,
                bool ordered, double *last_valid_t) {
  const Se3Options &o = checker.options();
  const Edge e(a, b, o);
  std::size_t checked = 0;
  auto ok = [&](std::size_t i) {
    if (++checked % kPollEvery == 0 && checker.poll_interrupt()) return false;
    return i == e.n ? checker.valid(e.at(i)) : checker.valid_inside(e.at(i));
  };

  if (ordered && checker.has_clearance())
    return advance_by_clearance(checker, e, a, b, last_valid_t, checked);
  if (ordered) {
    for (std::size_t i = 1; i <= e.n; ++i) {
      if (!ok(i)) {
        if (last_valid_t) *last_valid_t = static_cast<double>(i - 1) / static_cast<double>(e.n);
        return false;
      }
    }
    if (last_valid_t) *last_valid_t = 1.0;
    return true;
  }

  if (!ok(e.n)) return false;
  if (checker.has_clearance()) return certify_by_clearance(checker, e, a, checked);
  // Interior coarse to fine: index i is visited at the stride of its lowest set bit,
  // so each of 1..n-1 is checked exactly once, without a queue.
  std::size_t stride = 1;
  while (stride * 2 < e.n) stride *= 2;
  for (; stride >= 1; stride /= 2) {
    for (std::size_t i = stride; i < e.n; i += 2 * stride)
      if (!ok(i)) return false;
    if (stride == 1) break;
  }
  return true;
}

bool check_edge_clear(const PoseChecker &checker, const Eigen::Isometry3d &a,
                      const Eigen::Isometry3d &b, double margin) {
  const Edge e(a, b, checker.options());
  if (!checker.in_bounds(b.translation())) return false;
  std::size_t checked = 0;
  if (!checker.valid_inside(b)) return false;
  return bisect_by_clearance(checker, e, a, b, margin, checked);
}

Se3MotionValidator::Se3MotionValidator(ompl::base::SpaceInformation *si,
                                       std::shared_ptr<const PoseChecker> checker)
    : ompl::base::MotionValidator(si), checker_(std::move(checker)) {}

bool Se3MotionValidator::checkMotion(const ompl::base::State *s1,
                                     const ompl::base::State *s2) const {
  const bool ok = check_edge(*checker_, pose_of(s1), pose_of(s2), false);
  ok ? ++valid_ : ++invalid_;
  return ok;
}

bool Se3MotionValidator::checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                                     std::pair<ompl::base::State *, double> &lastValid) const {
  const Eigen::Isometry3d a = pose_of(s1), b = pose_of(s2);
  double t = 1.0;
  const bool ok = check_edge(*checker_, a, b, true, &t);
  if (!ok) {
    lastValid.second = t;
    if (lastValid.first) si_->getStateSpace()->interpolate(s1, s2, t, lastValid.first);
  }
  ok ? ++valid_ : ++invalid_;
  return ok;
}

}  // namespace dp::plan
