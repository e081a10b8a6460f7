#include "geometry/inside_grid.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "geometry/solid.hpp"

namespace dp {
namespace {

// Marking a triangle visits every cell of its bounding box; bounded so that a mesh of
// many large slanted triangles still builds its grid in milliseconds.
constexpr double kMaxVisits = 4e6;
constexpr int kFinestDivisions = 64;

struct CellRange {
  Eigen::Vector3i lo, hi;  // inclusive
};

}  // namespace

InsideGrid::InsideGrid(std::shared_ptr<const Mesh> mesh) : mesh_(std::move(mesh)) {
  const Mesh &m = *mesh_;
  const Eigen::Vector3d extent0 = m.max - m.min;
  const double largest = std::max(extent0.maxCoeff(), 1e-300);
  // The padding keeps faces on the bounding box inside the grid's cells.
  const double pad = 1e-6 * largest;
  origin_ = m.min - Eigen::Vector3d::Constant(pad);
  const Eigen::Vector3d extent = extent0 + Eigen::Vector3d::Constant(2 * pad);

  auto range_of = [&](const std::array<uint32_t, 3> &t) {
    Eigen::Vector3d lo = m.vertices[t[0]], hi = lo;
    for (int k = 1; k < 3; ++k) {
      lo = lo.cwiseMin(m.vertices[t[k]]);
      hi = hi.cwiseMax(m.vertices[t[k]]);
    }
    // A triangle on a cell face marks the cells on both sides.
    const Eigen::Vector3d margin = 1e-6 * cell_;
    CellRange r;
    for (int i = 0; i < 3; ++i) {
      r.lo[i] = std::clamp(
          static_cast<int>(std::floor((lo[i] - margin[i] - origin_[i]) / cell_[i])), 0, n_[i] - 1);
      r.hi[i] = std::clamp(
          static_cast<int>(std::floor((hi[i] + margin[i] - origin_[i]) / cell_[i])), 0, n_[i] - 1);
    }
    return r;
  };
  for (int divisions = kFinestDivisions;; divisions /= 2) {
    for (int i = 0; i < 3; ++i) {
      n_[i] = std::max(1, static_cast<int>(std::ceil(extent[i] / largest * divisions)));
      cell_[i] = extent[i] / n_[i];
    }
    double visits = 0;
    for (const auto &t : m.triangles) {
      const CellRange r = range_of(t);
      visits +=
          double(r.hi.x() - r.lo.x() + 1) * (r.hi.y() - r.lo.y() + 1) * (r.hi.z() - r.lo.z() + 1);
      if (visits > kMaxVisits) break;
    }
    if (visits <= kMaxVisits || divisions <= 1) break;
  }
  const std::size_t total = cell_count();
  state_.reset(new std::atomic<std::uint8_t>[total]);
  for (std::size_t i = 0; i < total; ++i) state_[i].store(kUnknown, std::memory_order_relaxed);

  const Eigen::Vector3d half = cell_ / 2;
  for (const auto &t : m.triangles) {
    const Eigen::Vector3d &a = m.vertices[t[0]];
    const Eigen::Vector3d normal = (m.vertices[t[1]] - a).cross(m.vertices[t[2]] - a);
    // A cell touches the triangle's plane when its centre is nearer to the plane than
    // the cell's half-extent along the normal (with slack for rounding). Degenerate
    // triangles (no normal) mark their whole bounding box.
    const double slack = 1e-6 * normal.norm() * cell_.maxCoeff();
    const double reach = normal.cwiseAbs().dot(half) + slack;
    const CellRange r = range_of(t);
    Eigen::Vector3i c;
    for (c.z() = r.lo.z(); c.z() <= r.hi.z(); ++c.z())
      for (c.y() = r.lo.y(); c.y() <= r.hi.y(); ++c.y())
        for (c.x() = r.lo.x(); c.x() <= r.hi.x(); ++c.x()) {
          if (std::abs(normal.dot(centre(c) - a)) <= reach)
            state_[index(c)].store(kSurface, std::memory_order_relaxed);
        }
  }
}

bool InsideGrid::inside(const Eigen::Vector3d &p) const {
  const Eigen::Vector3d local = (p - origin_).cwiseQuotient(cell_);
  Eigen::Vector3i c;
  for (int i = 0; i < 3; ++i) {
    if (!(local[i] >= 0 && local[i] < n_[i])) return false;  // outside the box (or NaN)
    c[i] = std::min(static_cast<int>(local[i]), n_[i] - 1);
  }
  std::atomic<std::uint8_t> &s = state_[index(c)];
  std::uint8_t v = s.load(std::memory_order_relaxed);
  if (v == kSurface) return point_inside_closed_mesh(*mesh_, p);
  if (v == kUnknown) {
    v = point_inside_closed_mesh(*mesh_, centre(c)) ? kInside : kOutside;
    s.store(v, std::memory_order_relaxed);
  }
  return v == kInside;
}

std::size_t InsideGrid::surface_cells() const {
  std::size_t marked = 0;
  for (std::size_t i = 0; i < cell_count(); ++i)
    marked += state_[i].load(std::memory_order_relaxed) == kSurface;
  return marked;
}

}  // namespace dp
