#include "geometry/box_pieces.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>

#include "geometry/solid.hpp"

namespace dp {
namespace {

// One component's triangles (mesh indices) and the tolerance of the whole mesh.
std::optional<BoxPiece> fit_box(const Mesh &mesh, const WeldedComponents &w,
                                const std::vector<size_t> &triangles, double tol) {
  std::set<size_t> corners;
  std::map<std::pair<size_t, size_t>, int> edge_uses;
  std::vector<Eigen::Vector3d> axes;
  for (size_t t : triangles) {
    const auto &tri = mesh.triangles[t];
    const std::array<size_t, 3> id = {w.vertex_id[tri[0]], w.vertex_id[tri[1]],
                                      w.vertex_id[tri[2]]};
    if (id[0] == id[1] || id[1] == id[2] || id[0] == id[2]) return std::nullopt;
    for (int e = 0; e < 3; ++e) {
      corners.insert(id[e]);
      ++edge_uses[std::minmax(id[e], id[(e + 1) % 3])];
    }
    const Eigen::Vector3d &a = mesh.vertices[tri[0]], &b = mesh.vertices[tri[1]],
                          &c = mesh.vertices[tri[2]];
    const Eigen::Vector3d n = (b - a).cross(c - a);
    if (!(n.norm() > 0)) return std::nullopt;
    const Eigen::Vector3d u = n.normalized();
    const bool known = std::any_of(axes.begin(), axes.end(), [&](const Eigen::Vector3d &x) {
      return std::abs(std::abs(x.dot(u)) - 1) <= 1e-9;
    });
    if (!known) axes.push_back(u);
    if (axes.size() > 3) return std::nullopt;
  }
  if (corners.size() != 8 || axes.size() != 3) return std::nullopt;
  for (const auto &[edge, uses] : edge_uses)
    if (uses != 2) return std::nullopt;  // open, or faces glued wrongly
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j)
      if (std::abs(axes[i].dot(axes[j])) > 1e-9) return std::nullopt;

  Eigen::Matrix3d R;
  R.col(0) = axes[0];
  R.col(1) = (axes[1] - axes[1].dot(axes[0]) * axes[0]).normalized();
  R.col(2) = R.col(0).cross(R.col(1));  // right-handed; along axes[2] up to sign
  // Corners in the box frame: each coordinate at its minimum or maximum, all 8 codes.
  std::vector<Eigen::Vector3d> local;
  for (size_t t : triangles)
    for (uint32_t v : mesh.triangles[t]) local.push_back(R.transpose() * mesh.vertices[v]);
  Eigen::Vector3d lo = local.front(), hi = local.front();
  for (const auto &x : local) {
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  if (((hi - lo).array() <= tol).any()) return std::nullopt;  // flat: not a solid
  std::set<int> codes;
  for (const auto &x : local) {
    int code = 0;
    for (int k = 0; k < 3; ++k) {
      if (std::abs(x[k] - lo[k]) <= tol)
        continue;
      else if (std::abs(x[k] - hi[k]) <= tol)
        code |= 1 << k;
      else
        return std::nullopt;  // a vertex inside a face or an edge: not a plain box
    }
    codes.insert(code);
  }
  if (codes.size() != 8) return std::nullopt;
  BoxPiece box;
  box.pose.linear() = R;
  box.pose.translation() = R * ((lo + hi) / 2);
  box.half = (hi - lo) / 2;
  return box;
}

// Closed shells: triangles joined across edges that exactly two triangles use. Boxes that
// touch share corners or edges (an edge of two shells has four uses) without joining.
std::vector<std::vector<size_t>> shells(const Mesh &mesh, const WeldedComponents &w) {
  std::map<std::pair<size_t, size_t>, std::vector<size_t>> users;
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto &tri = mesh.triangles[t];
    for (int e = 0; e < 3; ++e)
      users[std::minmax(w.vertex_id[tri[e]], w.vertex_id[tri[(e + 1) % 3]])].push_back(t);
  }
  std::vector<size_t> parent(mesh.triangles.size());
  for (size_t i = 0; i < parent.size(); ++i) parent[i] = i;
  auto find = [&](size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (const auto &[edge, ts] : users)
    if (ts.size() == 2) parent[find(ts[0])] = find(ts[1]);
  std::map<size_t, size_t> number_of_root;
  std::vector<std::vector<size_t>> out;
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto [it, fresh] = number_of_root.emplace(find(t), out.size());
    if (fresh) out.emplace_back();
    out[it->second].push_back(t);
  }
  return out;
}

}  // namespace

std::optional<std::vector<BoxPiece>> decompose_into_boxes(const Mesh &mesh) {
  if (mesh.triangles.empty()) return std::nullopt;
  const WeldedComponents w = weld_components(mesh);
  const std::vector<std::vector<size_t>> triangles_of = shells(mesh, w);
  const double extent = (mesh.max - mesh.min).cwiseAbs().maxCoeff();
  const double scale =
      std::max({extent, mesh.max.cwiseAbs().maxCoeff(), mesh.min.cwiseAbs().maxCoeff(), 1e-300});
  const double tol = 1e-9 * scale;
  std::vector<BoxPiece> boxes;
  for (const auto &triangles : triangles_of) {
    const std::optional<BoxPiece> box = fit_box(mesh, w, triangles, tol);
    if (!box) return std::nullopt;
    boxes.push_back(*box);
  }
  return boxes;
}

}  // namespace dp
