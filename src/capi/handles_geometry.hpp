// Handle structs behind the opaque dp_mesh and dp_scene types. A mesh is immutable and
// shared (scenes keep a reference after the caller destroys its handle); a scene owns its
// editable definition and, once committed, its collision world.
#pragma once

#include <memory>

#include "geometry/mesh.hpp"
#include "geometry/scene.hpp"

struct dp_mesh {
  std::shared_ptr<const dp::Mesh> mesh;
};

struct dp_scene {
  std::unique_ptr<dp::Scene> scene;
};
