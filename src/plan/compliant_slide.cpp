#include "plan/compliant_slide.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "plan/contact_projection.hpp"

namespace dp::plan {

namespace {

// A step as (v, R w): translation and rotation vector (world frame, about the part's
// origin), the rotation scaled by the certified radius R so both parts are lengths.
struct Step {
  Vector6d u = Vector6d::Zero();
  double size() const { return u.head<3>().norm() + u.tail<3>().norm(); }
};

// The largest motion of a point of the part by step s from pose q (m): the rotation
// counts by the part's radius about its axis (radius_about), not by R.
double motion(const Step &s, const Eigen::Isometry3d &q, const Se3Options &o, double R) {
  const Eigen::Vector3d w = s.u.tail<3>() / R;
  const double angle = w.norm();
  const double turn =
      angle > 0 ? radius_about(o, q.linear().transpose() * (w / angle)) * angle : 0.0;
  return s.u.head<3>().norm() + turn;
}

Step step_toward(const Eigen::Isometry3d &q, const Eigen::Isometry3d &target, double R) {
  Step s;
  s.u.head<3>() = target.translation() - q.translation();
  const Eigen::AngleAxisd w(target.linear() * q.linear().transpose());
  s.u.tail<3>() = R * w.angle() * w.axis();
  return s;
}

Eigen::Isometry3d apply(const Eigen::Isometry3d &q, const Step &s, double R) {
  Eigen::Isometry3d out = q;
  out.translation() += s.u.head<3>();
  const Eigen::Vector3d w = s.u.tail<3>() / R;
  const double angle = w.norm();
  if (angle > 0) {
    out.linear() = (Eigen::AngleAxisd(angle, w / angle) * q.linear()).eval();
    // Keep the rotation orthonormal over thousands of steps.
    out.linear() = Eigen::Quaterniond(out.linear()).normalized().toRotationMatrix();
  }
  return out;
}

}  // namespace

SlideResult slide_toward(const Se3Setup &setup, const Eigen::Isometry3d &from,
                         const Eigen::Isometry3d &target, const StopCheck &stop,
                         const SlideOptions &o) {
  SlideResult r;
  r.path.push_back(from);
  const PoseChecker &checker = setup.checker();
  if (!checker.has_near_points()) {
    r.why = "no near-points function";
    return r;
  }
  const Se3Options &opts = setup.options();
  const double R = certified_radius(opts);
  const double L = setup.options().rotation_length;
  const bool target_valid = setup.is_valid(target) && checker.state_allowed(target);
  std::vector<NearPoints> near;
  std::vector<Vector6d> a;
  std::vector<double> b;
  Eigen::Isometry3d q = from;
  double best = se3_distance(q, target, L), last_finish_try = INFINITY;
  int idle = 0;
  // The step grows while whole steps pass (a part sliding along a straight hole needs
  // no short steps) and shrinks when a step had to be halved.
  double step = o.step;
  const double max_step = std::max(o.step, o.max_step);
  const double allowed = std::ceil(o.length_factor * best / o.step) + 20;
  const int max_steps = allowed < o.max_steps ? static_cast<int>(allowed) : o.max_steps;
  for (int k = 0; k < max_steps; ++k) {
    if (stop() || checker.interrupted()) {
      r.stopped = stop();
      r.why = "stopped";
      return r;
    }
    const double d = se3_distance(q, target, L);
    if (target_valid && d <= o.finish && d < 0.5 * last_finish_try) {
      last_finish_try = d;
      if (setup.check_motion(q, target)) {
        r.path.push_back(target);
        r.reached = true;
        r.why = "reached the target";
        return r;
      }
    }
    if (d <= 1e-9) {
      r.why = "at the target, which is not free";
      return r;
    }
    if (!checker.near_points(q, std::max(o.reach, step + o.keep), near)) {
      r.why = "the slide's pose collides";  // cannot happen after a certified edge
      return r;
    }
    if (near.size() > o.max_points) near.resize(o.max_points);
    a.clear();
    b.clear();
    for (const NearPoints &p : near) {
      const Eigen::Vector3d n = (p.point_object - p.point_obstacle) / p.distance;
      const Eigen::Vector3d arm = p.point_object - q.translation();
      Vector6d row;
      row.head<3>() = n;
      row.tail<3>() = arm.cross(n) / R;
      a.push_back(row);
      b.push_back(o.keep - p.distance);
    }
    // Three wishes, each projected onto the contacts and cut to one step: the step
    // straight at the target, its rotation alone and its translation alone. Against a
    // face the whole step is blocked, but its rotation (with a small retreat the
    // constraints add) is not: a peg turned at the mouth of a hole squares up first.
    // Tried in the order of the distance to the target they would leave.
    const Step whole = step_toward(q, target, R);
    std::vector<std::pair<double, Step>> tries;
    for (int part = 0; part < 3; ++part) {
      Step want = whole;
      if (part == 1) want.u.head<3>().setZero();
      if (part == 2) want.u.tail<3>().setZero();
      if (want.size() < 1e-12) continue;
      const double wanted = motion(want, q, opts, R);
      if (wanted > step) want.u *= step / wanted;
      Step got;
      got.u = project_onto_contacts(want.u, a, b);
      // What the contacts left of it, at full length once more (projected again: the
      // constraints hold along the way from 0, which is feasible, not beyond).
      double moves = motion(got, q, opts, R);
      if (moves > 1e-3 * step && moves < 0.5 * step) {
        got.u = project_onto_contacts(got.u * (step / moves), a, b);
        moves = motion(got, q, opts, R);
      }
      if (moves > step) got.u *= step / moves;
      if (moves <= 1e-3 * step) continue;
      tries.emplace_back(se3_distance(apply(q, got, R), target, L), got);
    }
    std::stable_sort(tries.begin(), tries.end(),
                     [](const auto &x, const auto &y) { return x.first < y.first; });
    bool moved = false;
    double scale = 1;  // of the step that passed
    for (auto &[unused, s] : tries) {
      scale = 1;
      for (int halving = 0; halving < 4; ++halving, s.u *= 0.5, scale *= 0.5) {
        const Eigen::Isometry3d next = apply(q, s, R);
        if (!checker.state_allowed(next) || !setup.check_motion(q, next)) continue;
        q = next;
        r.path.push_back(q);
        moved = true;
        break;
      }
      if (moved || checker.interrupted()) break;
    }
    if (moved) step = scale == 1 ? std::min(max_step, 2 * step) : std::max(o.step, step * scale);
    if (!moved) {
      r.why = checker.interrupted() ? "stopped" : "blocked: no step along the contacts is free";
      r.stopped = stop();
      return r;
    }
    const double now = se3_distance(q, target, L);
    if (now < best - o.progress * o.step) {
      best = now;
      idle = 0;
    } else if (++idle >= o.patience) {
      r.why = "no progress toward the target";
      return r;
    }
  }
  r.why = "step limit";
  return r;
}

}  // namespace dp::plan
