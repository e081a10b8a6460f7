#include "robot/link_geometry.hpp"

#include <array>
#include <map>
#include <utility>

#include "core/error.hpp"
#include "core/stop.hpp"

namespace dp {

Mesh load_urdf_mesh(const std::string &path, CallLimits *limits) {
  return load_mesh(path, 1.0, DP_UP_AXIS_KEEP, limits);
}

LinkMeshes load_link_meshes(const RobotModel &model, CallLimits *limits) {
  return load_link_meshes(
      model, [limits](const std::string &path) { return load_urdf_mesh(path, limits); }, limits);
}

LinkMeshes load_link_meshes(const RobotModel &model, const MeshLoader &loader, CallLimits *limits) {
  LinkMeshes out;
  std::map<std::pair<std::string, std::array<double, 3>>, std::shared_ptr<const Mesh>> cache;
  for (const UrdfLink &link : model.links) {
    std::vector<std::shared_ptr<const Mesh>> meshes;
    for (const CollisionShape &s : link.collision) {
      if (s.type != ShapeType::mesh) {
        meshes.push_back(nullptr);
        continue;
      }
      const auto key = std::make_pair(
          s.mesh_path, std::array<double, 3>{s.mesh_scale.x(), s.mesh_scale.y(), s.mesh_scale.z()});
      auto it = cache.find(key);
      if (it == cache.end()) {
        const std::string who =
            model.source + ": link '" + link.name + "': collision mesh '" + s.mesh_uri + "'";
        try {
          stop_if(limits, "loading the link meshes");
          Mesh m = loader(s.mesh_path);
          if (s.mesh_scale != Eigen::Vector3d::Ones()) {
            for (Eigen::Vector3d &v : m.vertices) v = v.cwiseProduct(s.mesh_scale);
            finish_mesh(m, who);
          }
          it = cache.emplace(key, std::make_shared<const Mesh>(std::move(m))).first;
        } catch (const Error &e) {
          throw Error(e.status(), who + ": " + e.what());
        }
      }
      meshes.push_back(it->second);
    }
    out.meshes.push_back(std::move(meshes));
  }
  return out;
}

}  // namespace dp
