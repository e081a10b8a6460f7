// Triangle meshes: the validated, immutable geometry that the collision world is
// built from. Loaded from files (mesh_load.cpp: STL, OBJ and PLY by demoplan's own
// readers, COLLADA and glTF by assimp) or made from arrays.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/deadline.hpp"

namespace dp {

struct Mesh {
  std::vector<Eigen::Vector3d> vertices;           // metres, all finite
  std::vector<std::array<uint32_t, 3>> triangles;  // indices into vertices, >= 1 triangle
  size_t dropped_primitives = 0;                   // line and point primitives not kept
  Eigen::Vector3d min = Eigen::Vector3d::Zero();   // bounding box of the vertices
  Eigen::Vector3d max = Eigen::Vector3d::Zero();
};

// Checks a mesh assembled by a loader (at least one triangle, finite vertices, indices in
// range) and computes its bounds. `what` prefixes messages (the file, or "vertices").
// Throws BAD_MESH.
void finish_mesh(Mesh &mesh, const std::string &what);

// Copies n_vertices*3 doubles and n_triangles*3 indices into a validated mesh.
// Throws BAD_MESH naming the offending vertex or triangle.
Mesh mesh_from_arrays(const double *vertices, size_t n_vertices, const uint32_t *indices,
                      size_t n_triangles);

// Loads a file (STL, OBJ, PLY with demoplan's readers in this process; COLLADA, glTF 2
// with assimp, isolated by default), merging every mesh with its node transform and
// multiplying by `scale` (> 0). up_axis is DP_UP_AXIS_KEEP or DP_UP_AXIS_CONVERT
// (COLLADA only). Throws IO, UNSUPPORTED, PARSE, BAD_MESH, OUT_OF_RANGE, UNKNOWN_NAME;
// TIMEOUT / CANCELLED when `limits` (may be null; polled by the own readers every 1024
// items, every millisecond while the isolated loader runs) say stop.
Mesh load_mesh(const std::string &path, double scale, int32_t up_axis,
               CallLimits *limits = nullptr);

// True if the extension (case-insensitive) is one load_mesh reads.
bool mesh_extension_supported(const std::string &path);

}  // namespace dp
