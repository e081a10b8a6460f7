#include "geometry/collision_world.hpp"

#include <fcl/geometry/shape/box.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <map>
#include <optional>

#include "core/error.hpp"
#include "geometry/box_pieces.hpp"
#include "geometry/fcl_bvh.hpp"
#include "geometry/inside_grid.hpp"
#include "geometry/solid.hpp"
#include "geometry/triangle_pairs.hpp"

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
  std::shared_ptr<const InsideGrid> inside;  // closed meshes only: the point-in-solid test
  std::vector<ComponentProbe> probes;        // mesh frame
};

Solid solid_of(const std::shared_ptr<const Mesh> &mesh) {
  std::shared_ptr<const InsideGrid> inside;
  if (mesh_is_closed(*mesh)) inside = std::make_shared<const InsideGrid>(mesh);
  return {mesh, std::move(inside), component_probes(*mesh)};
}

// Whether some component of `inner` (placed by inner_tf) lies inside the closed `outer`
// (placed by outer_tf), given that their surfaces do not touch.
bool contained(const Solid &inner, const fcl::Transform3d &inner_tf, const Solid &outer,
               const fcl::Transform3d &outer_tf, const Aabb &outer_box) {
  if (!outer.inside) return false;
  for (const ComponentProbe &c : inner.probes) {
    if (!fits_inside(place(box_of(c), inner_tf), outer_box)) continue;
    if (outer.inside->inside(outer_tf.inverse() * (inner_tf * c.vertex))) return true;
  }
  return false;
}

// A mesh's boxes (box_pieces.hpp), each with FCL's shape and its pose in some frame.
struct PlacedBox {
  fcl::Boxd shape;
  fcl::Transform3d tf;
  Eigen::Vector3d half;
};

std::vector<PlacedBox> place_boxes(const std::vector<BoxPiece> &pieces, const Isometry &T) {
  std::vector<PlacedBox> out;
  out.reserve(pieces.size());
  for (const BoxPiece &b : pieces) out.push_back({fcl::Boxd(2 * b.half), T * b.pose, b.half});
  return out;
}

Aabb box_around(const PlacedBox &b, const fcl::Transform3d &T) {
  return place({Eigen::Vector3d::Zero(), b.half}, T);
}

struct Obstacle {
  std::shared_ptr<const Bvh> bvh;
  fcl::Transform3d tf;
  Aabb box;  // world frame
  Solid solid;
  std::vector<PlacedBox> boxes;  // world frame; empty unless the mesh is all boxes
  std::vector<Aabb> box_boxes;   // their bounding boxes
  PlacedTriangles triangles;     // world frame; empty for meshes too large for pairs
  bool pair_test = false;        // clearance and collision by `triangles` (not boxes, FCL)
};

}  // namespace

struct CollisionWorld::Impl {
  std::vector<Obstacle> obstacles;
  std::shared_ptr<const Bvh> object;
  Solid object_solid;
  fcl::Transform3d mesh_pose;           // object_T_mesh
  Aabb object_box;                      // in the object frame
  std::vector<PlacedBox> object_boxes;  // mesh frame; empty unless the mesh is all boxes
  fcl::CollisionRequestd boolean_request{1, false};
  fcl::DistanceRequestd distance_request{true};
  // Clearance bounds: no nearest points, and FCL prunes a pair of bounding volumes once
  // their lower bound is within a factor (1 + rel_err) of the best distance found.
  // Exact (rel_err 0): near contact a pruned answer costs more queries (smaller certified
  // intervals) than it saves per query (measured on the CAD-like L insertion).
  fcl::DistanceRequestd clearance_request{false, false, 0.0, 0.0};
  // The object's triangle clusters, when some obstacle uses the pair test.
  std::unique_ptr<const TriangleGroups> object_groups;
  // The last nearest triangle pair per obstacle (triangle_pairs.hpp).
  std::unique_ptr<std::atomic<std::uint64_t>[]> hints;

  // Lower bound of the distance between the object (mesh at tf, its triangles placed in
  // `placed` when an obstacle uses the pair test) and obstacle o: 0 when they collide,
  // `best` when o cannot be nearer than it.
  double clearance_to(size_t index, const fcl::Transform3d &tf, const Aabb &object_world,
                      const PlacedTriangles &placed, double best) const {
    const Obstacle &o = obstacles[index];
    if (!object_boxes.empty() && !o.boxes.empty()) {
      if (boxes_collide(o, tf)) return 0;
      for (const PlacedBox &a : object_boxes) {
        const fcl::Transform3d ta = tf * a.tf;
        const Aabb box_a = box_around(a, ta);
        for (size_t j = 0; j < o.boxes.size(); ++j) {
          if (gap(box_a, o.box_boxes[j]) >= best) continue;
          fcl::DistanceResultd result(best);
          fcl::distance(&a.shape, ta, &o.boxes[j].shape, o.boxes[j].tf, clearance_exact, result);
          // GJK's answer is exact to about 1e-9 m; keep the bound below it. (FCL leaves
          // min_distance at `best` when the pair is not nearer: that is no news.)
          if (result.min_distance < best) best = std::max(0.0, result.min_distance - 1e-8);
        }
      }
      return best;
    }
    // Surfaces first: their distance is 0 when they touch or cross, so no separate
    // collision query is needed (it would cost half a distance query near contact).
    double d = best;
    if (o.pair_test) {
      d = triangle_pairs_distance(placed, o.triangles, best, &hints[index]);
    } else {
      fcl::DistanceResultd result(best);
      fcl::distance(object.get(), tf, o.bvh.get(), o.tf, clearance_request, result);
      if (result.o1 != nullptr) d = std::min(best, result.min_distance);
    }
    // Both answers are exact to rounding; a gap within kTouching counts as contact.
    if (!(d > kTouching)) return 0;
    if (contained(object_solid, tf, o.solid, o.tf, o.box) ||
        contained(o.solid, o.tf, object_solid, tf, object_world))
      return 0;
    return d >= best ? best : d - kTouching;
  }
  static constexpr double kTouching = 1e-9;
  fcl::DistanceRequestd clearance_exact{false};

