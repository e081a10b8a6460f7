#include "robot/joint_path.hpp"

#include <algorithm>
#include <cmath>

#include "core/stop.hpp"

namespace dp {
namespace {

// Corners straighter than this are kept as (negligible) kinks: no arc, no stop.
constexpr double straight_angle = 1e-7;
// Corners within this of a full reversal cannot be blended: the path stops there.
constexpr double reversal_margin = 1e-6;

}  // namespace

JointPath::JointPath(const double *waypoints, size_t n, int dof, double tolerance,
                     CallLimits *limits)
    : dof_(dof) {
  const char *doing = "building the blended joint path";
  std::vector<Eigen::VectorXd> pts;
  for (size_t i = 0; i < n; ++i) {
    stop_every(limits, i, doing);
    Eigen::VectorXd p = Eigen::Map<const Eigen::VectorXd>(waypoints + i * dof, dof);
    if (pts.empty() || (p - pts.back()).norm() > 1e-12) pts.push_back(std::move(p));
  }
  first_ = pts.empty() ? Eigen::VectorXd::Zero(dof) : pts.front();
  const size_t m = pts.size();
  if (m < 2) return;

  std::vector<Eigen::VectorXd> dir(m - 1);
  std::vector<double> len(m - 1);
  for (size_t j = 0; j + 1 < m; ++j) {
    stop_every(limits, j, doing);
    len[j] = (pts[j + 1] - pts[j]).norm();
    dir[j] = (pts[j + 1] - pts[j]) / len[j];
  }
  // Blend length (cut from each side), angle and stop flag of each interior corner.
  std::vector<double> cut(m, 0.0), angle(m, 0.0);
  std::vector<bool> stop(m, false);
  for (size_t i = 1; i + 1 < m; ++i) {
    stop_every(limits, i, doing);
    const double c = std::clamp(dir[i - 1].dot(dir[i]), -1.0, 1.0);
    angle[i] = std::acos(c);
    if (angle[i] < straight_angle) continue;
    if (angle[i] > M_PI - reversal_margin || tolerance <= 0) {
      stop[i] = true;
      continue;
    }
    const double half = angle[i] / 2;
    // The arc's midpoint lies cut * (1 - cos) / sin from the corner: keep that <= tolerance.
    cut[i] =
        std::min({len[i - 1] / 2, len[i] / 2, tolerance * std::sin(half) / (1 - std::cos(half))});
  }
  for (size_t j = 0; j + 1 < m; ++j) {
    stop_every(limits, j, doing);
    const Eigen::VectorXd a = pts[j] + cut[j] * dir[j];
    const Eigen::VectorXd b = pts[j + 1] - cut[j + 1] * dir[j];
    if ((b - a).norm() > 1e-15) add_line(a, b);
    if (stop[j + 1] && !pieces_.empty()) pieces_.back().stop_at_end = true;
    if (cut[j + 1] > 0)
      add_arc(b, dir[j], dir[j + 1], cut[j + 1] / std::tan(angle[j + 1] / 2), angle[j + 1]);
  }
}

JointPath::Piece &JointPath::append(bool arc, double length) {
  Piece p;
  p.arc = arc;
  p.s0 = length_;
  p.length = length;
  length_ += length;
  pieces_.push_back(std::move(p));
  return pieces_.back();
}

void JointPath::add_line(const Eigen::VectorXd &a, const Eigen::VectorXd &b) {
  const double l = (b - a).norm();
  Piece &p = append(false, l);
  p.start = a;
  p.dir = (b - a) / l;
}

void JointPath::add_arc(const Eigen::VectorXd &start, const Eigen::VectorXd &y1,
                        const Eigen::VectorXd &y2, double radius, double angle) {
  Piece &p = append(true, radius * angle);
  p.start = start;
  p.dir = y1;
  p.normal = (y2 - y1.dot(y2) * y1).normalized();
  p.radius = radius;
}

void JointPath::evaluate(size_t index, double s, double *q, double *dq, double *ddq) const {
  const Piece &p = pieces_[index];
  const double local = std::clamp(s - p.s0, 0.0, p.length);
  using Out = Eigen::Map<Eigen::VectorXd>;
  if (!p.arc) {
    if (q) Out(q, dof_) = p.start + local * p.dir;
    if (dq) Out(dq, dof_) = p.dir;
    if (ddq) Out(ddq, dof_).setZero();
    return;
  }
  const double r = p.radius, phi = local / r;
  const double c = std::cos(phi), sn = std::sin(phi), h = std::sin(phi / 2);
  if (q) Out(q, dof_) = p.start + (r * sn) * p.dir + (2 * r * h * h) * p.normal;
  if (dq) Out(dq, dof_) = c * p.dir + sn * p.normal;
  if (ddq) Out(ddq, dof_) = (c * p.normal - sn * p.dir) / r;
}

}  // namespace dp
