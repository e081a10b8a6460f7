#include "geometry/collision_world.hpp"

#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <map>

#include "core/error.hpp"
#include "geometry/fcl_bvh.hpp"
#include "geometry/solid.hpp"

namespace dp {
namespace {

// An axis-aligned box as centre and half extents, grown by a hair so that rounding in the
// box arithmetic never culls a pair that FCL would call touching.
struct Aabb {
  Eigen::Vector3d center;
  Eigen::Vector3d half;
};

Aabb bounding_box(const Mesh &mesh, const Isometry &T) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  for (const Eigen::Vector3d &v : mesh.vertices) {
    const Eigen::Vector3d w = T * v;
    lo = lo.cwiseMin(w);
    hi = hi.cwiseMax(w);
  }
  const double margin = 1e-9 * (1.0 + std::max(lo.cwiseAbs().maxCoeff(), hi.cwiseAbs().maxCoeff()));
  return {(lo + hi) / 2, (hi - lo) / 2 + Eigen::Vector3d::Constant(margin)};
}

// The object's box (in its own frame) carried to the world: a box around the rotated box.
Aabb place(const Aabb &local, const Isometry &T) {
  return {T * local.center, T.linear().cwiseAbs() * local.half};
}

// Whether box a fits inside box b (a necessary condition for a solid inside another).
bool fits_inside(const Aabb &a, const Aabb &b) {
  return ((a.center - b.center).cwiseAbs().array() + a.half.array() <= b.half.array()).all();
}

Aabb box_of(const ComponentProbe &c) { return {(c.min + c.max) / 2, (c.max - c.min) / 2}; }

bool overlap(const Aabb &a, const Aabb &b) {
  return ((a.center - b.center).cwiseAbs().array() <= (a.half + b.half).array()).all();
}

// Lower bound of the distance between anything inside a and anything inside b.
double gap(const Aabb &a, const Aabb &b) {
  return ((a.center - b.center).cwiseAbs() - (a.half + b.half)).cwiseMax(0.0).norm();
}

// A mesh's volume data: whether it bounds a solid, and a probe per connected component.
struct Solid {
  std::shared_ptr<const Mesh> mesh;
  bool closed = false;
  std::vector<ComponentProbe> probes;  // mesh frame
};

Solid solid_of(const std::shared_ptr<const Mesh> &mesh) {
  return {mesh, mesh_is_closed(*mesh), component_probes(*mesh)};
}

// Whether some component of `inner` (placed by inner_tf) lies inside the closed `outer`
// (placed by outer_tf), given that their surfaces do not touch.
bool contained(const Solid &inner, const fcl::Transform3d &inner_tf, const Solid &outer,
               const fcl::Transform3d &outer_tf, const Aabb &outer_box) {
  if (!outer.closed) return false;
  for (const ComponentProbe &c : inner.probes) {
    if (!fits_inside(place(box_of(c), inner_tf), outer_box)) continue;
    if (point_inside_closed_mesh(*outer.mesh, outer_tf.inverse() * (inner_tf * c.vertex)))
      return true;
  }
  return false;
}

struct Obstacle {
  std::shared_ptr<const Bvh> bvh;
  fcl::Transform3d tf;
  Aabb box;  // world frame
  Solid solid;
};

}  // namespace

struct CollisionWorld::Impl {
  std::vector<Obstacle> obstacles;
  std::shared_ptr<const Bvh> object;
  Solid object_solid;
  fcl::Transform3d mesh_pose;  // object_T_mesh
  Aabb object_box;             // in the object frame
  fcl::CollisionRequestd boolean_request{1, false};
  fcl::DistanceRequestd distance_request{true};

  fcl::Transform3d mesh_in_world(const Isometry &world_T_object) const {
    return world_T_object * mesh_pose;
  }
  // Surfaces touching, or (closed meshes only) one solid inside the other. The containment
  // tests run only when a bounding box fits inside the other's, which is rare, so the
  // common query costs what FCL costs.
  bool collides(const Obstacle &o, const fcl::Transform3d &tf, const Aabb &object_world) const {
    fcl::CollisionResultd result;
    fcl::collide(object.get(), tf, o.bvh.get(), o.tf, boolean_request, result);
    if (result.isCollision()) return true;
    return contained(object_solid, tf, o.solid, o.tf, o.box) ||
           contained(o.solid, o.tf, object_solid, tf, object_world);
  }
};

