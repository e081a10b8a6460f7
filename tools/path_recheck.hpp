// An independent re-check of object paths: plain FCL, none of the library's collision
// code. The scene's meshes are read through the public C API (dp_mesh_load on the mesh
// files the scene JSON names, with its units, scales, up axes and poses applied as
// docs/file-formats.md says), one fcl::BVHModel<fcl::OBBRSSd> is built per mesh, and the
// part is tested with fcl::collide against every obstacle at poses along every edge of a
// path, spaced so that no point of the part moves more than `resolution` between two
// checked poses. Used by `demoplan bench plan` (every solved path) and
// `demoplan bench recheck` (one path file).
//
// Why the scene JSON is read here: the C API gives an obstacle's pose and triangle count
// but not its mesh, nor the object's mesh_pose. What this reader finds is compared with
// what dp_scene_load found (obstacle names, poses and triangle counts, the object's
// triangle count, start and goal), so a reading that disagrees with the library's is an
// error, not a silent difference.
#pragma once

#include <cstddef>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "demoplan.h"

namespace recheck {

// What the re-check found on one path.
struct Result {
  bool colliding = false;       // some checked pose collides
  size_t edges = 0;             // poses - 1
  size_t checked_poses = 0;     // every vertex once, plus the interior poses of every edge
  size_t colliding_poses = 0;   // checked poses in collision (vertices included)
  long first_edge = -1;         // index of the first colliding edge (edge i: pose i -> i+1);
                                // a colliding first pose counts as edge 0 at t = 0
  double first_t = -1;          // its parameter in [0, 1]
  int first_obstacle = -1;      // an obstacle the first colliding pose touches
  double max_point_step_m = 0;  // largest bound (|dp| + R theta) / n over the edges
  double seconds = 0;           // wall time of the check
};

class PathChecker {
 public:
  // Reads scene_json's meshes and poses. `loaded` (may be NULL) is the same file loaded
  // by dp_scene_load: what this reader finds must agree with it (else std::runtime_error).
  PathChecker(const std::string &scene_json, const dp_scene *loaded);
  ~PathChecker();
  PathChecker(const PathChecker &) = delete;
  PathChecker &operator=(const PathChecker &) = delete;

  // Checks the path of n poses (n * 7 doubles, x y z qw qx qy qz, poses of the object
  // frame in the scene frame): pose 0, then for every edge i -> i+1 the poses at
  // t = k / m, k = 1..m, m = max(1, ceil((|dp| + R theta) / resolution)), position linear
  // in t and rotation slerp taking the short way (the path's edge definition). Every
  // pose is checked, also after a collision, to count the colliding ones.
  Result check(const double *poses7, size_t n, double resolution) const;

  // R: the largest distance of a part vertex (mesh_pose applied) from the object
  // frame's origin (m).
  double radius() const { return radius_; }
  size_t obstacle_count() const;
  const std::string &obstacle_name(size_t i) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  double radius_ = 0;
};

// One line for people ("clean: ..." or "COLLIDES: ..."), and the same as JSON.
std::string describe(const Result &r, const PathChecker &c, double resolution);
nlohmann::json to_json(const Result &r, const PathChecker &c);

}  // namespace recheck
