#include "core/wire.hpp"
#include "geometry/mesh_import.hpp"

namespace dp {

std::string encode_mesh(const Mesh &mesh) {
  wire::Writer w;
  w.put<uint64_t>(mesh.vertices.size());
  w.put<uint64_t>(mesh.triangles.size());
  w.put<uint64_t>(mesh.dropped_primitives);
  for (const Eigen::Vector3d &v : mesh.vertices) w.put_bytes(v.data(), 3 * sizeof(double));
  w.put_bytes(mesh.triangles.data(), mesh.triangles.size() * sizeof mesh.triangles[0]);
  return w.take();
}

Mesh decode_mesh(const std::string &bytes, const std::string &what) {
  wire::Reader r(bytes, what);
  const auto nv = r.get<uint64_t>();
  const auto nt = r.get<uint64_t>();
  Mesh mesh;
  mesh.dropped_primitives = r.get<uint64_t>();
  // Sizes are checked against the bytes that arrived before anything is allocated.
  mesh.vertices.resize(r.require_items(nv, 3 * sizeof(double)));
  for (Eigen::Vector3d &v : mesh.vertices) r.get_array(v.data(), 3, sizeof(double));
  mesh.triangles.resize(r.require_items(nt, sizeof mesh.triangles[0]));
  r.get_array(mesh.triangles.data(), nt, sizeof mesh.triangles[0]);
  r.expect_end();
  return mesh;
}

}  // namespace dp
