// FCL's bounding-volume hierarchy of a mesh: OBBRSS boxes (OBB for the overlap tests of
// collision, RSS for the bounds of distance queries).
#pragma once

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/math/bv/OBBRSS.h>

#include <memory>

#include "geometry/mesh.hpp"

namespace dp {

using Bvh = fcl::BVHModel<fcl::OBBRSSd>;

// Builds the hierarchy of a validated mesh (vertices in the mesh's own frame). Throws
// OUT_OF_MEMORY or INTERNAL if FCL refuses the model.
std::shared_ptr<const Bvh> build_bvh(const Mesh &mesh);

}  // namespace dp
