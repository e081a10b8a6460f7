// A cache in front of point_inside_closed_mesh. The exact test casts three rays against
// every triangle; the collision world asks it on every check whose bounding boxes allow
// containment, which on scenes with a large obstacle (a base plate carrying the other
// parts) is most checks. A grid over the mesh's box marks every cell that some triangle
// may touch; a cell no triangle touches lies wholly on one side of the surface, so the
// answer at its centre is the answer for every point in it. Those answers are computed on
// first use and kept. Points in marked cells, and outside the grid's box, fall back to
// the exact test (outside the box is simply outside).
#pragma once

#include <Eigen/Core>
#include <atomic>
#include <cstdint>
#include <memory>

#include "geometry/mesh.hpp"

namespace dp {

class InsideGrid {
 public:
  // `mesh` must be closed (mesh_is_closed) and outlive the grid. Cells are about the
  // mesh's largest extent / 64; fewer when the triangles would mark too many cells.
  explicit InsideGrid(std::shared_ptr<const Mesh> mesh);

  // Same answer as point_inside_closed_mesh(mesh, p) (p in the mesh frame). Thread-safe:
  // concurrent callers may compute one cell twice, with the same result.
  bool inside(const Eigen::Vector3d &p) const;

  // Cells along x, y, z; for tests.
  Eigen::Vector3i cells() const { return n_; }
  // Cells that some triangle may touch; for tests.
  std::size_t surface_cells() const;

 private:
  enum : std::uint8_t { kUnknown = 0, kOutside = 1, kInside = 2, kSurface = 3 };
  std::size_t index(const Eigen::Vector3i &c) const {
    return (static_cast<std::size_t>(c.z()) * n_.y() + c.y()) * n_.x() + c.x();
  }
  std::size_t cell_count() const { return static_cast<std::size_t>(n_.x()) * n_.y() * n_.z(); }
  Eigen::Vector3d centre(const Eigen::Vector3i &c) const {
    return origin_ + (c.cast<double>().array() + 0.5).matrix().cwiseProduct(cell_);
  }

  std::shared_ptr<const Mesh> mesh_;
  Eigen::Vector3d origin_, cell_;
  Eigen::Vector3i n_;
  std::unique_ptr<std::atomic<std::uint8_t>[]> state_;
};

}  // namespace dp
