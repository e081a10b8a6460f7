// The collision meshes of a robot model, loaded once per file and scale. Loading goes
// through a MeshLoader so that callers (and tests) can supply their own; the default is
// the geometry module's assimp loader with the file's up-axis tag ignored, because URDF
// meshes such as the Nextage's are tagged Y_UP while their coordinates are already z-up.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/deadline.hpp"
#include "geometry/mesh.hpp"
#include "robot/urdf_model.hpp"

namespace dp {

// Reads one mesh file (metres, unscaled). Throws dp::Error.
using MeshLoader = std::function<Mesh(const std::string &path)>;

// dp::load_mesh(path, 1, DP_UP_AXIS_KEEP, limits).
Mesh load_urdf_mesh(const std::string &path, CallLimits *limits = nullptr);

// meshes[l][s] belongs to model.links[l].collision[s]: the mesh with its URDF scale
// applied, or null for a primitive shape. Files shared by several shapes are read once.
struct LinkMeshes {
  std::vector<std::vector<std::shared_ptr<const Mesh>>> meshes;
};

// Throws the loader's error (IO, PARSE, BAD_MESH, UNSUPPORTED...) with the link and the
// mesh URI in front of its message; TIMEOUT / CANCELLED from limits (polled before every
// file; null: no limit), which the default loader also polls while a file is parsed.
LinkMeshes load_link_meshes(const RobotModel &model, const MeshLoader &loader,
                            CallLimits *limits = nullptr);
// With load_urdf_mesh(path, limits).
LinkMeshes load_link_meshes(const RobotModel &model, CallLimits *limits = nullptr);

}  // namespace dp