CollisionWorld::CollisionWorld(const std::vector<WorldObstacle> &obstacles,
                               const std::shared_ptr<const Mesh> &object_mesh,
                               const Isometry &object_mesh_pose) {
  require(object_mesh != nullptr, DP_ERR_INVALID_STATE, "the collision world has no object");
  auto impl = std::make_unique<Impl>();
  // One hierarchy per distinct mesh: scenes often reuse a part.
  std::map<const Mesh *, std::shared_ptr<const Bvh>> built;
  auto bvh_of = [&](const std::shared_ptr<const Mesh> &m) {
    auto &slot = built[m.get()];
    if (!slot) slot = build_bvh(*m);
    return slot;
  };
  impl->obstacles.reserve(obstacles.size());
  for (const WorldObstacle &o : obstacles) {
    require(o.mesh != nullptr, DP_ERR_INTERNAL, "obstacle '" + o.name + "' has no mesh");
    impl->obstacles.push_back(
        {bvh_of(o.mesh), o.pose, bounding_box(*o.mesh, o.pose), solid_of(o.mesh)});
  }
  impl->object = bvh_of(object_mesh);
  impl->object_solid = solid_of(object_mesh);
  impl->mesh_pose = object_mesh_pose;
  impl->object_box = bounding_box(*object_mesh, object_mesh_pose);
  impl_ = std::move(impl);
}

CollisionWorld::~CollisionWorld() = default;

size_t CollisionWorld::obstacle_count() const { return impl_->obstacles.size(); }

int CollisionWorld::first_collision(const Isometry &world_T_object) const {
  const Impl &w = *impl_;
  const fcl::Transform3d tf = w.mesh_in_world(world_T_object);
  const Aabb box = place(w.object_box, world_T_object);
  for (size_t i = 0; i < w.obstacles.size(); ++i) {
    const Obstacle &o = w.obstacles[i];
    if (overlap(box, o.box) && w.collides(o, tf, box)) return static_cast<int>(i);
  }
  return -1;
}

DistanceQuery CollisionWorld::distance(const Isometry &world_T_object) const {
  const Impl &w = *impl_;
  DistanceQuery q;
  const fcl::Transform3d tf = w.mesh_in_world(world_T_object);
  const int hit = first_collision(world_T_object);
  if (hit >= 0) {
    // No points: FCL's contact positions are not on the intersection when faces are
    // coplanar, and a wrong point is worse than none.
    q.colliding = true;
    q.obstacle = hit;
    q.distance = 0;
    return q;
  }
  q.distance = std::numeric_limits<double>::infinity();
  // Nearest boxes first, and stop once a box is farther than the best distance found.
  const Aabb box = place(w.object_box, world_T_object);
  std::vector<std::pair<double, size_t>> order;
  order.reserve(w.obstacles.size());
  for (size_t i = 0; i < w.obstacles.size(); ++i)
    order.emplace_back(gap(box, w.obstacles[i].box), i);
  std::sort(order.begin(), order.end());
  for (const auto &[bound, i] : order) {
    if (bound >= q.distance) break;
    const Obstacle &o = w.obstacles[i];
    // Seeding the result with the best distance so far lets FCL prune against it; o1 stays
    // null unless this obstacle is nearer.
    fcl::DistanceResultd result(q.distance);
    fcl::distance(w.object.get(), tf, o.bvh.get(), o.tf, w.distance_request, result);
    if (result.o1 != nullptr && result.min_distance < q.distance) {
      q.distance = result.min_distance;
      q.obstacle = static_cast<int>(i);
      q.point_object = result.nearest_points[0];
      q.point_obstacle = result.nearest_points[1];
    }
  }
  return q;
}

}  // namespace dp
