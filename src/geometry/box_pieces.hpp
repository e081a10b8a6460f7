// Meshes made of boxes. Fixtures, grooves and parts are often modelled as unions of boxes
// (every connected component a closed box, possibly overlapping its neighbours). FCL's
// mesh-mesh test is slow for them exactly where planning spends its time: near contact,
// big coplanar faces a fraction of a millimetre apart make its bounding volumes overlap
// down to the leaves (20-40 us per query on the L insertion). FCL's exact box-box test
// (separating axes) answers the same question in about 0.1 us.
//
// The two agree wherever the mesh semantics are well defined: touching surfaces collide in
// both, and a box test also counts a part inside a box as colliding, which the mesh path
// gets from its containment test (solid.hpp). Where the boxes of one mesh overlap, the
// box test is the more faithful one: the solid is the union of the boxes, whereas ray
// parity on the overlapping surfaces calls the overlap outside.
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "geometry/mesh.hpp"

namespace dp {

struct BoxPiece {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // mesh_T_box: centre and axes
  Eigen::Vector3d half = Eigen::Vector3d::Zero();          // half extents along the axes
};

// The boxes of a mesh made only of closed boxes. The mesh is cut into shells (triangles
// joined across edges that exactly two triangles use, vertices joined by position, so
// boxes that touch at corners or edges stay apart); each shell must be a box: 8 distinct
// corners, every edge of the shell shared by two of its triangles, triangle normals
// along three orthogonal directions, every corner at a corner of the fitted box (relative
// tolerance 1e-9 of the mesh's extent). nullopt when any component is something else; the
// mesh is then tested as triangles.
std::optional<std::vector<BoxPiece>> decompose_into_boxes(const Mesh &mesh);

}  // namespace dp
