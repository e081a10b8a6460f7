#include "geometry/triangle_pairs.hpp"

#include <fcl/narrowphase/detail/primitive_shape_algorithm/triangle_distance.h>
#include <fcl/narrowphase/detail/traversal/collision/intersect.h>

#include <algorithm>
#include <limits>
#include <numeric>
#include <tuple>

namespace dp {
namespace {

// Triangles per cluster: small enough that a cluster's box is tight, large enough that
// the cluster pairs stay few.
constexpr std::size_t kClusterSize = 8;

using Triangle = PlacedTriangles::Triangle;
using Cluster = PlacedTriangles::Cluster;

// Squared gap between two boxes (a lower bound of the distance of their contents).
double box_gap_squared(const Eigen::Vector3d &alo, const Eigen::Vector3d &ahi,
                       const Eigen::Vector3d &blo, const Eigen::Vector3d &bhi) {
  double g2 = 0;
  for (int k = 0; k < 3; ++k) {
    const double g = std::max(blo[k] - ahi[k], alo[k] - bhi[k]);
    if (g > 0) g2 += g * g;
  }
  return g2;
}

// Whether q's corners all lie at least `best` from p's plane on one side: then every
// point of q is at least that far from every point of p.
bool beyond_plane(const Triangle &p, const Triangle &q, double best) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const Eigen::Vector3d &v : q.v) {
    const double s = p.n.dot(v) - p.offset;
    lo = std::min(lo, s);
    hi = std::max(hi, s);
  }
  return lo >= best || hi <= -best;
}

// Whether the pair can be nearer than `best` by the cheap bounds.
bool may_be_within(const Triangle &a, const Triangle &b, double best) {
  if (box_gap_squared(a.lo, a.hi, b.lo, b.hi) >= best * best) return false;
  return !beyond_plane(b, a, best) && !beyond_plane(a, b, best);
}

double exact(const Triangle &a, const Triangle &b) {
  Eigen::Vector3d p, q;
  return fcl::detail::TriangleDistance<double>::triDistance(a.v.data(), b.v.data(), p, q);
}

std::uint64_t pack(std::size_t i, std::size_t j) {
  return (static_cast<std::uint64_t>(i) << 32) | static_cast<std::uint64_t>(j);
}

// Calls f(i, j) for the triangle pairs of one cluster pair, skipping a's triangles whose
// boxes lie at least reach() from the other cluster's box; false when f asked to stop.
template <class Reach, class F>
bool for_cluster_pair(const PlacedTriangles &a, const Cluster &ca, const Cluster &cb, Reach reach,
                      F f) {
  for (std::size_t i = ca.begin; i < ca.end; ++i) {
    const double r = reach();
    if (box_gap_squared(a[i].lo, a[i].hi, cb.lo, cb.hi) >= r * r) continue;
    for (std::size_t j = cb.begin; j < cb.end; ++j)
      if (!f(i, j)) return false;
  }
  return true;
}

// Calls f(i, j) for the triangle pairs of cluster pairs whose boxes lie nearer than
// reach(); f returns false to stop. reach() is read again per triangle (it shrinks).
template <class Reach, class F>
void for_near_pairs(const PlacedTriangles &a, const PlacedTriangles &b, Reach reach, F f) {
  for (const Cluster &ca : a.clusters()) {
    for (const Cluster &cb : b.clusters()) {
      const double r = reach();
      if (box_gap_squared(ca.lo, ca.hi, cb.lo, cb.hi) >= r * r) continue;
      if (!for_cluster_pair(a, ca, cb, reach, f)) return;
    }
  }
}

// As for_near_pairs, the cluster pairs nearest first: the nearest pair is found early,
// and its distance culls the rest (the search stops at the first cluster pair whose
// boxes lie at least reach() apart).
template <class Reach, class F>
void for_near_pairs_nearest_first(const PlacedTriangles &a, const PlacedTriangles &b, Reach reach,
                                  F f) {
  thread_local std::vector<std::tuple<double, std::uint32_t, std::uint32_t>> order;
  order.clear();
  const double r0 = reach(), r0_squared = r0 * r0;
  const auto &ka = a.clusters(), &kb = b.clusters();
  for (std::size_t x = 0; x < ka.size(); ++x)
    for (std::size_t y = 0; y < kb.size(); ++y) {
      const double g2 = box_gap_squared(ka[x].lo, ka[x].hi, kb[y].lo, kb[y].hi);
      if (g2 < r0_squared)
        order.emplace_back(g2, static_cast<std::uint32_t>(x), static_cast<std::uint32_t>(y));
    }
  std::sort(order.begin(), order.end());
  for (const auto &[g2, x, y] : order) {
    const double r = reach();
    if (g2 >= r * r) return;
    if (!for_cluster_pair(a, ka[x], kb[y], reach, f)) return;
  }
}

}  // namespace

