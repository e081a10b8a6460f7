// The slide's projection: the exact nearest motion that keeps every contact row, checked
// against a half-space by hand, against plain coordinate ascent run to convergence on
// nearly parallel rows like a slide's, and on rows that contradict each other.
#include "plan/contact_projection.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

namespace {

using dp::plan::project_onto_contacts;
using dp::plan::Vector6d;

// The reference: Hildreth's coordinate ascent, run until nothing changes.
Vector6d by_coordinate_ascent(const Vector6d &desired, const std::vector<Vector6d> &rows,
                              const std::vector<double> &bounds) {
  Vector6d u = desired;
  std::vector<double> lambda(rows.size(), 0.0);
  for (int sweep = 0; sweep < 200000; ++sweep) {
    double change = 0;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const double next =
          std::max(0.0, lambda[i] + (bounds[i] - rows[i].dot(u)) / rows[i].squaredNorm());
      change = std::max(change, std::abs(next - lambda[i]));
      u += (next - lambda[i]) * rows[i];
      lambda[i] = next;
    }
    if (change < 1e-15) break;
  }
  return u;
}

double worst_violation(const Vector6d &u, const std::vector<Vector6d> &rows,
                       const std::vector<double> &bounds) {
  double worst = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) worst = std::max(worst, bounds[i] - rows[i].dot(u));
  return worst;
}

TEST(ContactProjection, AMotionThatKeepsEveryContactIsReturnedAsItIs) {
  Vector6d want;
  want << 1e-4, 0, 0, 0, 2e-4, 0;
  Vector6d row = Vector6d::Zero();
  row[0] = 1;  // moving +x is allowed
  EXPECT_EQ(project_onto_contacts(want, {row}, {-1e-5}), want);
  EXPECT_EQ(project_onto_contacts(want, {}, {}), want);
}

TEST(ContactProjection, OneRowProjectsOntoItsPlane) {
  // A wall 0.05 mm ahead along x; the wanted motion goes 0.2 mm into it and 0.1 mm along.
  Vector6d want, row = Vector6d::Zero();
  want << 2e-4, 1e-4, 0, 0, 0, 0;
  row[0] = -1;  // -x . u >= -0.05 mm: at most 0.05 mm along +x
  const Vector6d u = project_onto_contacts(want, {row}, {-5e-5});
  EXPECT_NEAR(u[0], 5e-5, 1e-15);
  EXPECT_NEAR(u[1], 1e-4, 1e-15);
  for (int k = 2; k < 6; ++k) EXPECT_EQ(u[k], 0);
}

TEST(ContactProjection, MatchesCoordinateAscentOnNearlyParallelRows) {
  // As a slide sees them: dozens of rows from the triangle pairs of a few faces, their
  // normals within a few degrees of each other, torque parts from arms along the part.
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::uniform_real_distribution<double> gap(3e-5, 3e-4);
  for (int trial = 0; trial < 50; ++trial) {
    const int faces = 1 + trial % 4, per_face = 40;
    std::vector<Vector6d> rows;
    std::vector<double> bounds;
    for (int f = 0; f < faces; ++f) {
      Eigen::Vector3d n(noise(rng), noise(rng), noise(rng));
      n.normalize();
      for (int i = 0; i < per_face; ++i) {
        const Eigen::Vector3d ni =
            (n + 0.03 * Eigen::Vector3d(noise(rng), noise(rng), noise(rng))).normalized();
        const Eigen::Vector3d arm = 0.5 * Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
        Vector6d row;
        row << ni, arm.cross(ni);
        rows.push_back(row);
        bounds.push_back(3e-5 - gap(rng));  // keep 0.03 mm of each gap: u = 0 is feasible
      }
    }
    Vector6d want;
    for (int k = 0; k < 6; ++k) want[k] = 5e-4 * noise(rng);
    const Vector6d got = project_onto_contacts(want, rows, bounds);
    const Vector6d ref = by_coordinate_ascent(want, rows, bounds);
    EXPECT_LE(worst_violation(got, rows, bounds), 1e-12) << "trial " << trial;
    // Both are the unique minimiser; the reference is as exact as its convergence.
    EXPECT_LE((got - ref).norm(), 1e-9) << "trial " << trial;
    EXPECT_LE((got - want).norm(), (ref - want).norm() + 1e-12) << "trial " << trial;
  }
}

TEST(ContactProjection, ContradictoryRowsEndWithAFiniteMotion) {
  // x >= 1 mm and x <= -1 mm: no motion satisfies both; the call must still end.
  Vector6d want = Vector6d::Zero(), row = Vector6d::Zero();
  row[0] = 1;
  const Vector6d u = project_onto_contacts(want, {row, -row}, {1e-3, 1e-3});
  EXPECT_TRUE(u.allFinite());
}

}  // namespace