  fcl::Transform3d mesh_in_world(const Isometry &world_T_object) const {
    return world_T_object * mesh_pose;
  }
  // (lower bound of the gap between bounding boxes, obstacle index), nearest first.
  std::vector<std::pair<double, size_t>> nearest_first(const Isometry &world_T_object) const {
    const Aabb box = place(object_box, world_T_object);
    std::vector<std::pair<double, size_t>> order;
    order.reserve(obstacles.size());
    for (size_t i = 0; i < obstacles.size(); ++i) order.emplace_back(gap(box, obstacles[i].box), i);
    std::sort(order.begin(), order.end());
    return order;
  }
  // Surfaces touching, or (closed meshes only) one solid inside the other. The containment
  // tests run only when a bounding box fits inside the other's, which is rare, so the
  // common query costs what FCL costs.
  bool collides(size_t index, const fcl::Transform3d &tf, const Aabb &object_world,
                const PlacedTriangles &placed) const {
    const Obstacle &o = obstacles[index];
    if (!object_boxes.empty() && !o.boxes.empty()) return boxes_collide(o, tf);
    if (o.pair_test) {
      if (triangle_pairs_touch(placed, o.triangles, &hints[index])) return true;
    } else {
      fcl::CollisionResultd result;
      fcl::collide(object.get(), tf, o.bvh.get(), o.tf, boolean_request, result);
      if (result.isCollision()) return true;
    }
    return contained(object_solid, tf, o.solid, o.tf, o.box) ||
           contained(o.solid, o.tf, object_solid, tf, object_world);
  }
  // Both meshes are unions of boxes: FCL's exact box-box test on the pairs whose bounding
  // boxes overlap. Touching counts, as on the surfaces; so does one box inside another.
  bool boxes_collide(const Obstacle &o, const fcl::Transform3d &tf) const {
    for (const PlacedBox &a : object_boxes) {
      const fcl::Transform3d ta = tf * a.tf;
      const Aabb box_a = box_around(a, ta);
      for (size_t j = 0; j < o.boxes.size(); ++j) {
        if (!overlap(box_a, o.box_boxes[j])) continue;
        fcl::CollisionResultd result;
        fcl::collide(&a.shape, ta, &o.boxes[j].shape, o.boxes[j].tf, boolean_request, result);
        if (result.isCollision()) return true;
      }
    }
    return false;
  }
};

CollisionWorld::CollisionWorld(const std::vector<WorldObstacle> &obstacles,
                               const std::shared_ptr<const Mesh> &object_mesh,
                               const Isometry &object_mesh_pose, bool box_test) {
  require(object_mesh != nullptr, DP_ERR_INVALID_STATE, "the collision world has no object");
  auto impl = std::make_unique<Impl>();
  // One hierarchy per distinct mesh: scenes often reuse a part.
  std::map<const Mesh *, std::shared_ptr<const Bvh>> built;
  auto bvh_of = [&](const std::shared_ptr<const Mesh> &m) {
    auto &slot = built[m.get()];
    if (!slot) slot = build_bvh(*m);
    return slot;
  };
  auto boxes_of = [box_test](const Mesh &m, const Isometry &T) {
    std::optional<std::vector<BoxPiece>> pieces;
    if (box_test) pieces = decompose_into_boxes(m);
    return pieces ? place_boxes(*pieces, T) : std::vector<PlacedBox>();
  };
  impl->obstacles.reserve(obstacles.size());
  for (const WorldObstacle &o : obstacles) {
    require(o.mesh != nullptr, DP_ERR_INTERNAL, "obstacle '" + o.name + "' has no mesh");
    Obstacle ob{bvh_of(o.mesh),
                o.pose,
                bounding_box(*o.mesh, o.pose),
                solid_of(o.mesh),
                boxes_of(*o.mesh, o.pose),
                {},
                {}};
    for (const PlacedBox &b : ob.boxes) ob.box_boxes.push_back(box_around(b, b.tf));
    impl->obstacles.push_back(std::move(ob));
  }
  // In the mesh frame: mesh_in_world() adds the mesh pose (placing them with it here
  // applied it twice).
  impl->object_boxes = boxes_of(*object_mesh, Isometry::Identity());
  impl->object = bvh_of(object_mesh);
  impl->object_solid = solid_of(object_mesh);
  impl->mesh_pose = object_mesh_pose;
  impl->object_box = bounding_box(*object_mesh, object_mesh_pose);
  // Small meshes (not made of boxes) are measured pair by pair (triangle_pairs.hpp);
  // box unions keep their triangles too, for near_points().
  for (size_t i = 0; i < obstacles.size(); ++i) {
    Obstacle &ob = impl->obstacles[i];
    const bool boxes = !impl->object_boxes.empty() && !ob.boxes.empty();
    if (object_mesh->triangles.size() * obstacles[i].mesh->triangles.size() <= kMaxTrianglePairs) {
      ob.triangles.place(*obstacles[i].mesh, TriangleGroups(*obstacles[i].mesh), obstacles[i].pose);
      ob.pair_test = !boxes;
      if (!impl->object_groups)
        impl->object_groups = std::make_unique<TriangleGroups>(*object_mesh);
    }
  }
  impl->hints = std::make_unique<std::atomic<std::uint64_t>[]>(obstacles.size());
  impl_ = std::move(impl);
}