// Recursive median splits of the triangles' centroids along their widest axis, down to
// kClusterSize: a flat, one-level hierarchy.
TriangleGroups::TriangleGroups(const Mesh &mesh) {
  const std::size_t n = mesh.triangles.size();
  std::vector<Eigen::Vector3d> centroid(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto &t = mesh.triangles[i];
    centroid[i] = (mesh.vertices[t[0]] + mesh.vertices[t[1]] + mesh.vertices[t[2]]) / 3;
  }
  order_.resize(n);
  std::iota(order_.begin(), order_.end(), 0u);
  std::vector<std::pair<std::size_t, std::size_t>> todo{{0, n}};
  while (!todo.empty()) {
    const auto [b, e] = todo.back();
    todo.pop_back();
    if (e - b <= kClusterSize) {
      if (e > b) ranges_.emplace_back(b, e);
      continue;
    }
    Eigen::Vector3d lo = centroid[order_[b]], hi = lo;
    for (std::size_t i = b; i < e; ++i) {
      lo = lo.cwiseMin(centroid[order_[i]]);
      hi = hi.cwiseMax(centroid[order_[i]]);
    }
    int axis = 0;
    (hi - lo).maxCoeff(&axis);
    const std::size_t mid = b + (e - b) / 2;
    std::nth_element(
        order_.begin() + static_cast<std::ptrdiff_t>(b),
        order_.begin() + static_cast<std::ptrdiff_t>(mid),
        order_.begin() + static_cast<std::ptrdiff_t>(e),
        [&](std::uint32_t x, std::uint32_t y) { return centroid[x][axis] < centroid[y][axis]; });
    todo.emplace_back(mid, e);
    todo.emplace_back(b, mid);
  }
  // Normals once, in the mesh frame: placing rotates them (no square root per query).
  normal_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto &t = mesh.triangles[order_[i]];
    const Eigen::Vector3d c = (mesh.vertices[t[1]] - mesh.vertices[t[0]])
                                  .cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]);
    const double norm = c.norm();
    // A degenerate triangle has no plane to cull with: n = 0 never culls.
    normal_[i] = norm > 0 ? Eigen::Vector3d(c / norm) : Eigen::Vector3d::Zero();
  }
}

void PlacedTriangles::place(const Mesh &mesh, const TriangleGroups &groups, const Isometry &T) {
  placed_.resize(mesh.vertices.size());
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) placed_[i] = T * mesh.vertices[i];
  tris_.resize(groups.order_.size());
  for (std::size_t i = 0; i < tris_.size(); ++i) {
    Triangle &t = tris_[i];
    const auto &idx = mesh.triangles[groups.order_[i]];
    for (int k = 0; k < 3; ++k) t.v[k] = placed_[idx[k]];
    t.lo = t.v[0].cwiseMin(t.v[1]).cwiseMin(t.v[2]);
    t.hi = t.v[0].cwiseMax(t.v[1]).cwiseMax(t.v[2]);
    t.n = T.linear() * groups.normal_[i];
    t.offset = t.n.dot(t.v[0]);
  }
  clusters_.resize(groups.ranges_.size());
  for (std::size_t c = 0; c < clusters_.size(); ++c) {
    Cluster &k = clusters_[c];
    std::tie(k.begin, k.end) = groups.ranges_[c];
    k.lo = tris_[k.begin].lo;
    k.hi = tris_[k.begin].hi;
    for (std::size_t i = k.begin + 1; i < k.end; ++i) {
      k.lo = k.lo.cwiseMin(tris_[i].lo);
      k.hi = k.hi.cwiseMax(tris_[i].hi);
    }
  }
}

double triangle_pairs_distance(const PlacedTriangles &a, const PlacedTriangles &b, double best,
                               std::atomic<std::uint64_t> *hint) {
  std::size_t best_i = a.size(), best_j = 0;
  auto consider = [&](std::size_t i, std::size_t j) {
    const double d = exact(a[i], b[j]);
    if (d < best) {
      best = d;
      best_i = i;
      best_j = j;
    }
    return best > 0;
  };
  // Consecutive queries come from nearby poses: last time's nearest pair gives a tight
  // bound at once, and most pairs are culled by it.
  if (hint) {
    const std::uint64_t h = hint->load(std::memory_order_relaxed);
    const std::size_t i = static_cast<std::size_t>(h >> 32),
                      j = static_cast<std::size_t>(h & 0xffffffffu);
    if (i < a.size() && j < b.size()) consider(i, j);
  }
  if (best > 0)
    for_near_pairs_nearest_first(
        a, b, [&] { return best; },
        [&](std::size_t i, std::size_t j) {
          return !may_be_within(a[i], b[j], best) || consider(i, j);
        });
  if (hint && best_i < a.size()) hint->store(pack(best_i, best_j), std::memory_order_relaxed);
  return best;
}

bool triangle_pairs_touch(const PlacedTriangles &a, const PlacedTriangles &b,
                          std::atomic<std::uint64_t> *hint) {
  // Culls only pairs separated by more than rounding: touching pairs reach the exact test.
  constexpr double touching = 1e-12;
  auto touch = [&](std::size_t i, std::size_t j) {
    if (!may_be_within(a[i], b[j], touching)) return false;
    const auto &p = a[i].v, &q = b[j].v;
    if (!fcl::detail::Intersect<double>::intersect_Triangle(p[0], p[1], p[2], q[0], q[1], q[2]))
      return false;
    if (hint) hint->store(pack(i, j), std::memory_order_relaxed);
    return true;
  };
  if (hint) {
    const std::uint64_t h = hint->load(std::memory_order_relaxed);
    const std::size_t i = static_cast<std::size_t>(h >> 32),
                      j = static_cast<std::size_t>(h & 0xffffffffu);
    if (i < a.size() && j < b.size() && touch(i, j)) return true;
  }
  bool found = false;
  for_near_pairs(
      a, b, [&] { return touching; },
      [&](std::size_t i, std::size_t j) {
        found = touch(i, j);
        return !found;
      });
  return found;
}

void triangle_pairs_within(const PlacedTriangles &a, const PlacedTriangles &b, double reach,
                           std::vector<NearPair> &out) {
  for_near_pairs(
      a, b, [reach] { return reach; },
      [&](std::size_t i, std::size_t j) {
        if (!may_be_within(a[i], b[j], reach)) return true;
        NearPair p;
        p.distance = fcl::detail::TriangleDistance<double>::triDistance(
            a[i].v.data(), b[j].v.data(), p.point_a, p.point_b);
        if (p.distance < reach) out.push_back(p);
        return true;
      });
}

}  // namespace dp
