#include "geometry/solid.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <tuple>
#include <vector>

namespace dp {
namespace {

// Vertex identity by position on a grid far finer than any modelling tolerance: loaders
// give unwelded STL triangles bit-identical corner coordinates, which this keeps equal.
using Key = std::tuple<long long, long long, long long>;

Key key_of(const Eigen::Vector3d &v, double cell) {
  return {std::llround(v.x() / cell), std::llround(v.y() / cell), std::llround(v.z() / cell)};
}

// Ray (origin o, direction d) against triangle (a, b, c), Moller-Trumbore. Returns 1 for a
// crossing at t > 0 strictly inside the triangle, 0 for none, -1 when the ray passes within
// a hair of an edge or is parallel to the plane (the vote then relies on other rays).
int crossing(const Eigen::Vector3d &o, const Eigen::Vector3d &d, const Eigen::Vector3d &a,
             const Eigen::Vector3d &b, const Eigen::Vector3d &c) {
  const Eigen::Vector3d e1 = b - a, e2 = c - a;
  const Eigen::Vector3d pv = d.cross(e2);
  const double det = e1.dot(pv);
  const double scale = e1.norm() * e2.norm();
  if (std::abs(det) <= 1e-12 * scale) return 0;  // parallel: cannot cross a closed surface here
  const double inv = 1.0 / det;
  const Eigen::Vector3d s = o - a;
  const double u = s.dot(pv) * inv;
  const Eigen::Vector3d q = s.cross(e1);
  const double v = d.dot(q) * inv;
  const double t = e2.dot(q) * inv;
  const double eps = 1e-9;
  if (u < -eps || v < -eps || u + v > 1 + eps || t <= 0) return 0;
  if (u < eps || v < eps || u + v > 1 - eps) return -1;
  return 1;
}

}  // namespace

bool mesh_is_closed(const Mesh &mesh) {
  if (mesh.triangles.empty()) return false;
  const double extent = (mesh.max - mesh.min).cwiseAbs().maxCoeff();
  const double cell = std::max(extent, 1e-300) * 1e-12;
  std::map<std::pair<Key, Key>, int> edges;
  for (const auto &t : mesh.triangles) {
    const std::array<Key, 3> k = {key_of(mesh.vertices[t[0]], cell),
                                  key_of(mesh.vertices[t[1]], cell),
                                  key_of(mesh.vertices[t[2]], cell)};
    if (k[0] == k[1] || k[1] == k[2] || k[0] == k[2]) continue;  // degenerate: no edge
    for (int e = 0; e < 3; ++e) {
      Key a = k[e], b = k[(e + 1) % 3];
      if (b < a) std::swap(a, b);
      ++edges[{a, b}];
    }
  }
  if (edges.empty()) return false;
  for (const auto &[edge, uses] : edges)
    if (uses != 2) return false;
  return true;
}

bool point_inside_closed_mesh(const Mesh &mesh, const Eigen::Vector3d &p) {
  // Directions with no special relation to axis-aligned CAD geometry.
  static const std::array<Eigen::Vector3d, 3> directions = {
      Eigen::Vector3d(0.5773, 0.5914, 0.5632).normalized(),
      Eigen::Vector3d(-0.3421, 0.8113, -0.4741).normalized(),
      Eigen::Vector3d(0.7071, -0.2357, -0.6667).normalized()};
  int inside_votes = 0, decided = 0;
  for (const Eigen::Vector3d &d : directions) {
    int crossings = 0;
    bool ambiguous = false;
    for (const auto &t : mesh.triangles) {
      const int c = crossing(p, d, mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]);
      if (c < 0) {
        ambiguous = true;
        break;
      }
      crossings += c;
    }
    if (ambiguous) continue;
    ++decided;
    inside_votes += crossings % 2;
  }
  return decided > 0 && 2 * inside_votes > decided;
}

WeldedComponents weld_components(const Mesh &mesh) {
  const double extent = (mesh.max - mesh.min).cwiseAbs().maxCoeff();
  const double cell = std::max(extent, 1e-300) * 1e-12;
  WeldedComponents w;
  w.vertex_id.resize(mesh.vertices.size());
  std::map<Key, size_t> id_at;
  for (size_t i = 0; i < mesh.vertices.size(); ++i)
    w.vertex_id[i] = id_at.emplace(key_of(mesh.vertices[i], cell), id_at.size()).first->second;
  w.positions = id_at.size();
  // Union-find over positions, joined along the triangles' edges.
  std::vector<size_t> parent(w.positions);
  for (size_t i = 0; i < parent.size(); ++i) parent[i] = i;
  auto find = [&](size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (const auto &t : mesh.triangles) {
    parent[find(w.vertex_id[t[0]])] = find(w.vertex_id[t[1]]);
    parent[find(w.vertex_id[t[1]])] = find(w.vertex_id[t[2]]);
  }
  std::map<size_t, size_t> number_of_root;
  w.triangle_component.reserve(mesh.triangles.size());
  for (const auto &t : mesh.triangles)
    w.triangle_component.push_back(
        number_of_root.emplace(find(w.vertex_id[t[0]]), number_of_root.size()).first->second);
  w.components = number_of_root.size();
  return w;
}

std::vector<ComponentProbe> component_probes(const Mesh &mesh) {
  const WeldedComponents w = weld_components(mesh);
  std::vector<ComponentProbe> probes;
  std::vector<bool> seen(w.components, false);
  probes.resize(w.components);
  for (size_t i = 0; i < mesh.triangles.size(); ++i) {
    ComponentProbe &c = probes[w.triangle_component[i]];
    for (uint32_t v : mesh.triangles[i]) {
      const Eigen::Vector3d &x = mesh.vertices[v];
      if (!seen[w.triangle_component[i]]) {
        seen[w.triangle_component[i]] = true;
        c = {x, x, x};
      }
      c.min = c.min.cwiseMin(x);
      c.max = c.max.cwiseMax(x);
    }
  }
  return probes;
}

}  // namespace dp
