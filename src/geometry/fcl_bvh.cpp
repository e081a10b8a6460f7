#include "geometry/fcl_bvh.hpp"

#include <climits>
#include <string>
#include <vector>

#include "core/error.hpp"

namespace dp {

std::shared_ptr<const Bvh> build_bvh(const Mesh &mesh) {
  require(mesh.triangles.size() <= INT_MAX && mesh.vertices.size() <= INT_MAX, DP_ERR_BAD_MESH,
          "the mesh has more than 2^31-1 triangles or vertices, more than FCL takes");
  std::vector<fcl::Vector3d> vertices(mesh.vertices.begin(), mesh.vertices.end());
  std::vector<fcl::Triangle> triangles;
  triangles.reserve(mesh.triangles.size());
  for (const auto &t : mesh.triangles) triangles.emplace_back(t[0], t[1], t[2]);
  auto bvh = std::make_shared<Bvh>();
  int rc = bvh->beginModel(static_cast<int>(triangles.size()), static_cast<int>(vertices.size()));
  if (rc == fcl::BVH_OK) rc = bvh->addSubModel(vertices, triangles);
  if (rc == fcl::BVH_OK) rc = bvh->endModel();
  if (rc == fcl::BVH_ERR_MODEL_OUT_OF_MEMORY)
    throw Error(DP_ERR_OUT_OF_MEMORY, "out of memory building the collision hierarchy");
  require(rc == fcl::BVH_OK, DP_ERR_INTERNAL,
          "FCL refused the mesh (BVH return code " + std::to_string(rc) + ")");
  return bvh;
}

}  // namespace dp
