// A piecewise-linear joint path made smooth enough to traverse without stopping: each
// corner is replaced by a circular arc tangent to both segments (Kunz and Stilman, "Time-
// optimal trajectory generation for path following with bounded acceleration and
// velocity", RSS 2012), no farther than `tolerance` from the corner and using at most half
// of each segment. Parameterized by arc length s (joint-space norm). A corner that turns
// back on itself (within 1e-6 rad of pi) cannot be blended: the path stops there.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "core/deadline.hpp"

namespace dp {

class JointPath {
 public:
  struct Piece {
    bool arc = false;
    double s0 = 0.0, length = 0.0;
    // line: q = start + (s - s0) dir.  arc: q = start + r sin(phi) dir + 2 r sin^2(phi/2)
    // normal, phi = (s - s0) / r, with dir the tangent at the start and normal the unit
    // vector from the start towards the centre (this form stays exact when r is huge).
    Eigen::VectorXd start, dir, normal;
    double radius = 0.0;
    bool stop_at_end = false;  // the path must come to rest at the end of this piece
  };

  // waypoints: n * dof doubles, row-major, finite (unchecked). Consecutive duplicates are
  // dropped. tolerance >= 0 (0: no blends, every corner is a stop).
  // limits (may be null) is polled along the waypoints; throws TIMEOUT / CANCELLED.
  JointPath(const double *waypoints, size_t n, int dof, double tolerance,
            CallLimits *limits = nullptr);

  int dof() const { return dof_; }
  double length() const { return length_; }
  const std::vector<Piece> &pieces() const { return pieces_; }
  const Eigen::VectorXd &first() const { return first_; }

  // q, dq/ds, d2q/ds2 at s inside piece p (s clamped to it); outputs may be null.
  void evaluate(size_t p, double s, double *q, double *dq, double *ddq) const;

 private:
  void add_line(const Eigen::VectorXd &a, const Eigen::VectorXd &b);
  void add_arc(const Eigen::VectorXd &start, const Eigen::VectorXd &y1, const Eigen::VectorXd &y2,
               double radius, double angle);
  Piece &append(bool arc, double length);

  int dof_ = 0;
  double length_ = 0.0;
  Eigen::VectorXd first_;
  std::vector<Piece> pieces_;
};

}  // namespace dp
