#include "geometry/mesh.hpp"

#include <cmath>

#include "core/error.hpp"

namespace dp {

void finish_mesh(Mesh &mesh, const std::string &what) {
  require(!mesh.triangles.empty(), DP_ERR_BAD_MESH, what + ": the mesh has no triangles");
  require(mesh.vertices.size() <= UINT32_MAX, DP_ERR_BAD_MESH,
          what + ": more than 2^32-1 vertices");
  const size_t nv = mesh.vertices.size();
  for (size_t i = 0; i < nv; ++i) {
    const Eigen::Vector3d &v = mesh.vertices[i];
    if (!v.allFinite())
      throw Error(DP_ERR_BAD_MESH, what + ": vertex " + std::to_string(i) + " is " +
                                       (v.hasNaN() ? "NaN" : "infinite"));
  }
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const uint32_t idx = mesh.triangles[t][k];
      if (idx >= nv)
        throw Error(DP_ERR_BAD_MESH, what + ": triangle " + std::to_string(t) + " index " +
                                         std::to_string(k) + " is " + std::to_string(idx) +
                                         ", but there are only " + std::to_string(nv) +
                                         " vertices");
    }
  }
  mesh.min = mesh.vertices[0];
  mesh.max = mesh.vertices[0];
  for (const Eigen::Vector3d &v : mesh.vertices) {
    mesh.min = mesh.min.cwiseMin(v);
    mesh.max = mesh.max.cwiseMax(v);
  }
}

Mesh mesh_from_arrays(const double *vertices, size_t n_vertices, const uint32_t *indices,
                      size_t n_triangles) {
  require(n_triangles > 0, DP_ERR_BAD_MESH, "n_triangles is 0: a mesh needs a triangle");
  // Guard the size arithmetic below against absurd counts.
  require(n_vertices <= UINT32_MAX, DP_ERR_BAD_MESH,
          "n_vertices " + std::to_string(n_vertices) + " exceeds 2^32-1");
  require(n_triangles <= SIZE_MAX / 3, DP_ERR_BAD_MESH, "n_triangles is too large");
  Mesh mesh;
  mesh.vertices.reserve(n_vertices);
  for (size_t i = 0; i < n_vertices; ++i) {
    const double *v = vertices + 3 * i;
    if (!std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2]))
      throw Error(DP_ERR_BAD_MESH, "vertices[" + std::to_string(i) + "] is not finite");
    mesh.vertices.emplace_back(v[0], v[1], v[2]);
  }
  mesh.triangles.reserve(n_triangles);
  for (size_t t = 0; t < n_triangles; ++t) {
    std::array<uint32_t, 3> tri{indices[3 * t], indices[3 * t + 1], indices[3 * t + 2]};
    for (int k = 0; k < 3; ++k)
      if (tri[k] >= n_vertices)
        throw Error(DP_ERR_BAD_MESH, "indices[" + std::to_string(3 * t + k) + "] (triangle " +
                                         std::to_string(t) + ") is " + std::to_string(tri[k]) +
                                         ", not below n_vertices " + std::to_string(n_vertices));
    mesh.triangles.push_back(tri);
  }
  finish_mesh(mesh, "mesh");
  return mesh;
}

}  // namespace dp
