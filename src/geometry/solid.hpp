// Volumes of closed meshes. FCL tests triangles against triangles, so a part wholly inside an
// obstacle (or an obstacle wholly inside the part) touches no surface and would pass as free.
// A closed mesh bounds a solid; these helpers let the collision world tell inside from outside.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "geometry/mesh.hpp"

namespace dp {

// True when every edge (vertices identified by position, so unwelded STL counts) is shared
// by exactly two triangles: the mesh bounds a solid. Open sheets, ground planes and meshes
// with holes are not closed; containment is not tested against them.
bool mesh_is_closed(const Mesh &mesh);

// Whether point p (mesh frame) lies inside the solid bounded by a closed mesh: parity of the
// crossings of rays in three fixed, generic directions, majority vote, so a ray that grazes
// an edge or a vertex is outvoted. O(triangles); the world calls it only when the bounding
// boxes say containment is possible.
bool point_inside_closed_mesh(const Mesh &mesh, const Eigen::Vector3d &p);

// One vertex of each connected component of a mesh (mesh frame) with that component's
// bounding box: without surface contact, a component lies wholly inside a solid or wholly
// outside it, so one vertex decides, and only when its box fits in the solid's box.
// Vertices joined by position (unwelded STL triangles share bit-identical corners) and
// the connected components of the triangles over those joined vertices.
struct WeldedComponents {
  std::vector<size_t> vertex_id;           // per mesh vertex: index of its position
  size_t positions = 0;                    // distinct positions
  std::vector<size_t> triangle_component;  // per triangle, numbered by first appearance
  size_t components = 0;
};
WeldedComponents weld_components(const Mesh &mesh);

struct ComponentProbe {
  Eigen::Vector3d vertex;
  Eigen::Vector3d min, max;
};
std::vector<ComponentProbe> component_probes(const Mesh &mesh);

}  // namespace dp
