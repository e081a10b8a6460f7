#include "plan/contact_projection.hpp"

#include <Eigen/QR>
#include <algorithm>
#include <cstddef>
#include <limits>

namespace dp::plan {
namespace {

// A violation smaller than this (m of motion along a row) is rounding: the slide's
// steps are 0.1 mm and more, and every step is certified afterwards.
constexpr double kFeasible = 1e-13;
// |z|^2 below this share of |row|^2: the row lies in the span of the active rows.
constexpr double kDependent = 1e-10;
// Adds and drops together; each is cheap, and a bound stops cycling on rounding.
constexpr int kMaxChanges = 200;
constexpr double kNever = std::numeric_limits<double>::infinity();  // a step length

}  // namespace

Vector6d project_onto_contacts(const Vector6d &desired, const std::vector<Vector6d> &rows,
                               const std::vector<double> &bounds) {
  Vector6d u = desired;
  std::vector<std::size_t> active;  // row indices, at most 6 that are independent
  std::vector<double> lambda;       // their multipliers (>= 0)
  int changes = 0;
  while (changes < kMaxChanges) {
    // The most violated row.
    std::size_t p = rows.size();
    double worst = -kFeasible;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const double s = rows[i].dot(u) - bounds[i];
      if (s < worst) {
        worst = s;
        p = i;
      }
    }
    if (p == rows.size()) return u;
    // Move along the part of row p the active rows leave free, trading their multipliers
    // (r per unit of p's), until p holds or an active multiplier reaches zero.
    double lambda_p = 0;
    while (true) {
      if (++changes > kMaxChanges) return u;
      const std::size_t k = active.size();
      Eigen::Matrix<double, 6, Eigen::Dynamic> N(6, static_cast<Eigen::Index>(k));
      for (std::size_t j = 0; j < k; ++j) N.col(static_cast<Eigen::Index>(j)) = rows[active[j]];
      Eigen::VectorXd r = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(k));
      Vector6d z = rows[p];
      if (k > 0) {
        // Least squares by QR, not the normal equations: nearly parallel rows would square
        // an already large condition number.
        r = N.householderQr().solve(rows[p]);
        z -= N * r;
      }
      double partial = kNever;
      std::size_t drop = k;
      for (std::size_t j = 0; j < k; ++j) {
        const double rj = r[static_cast<Eigen::Index>(j)];
        if (rj > 1e-12 && lambda[j] / rj < partial) {
          partial = lambda[j] / rj;
          drop = j;
        }
      }
      const double zz = z.squaredNorm();
      const bool free_direction = zz > kDependent * rows[p].squaredNorm();
      const double full = free_direction ? -(rows[p].dot(u) - bounds[p]) / zz : kNever;
      if (drop == k && !free_direction) return u;  // the rows contradict each other
      const double t = std::min(partial, full);
      if (free_direction) u += t * z;
      for (std::size_t j = 0; j < k; ++j) lambda[j] -= t * r[static_cast<Eigen::Index>(j)];
      lambda_p += t;
      if (t == full) {
        active.push_back(p);
        lambda.push_back(lambda_p);
        break;
      }
      active.erase(active.begin() + static_cast<std::ptrdiff_t>(drop));
      lambda.erase(lambda.begin() + static_cast<std::ptrdiff_t>(drop));
    }
  }
  return u;
}

}  // namespace dp::plan
