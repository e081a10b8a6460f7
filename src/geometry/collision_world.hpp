// The collision world: fixed obstacles and one moving object, as FCL hierarchies. It is
// immutable once built, and every query keeps its state on its own stack, so one world
// may be queried from many threads at once.
#pragma once

#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "core/pose.hpp"
#include "geometry/mesh.hpp"

namespace fcl {
template <typename S>
class OBBRSS;
template <typename BV>
class BVHModel;
}  // namespace fcl

namespace dp {

struct WorldObstacle {
  std::string name;
  std::shared_ptr<const Mesh> mesh;
  Isometry pose = Isometry::Identity();  // world_T_obstacle
};

struct DistanceQuery {
  int obstacle = -1;  // nearest (or first colliding) obstacle; -1 if there is none
  bool colliding = false;
  double distance = 0;  // metres; 0 when colliding; +infinity without obstacles
  // World frame: the nearest points when apart; NaN when colliding or without obstacles.
  Eigen::Vector3d point_object =
      Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  Eigen::Vector3d point_obstacle =
      Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
};

// Nearest points of a pair of surface patches of the object and an obstacle that lie
// within some reach of each other (world frame).
struct NearPoints {
  int obstacle = -1;
  double distance = 0;  // m, > 0
  Eigen::Vector3d point_object = Eigen::Vector3d::Zero();
  Eigen::Vector3d point_obstacle = Eigen::Vector3d::Zero();
};

class CollisionWorld {
 public:
  // object_mesh_pose: object frame -> mesh frame (object_T_mesh). Builds one hierarchy per
  // distinct mesh. box_test: a pair of meshes that are both unions of closed boxes
  // (box_pieces.hpp) is tested box against box, about 100 times faster near contact;
  // false keeps the triangle test for every pair (tests compare the two). Throws
  // OUT_OF_MEMORY / BAD_MESH / INTERNAL from FCL.
  CollisionWorld(const std::vector<WorldObstacle> &obstacles,
                 const std::shared_ptr<const Mesh> &object_mesh, const Isometry &object_mesh_pose,
                 bool box_test = true);
  ~CollisionWorld();
  CollisionWorld(const CollisionWorld &) = delete;
  CollisionWorld &operator=(const CollisionWorld &) = delete;

  // Index of the first obstacle (in the order given) that collides with the object at
  // world_T_object, or -1: their surfaces touch, or the object lies inside a closed
  // obstacle, or a closed object encloses an obstacle (see solid.hpp). Open meshes (sheets,
  // meshes with holes) have no inside: only their surfaces count. Meshes made of boxes are
  // solid unions of their boxes (box_pieces.hpp).
  int first_collision(const Isometry &world_T_object) const;

  // Collision first; if free, the minimum distance over all obstacles.
  DistanceQuery distance(const Isometry &world_T_object) const;

  // That distance (m) without nearest points, as a lower bound for certified edge checks
  // and clearance margins: exact up to 1e-8 m below it, 0 when colliding (or within 1e-9 m),
  // +infinity without obstacles. Cheaper than distance() near contact: boxes against
  // boxes, small meshes by their triangle pairs (triangle_pairs.hpp), no separate
  // collision query. kClearanceRelErr is the relative error it may have (none now).
  // cap: the caller needs nothing above it (a running minimum); the answer is then
  // min(cap, clearance) (to the same 1e-8 m), and obstacles beyond cap are not looked at.
  double clearance(const Isometry &world_T_object,
                   double cap = std::numeric_limits<double>::infinity()) const;
  static constexpr double kClearanceRelErr = 0.0;

  // Where the object at world_T_object nears the obstacles: the nearest points of every
  // pair of object and obstacle triangles within `reach` (m), at most max_points of them,
  // nearest first (meshes too large for the pair test give one pair per obstacle, its
  // nearest). False, with `out` empty, when the object collides. For contact-following
  // motions (plan/compliant_slide.hpp): each pair is a constraint on the next step.
  bool near_points(const Isometry &world_T_object, double reach, size_t max_points,
                   std::vector<NearPoints> &out) const;

  size_t obstacle_count() const;
  // Obstacle i's hierarchy (in its mesh's frame), shared: a robot's collision checks
  // reuse it instead of building their own. Throws OUT_OF_RANGE for i >= obstacle_count().
  std::shared_ptr<const fcl::BVHModel<fcl::OBBRSS<double>>> obstacle_hierarchy(size_t i) const;

 private:
  struct Impl;
  std::unique_ptr<const Impl> impl_;
};

}  // namespace dp