CollisionWorld::~CollisionWorld() = default;

size_t CollisionWorld::obstacle_count() const { return impl_->obstacles.size(); }

std::shared_ptr<const Bvh> CollisionWorld::obstacle_hierarchy(size_t i) const {
  require(i < impl_->obstacles.size(), DP_ERR_OUT_OF_RANGE,
          "obstacle " + std::to_string(i) + " >= obstacle count " +
              std::to_string(impl_->obstacles.size()));
  return impl_->obstacles[i].bvh;
}

int CollisionWorld::first_collision(const Isometry &world_T_object) const {
  const Impl &w = *impl_;
  const fcl::Transform3d tf = w.mesh_in_world(world_T_object);
  const Aabb box = place(w.object_box, world_T_object);
  thread_local PlacedTriangles placed;
  bool is_placed = false;
  for (size_t i = 0; i < w.obstacles.size(); ++i) {
    const Obstacle &o = w.obstacles[i];
    if (!overlap(box, o.box)) continue;
    if (o.pair_test && !is_placed) {
      placed.place(*w.object_solid.mesh, *w.object_groups, tf);
      is_placed = true;
    }
    if (w.collides(i, tf, box, placed)) return static_cast<int>(i);
  }
  return -1;
}

double CollisionWorld::clearance(const Isometry &world_T_object, double cap) const {
  const Impl &w = *impl_;
  const fcl::Transform3d tf = w.mesh_in_world(world_T_object);
  const Aabb box = place(w.object_box, world_T_object);
  thread_local PlacedTriangles placed;
  bool is_placed = false;
  double best = std::isnan(cap) ? std::numeric_limits<double>::infinity() : cap;
  // An obstacle whose box lies at least `best` away can neither be nearer nor collide.
  for (const auto &[bound, i] : w.nearest_first(world_T_object)) {
    if (bound >= best) break;
    if (w.obstacles[i].pair_test && !is_placed) {
      placed.place(*w.object_solid.mesh, *w.object_groups, tf);
      is_placed = true;
    }
    best = w.clearance_to(i, tf, box, placed, best);
    if (!(best > 0)) return 0;
  }
  return best;
}

bool CollisionWorld::near_points(const Isometry &world_T_object, double reach, size_t max_points,
                                 std::vector<NearPoints> &out) const {
  out.clear();
  if (first_collision(world_T_object) >= 0) return false;
  const Impl &w = *impl_;
  const fcl::Transform3d tf = w.mesh_in_world(world_T_object);
  thread_local PlacedTriangles placed;
  thread_local std::vector<NearPair> pairs;
  bool is_placed = false;
  for (const auto &[bound, i] : w.nearest_first(world_T_object)) {
    if (bound >= reach) break;
    const Obstacle &o = w.obstacles[i];
    if (o.triangles.size() > 0) {
      if (!is_placed) {
        placed.place(*w.object_solid.mesh, *w.object_groups, tf);
        is_placed = true;
      }
      pairs.clear();
      triangle_pairs_within(placed, o.triangles, reach, pairs);
      for (const NearPair &p : pairs)
        if (p.distance > 0) out.push_back({static_cast<int>(i), p.distance, p.point_a, p.point_b});
      continue;
    }
    fcl::DistanceResultd result(reach);
    fcl::distance(w.object.get(), tf, o.bvh.get(), o.tf, w.distance_request, result);
    if (result.o1 != nullptr && result.min_distance > 0 && result.min_distance < reach)
      out.push_back({static_cast<int>(i), result.min_distance, result.nearest_points[0],
                     result.nearest_points[1]});
  }
  std::sort(out.begin(), out.end(),
            [](const NearPoints &a, const NearPoints &b) { return a.distance < b.distance; });
  if (out.size() > max_points) out.resize(max_points);
  return true;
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
  for (const auto &[bound, i] : w.nearest_first(world_T_object)) {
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
