// Exact distance between two small triangle meshes by their triangle pairs, culled by
// bounding boxes and by the triangles' planes.
//
// Why: near contact, FCL's bounding volume hierarchy prunes little on parts exported from
// CAD (few, large, thin triangles lying along each other at sub-millimetre gaps: every
// bounding volume of one part is close to every one of the other), and a distance query
// costs 100-300 us on 40 x 156 triangles. Tested pair by pair with cheap lower bounds
// first (the gap between boxes around clusters of a few triangles, then between the
// triangles' boxes, the distance of one triangle's corners from the other's plane) and
// the best pair of the previous query tried first, it costs a fraction of that. Used for
// meshes with at most kMaxTrianglePairs pairs; larger meshes go through FCL, whose deeper
// hierarchy wins there.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <atomic>
#include <cstdint>
#include <vector>

#include "core/pose.hpp"
#include "geometry/mesh.hpp"

namespace dp {

// object triangles x obstacle triangles up to which the pair test is used.
constexpr std::size_t kMaxTrianglePairs = 100000;

// A mesh's triangles grouped into spatial clusters of a few triangles (in the mesh's own
// frame): made once per mesh, used by every placement of it.
class TriangleGroups {
 public:
  explicit TriangleGroups(const Mesh &mesh);
  std::size_t size() const { return order_.size(); }

 private:
  friend class PlacedTriangles;
  std::vector<std::uint32_t> order_;                         // mesh triangle per slot
  std::vector<Eigen::Vector3d> normal_;                      // unit normal per slot (0: degenerate)
  std::vector<std::pair<std::size_t, std::size_t>> ranges_;  // slots [begin, end) per cluster
};

// A mesh's triangles placed in some frame, with what the culling needs.
class PlacedTriangles {
 public:
  PlacedTriangles() = default;
  PlacedTriangles(const Mesh &mesh, const TriangleGroups &groups, const Isometry &T) {
    place(mesh, groups, T);
  }
  // Places the triangles by T (reusing the storage). `groups` must be the mesh's.
  void place(const Mesh &mesh, const TriangleGroups &groups, const Isometry &T);
  std::size_t size() const { return tris_.size(); }

  struct Triangle {
    std::array<Eigen::Vector3d, 3> v;
    Eigen::Vector3d lo, hi;  // bounding box
    Eigen::Vector3d n;       // unit normal (zero for a degenerate triangle)
    double offset = 0;       // n . x on the plane
  };
  struct Cluster {
    std::size_t begin, end;  // triangles [begin, end)
    Eigen::Vector3d lo, hi;  // bounding box of their corners
  };
  const Triangle &operator[](std::size_t i) const { return tris_[i]; }
  const std::vector<Cluster> &clusters() const { return clusters_; }

 private:
  std::vector<Eigen::Vector3d> placed_;  // the mesh's vertices, placed
  std::vector<Triangle> tris_;
  std::vector<Cluster> clusters_;
};

// The smallest distance between the surfaces of a and b (0 when they touch or cross), or
// `best` when no pair is nearer than `best`. `hint` (may be null) holds the indices of
// the pair found nearest by the last call (any value is safe) and is updated.
double triangle_pairs_distance(const PlacedTriangles &a, const PlacedTriangles &b, double best,
                               std::atomic<std::uint64_t> *hint);

// Whether the surfaces of a and b touch or cross: FCL's triangle intersection test (the
// one its mesh collision uses) on the pairs the bounds cannot separate. `hint` as above:
// the last touching pair is tried first.
bool triangle_pairs_touch(const PlacedTriangles &a, const PlacedTriangles &b,
                          std::atomic<std::uint64_t> *hint);

// A pair of surface points, one on a's triangle and one on b's, at the pair's distance.
struct NearPair {
  Eigen::Vector3d point_a, point_b;
  double distance = 0;
};

// Appends the nearest points of every pair of a's and b's triangles nearer than `reach`
// (touching pairs included, at distance 0): what a contact-following motion must respect.
void triangle_pairs_within(const PlacedTriangles &a, const PlacedTriangles &b, double reach,
                           std::vector<NearPair> &out);

}  // namespace dp
