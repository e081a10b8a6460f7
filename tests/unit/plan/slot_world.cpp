#include "slot_world.hpp"

#include <fcl/geometry/shape/box.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/pose.hpp"

namespace dp::test {

bool box_overlaps(const Eigen::Isometry3d &T, const Eigen::Vector3d &eb, const Aabb &box) {
  const Eigen::Vector3d ea = 0.5 * (box.hi - box.lo);
  const Eigen::Vector3d t = T.translation() - 0.5 * (box.hi + box.lo);
  const Eigen::Matrix3d R = T.linear();
  const Eigen::Matrix3d A = R.cwiseAbs().array() + 1e-12;  // robust for parallel edges
  for (int i = 0; i < 3; ++i)
    if (std::abs(t[i]) > ea[i] + eb.dot(A.row(i))) return false;
  for (int j = 0; j < 3; ++j)
    if (std::abs(t.dot(R.col(j))) > ea.dot(A.col(j)) + eb[j]) return false;
  for (int i = 0; i < 3; ++i) {
    const int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
    for (int j = 0; j < 3; ++j) {
      const int j1 = (j + 1) % 3, j2 = (j + 2) % 3;
      const double ra = ea[i1] * A(i2, j) + ea[i2] * A(i1, j);
      const double rb = eb[j1] * A(i, j2) + eb[j2] * A(i, j1);
      if (std::abs(t[i2] * R(i1, j) - t[i1] * R(i2, j)) > ra + rb) return false;
    }
  }
  return true;
}

SlotWorld::SlotWorld() {
  const double w = wall_half_thickness, sw = slot_half_width, sh = slot_half_height, E = 1.0;
  blocks = {
      {{-w, -E, sh}, {w, E, E}},      // above the slot
      {{-w, -E, -E}, {w, E, -sh}},    // below
      {{-w, -E, -sh}, {w, -sw, sh}},  // left
      {{-w, sw, -sh}, {w, E, sh}},    // right
  };
}

bool SlotWorld::valid_with_margin(const Eigen::Isometry3d &T, double margin) const {
  for (const Aabb &b : blocks) {
    Aabb s = b;
    s.lo.array() += margin;
    s.hi.array() -= margin;
    if (box_overlaps(T, bar_half, s)) return false;
  }
  return true;
}

bool SlotWorld::valid(const Eigen::Isometry3d &T) const {
  ++calls;
  return valid_with_margin(T, 0.0);
}

plan::Se3Options SlotWorld::options() const {
  plan::Se3Options o;
  o.position_min = {-0.2, -0.15, -0.15};
  o.position_max = {0.2, 0.15, 0.15};
  o.rotation_length = 0.05;  // the bar's half length: its radius about the centre
  return o;
}

Eigen::Isometry3d pose(double x, double y, double z, double roll, double pitch, double yaw) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = rpy_to_matrix(roll, pitch, yaw);
  T.translation() = Eigen::Vector3d(x, y, z);
  return T;
}

Eigen::Isometry3d SlotWorld::start() const { return pose(-0.12, 0, 0.0, 0, 0, 0); }
Eigen::Isometry3d SlotWorld::goal() const { return pose(0.12, 0, 0.0, 0, 0, 0); }

std::vector<plan::Candidate> SlotWorld::demonstration() const {
  // Phases: lie down at x = -0.12 .. -0.10 (pitch 0 -> 90 deg), slide to x = +0.10,
  // stand up at x = +0.10 .. +0.12. 10 + 20 + 10 poses.
  std::vector<plan::Candidate> d;
  auto add = [&](double x, double pitch) {
    const std::size_t i = d.size();
    d.push_back({pose(x, 0.002, 0.001, 0, pitch, 0), static_cast<double>(i) / 30.0, i});
  };
  for (int i = 0; i < 10; ++i) add(-0.12 + 0.002 * i, M_PI / 2 * i / 9.0);
  for (int i = 1; i <= 20; ++i) add(-0.10 + 0.2 * i / 21.0, M_PI / 2);
  for (int i = 0; i < 10; ++i) add(0.10 + 0.002 * i, M_PI / 2 * (9 - i) / 9.0);
  return d;
}

std::vector<plan::Candidate> SlotWorld::ranked_candidates() const {
  // A plausible ranking: the pose in the middle of the slot, then the poses that enter
  // and leave it, then every other pose in demonstration order.
  const std::vector<plan::Candidate> d = demonstration();
  std::vector<plan::Candidate> r = {d[19], d[10], d[29]};
  for (const auto &c : d)
    if (c.index != 19 && c.index != 10 && c.index != 29) r.push_back(c);
  return r;
}

plan::PoseValidity SlotWorld::validity() const {
  return [this](const Eigen::Isometry3d &T) { return valid(T); };
}

double SlotWorld::clearance(const Eigen::Isometry3d &T) const {
  if (!valid_with_margin(T, 0.0)) return 0;
  const fcl::Boxd bar(2 * bar_half);
  const fcl::DistanceRequestd request(false);
  double best = std::numeric_limits<double>::infinity();
  for (const Aabb &b : blocks) {
    const fcl::Boxd block(b.hi - b.lo);
    fcl::Transform3d at = fcl::Transform3d::Identity();
    at.translation() = (b.lo + b.hi) / 2;
    fcl::DistanceResultd r;
    fcl::distance(&bar, fcl::Transform3d(T.matrix()), &block, at, request, r);
    // GJK is exact to about 1e-9 m: keep a lower bound, as the library does.
    best = std::min(best, std::max(0.0, r.min_distance - 1e-8));
  }
  return best;
}

plan::PoseClearance SlotWorld::clearance_fn() const {
  // The exact clearance: the cap only allows an answer above it.
  return [this](const Eigen::Isometry3d &T, double /*cap*/) { return clearance(T); };
}

}  // namespace dp::test
