// Collision checking of a robot: its links' shapes (URDF primitives and meshes, as FCL
// geometry) against a scene's obstacles, and against each other (self-collision).
//
// Self-collision pairs: every pair of links with geometry is checked except the disabled
// ones. Disabled pairs come from an SRDF's <disable_collisions> when one is given;
// otherwise they are computed as the MoveIt setup assistant does: adjacent links (a link
// and the nearest ancestor that has geometry), and pairs that collide in none or in all
// of many random configurations of the whole model (seeded, so the same model always
// gives the same pairs). The computation runs once, when the object is made; the object
// is then immutable and may be queried from several threads.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/deadline.hpp"
#include "core/pose.hpp"
#include "geometry/collision_world.hpp"
#include "geometry/scene.hpp"
#include "robot/link_geometry.hpp"
#include "robot/link_poses.hpp"
#include "robot/urdf_model.hpp"

namespace dp {

// Why a pair of links is not checked.
enum class PairReason { srdf, adjacent, never, always };
const char *pair_reason_name(PairReason reason);

struct LinkPair {
  int a = -1, b = -1;  // link indices, a < b
  PairReason reason = PairReason::adjacent;
};

// Reads the <disable_collisions link1= link2=/> elements of an SRDF file. Throws IO
// (unreadable), PARSE (malformed XML, no <robot>, an element without both links).
std::vector<std::pair<std::string, std::string>> load_srdf_disabled_pairs(const std::string &path);

struct SelfCollisionOptions {
  // Disabled pairs by name (an SRDF's). When set (has_srdf), nothing is computed.
  bool has_srdf = false;
  std::vector<std::pair<std::string, std::string>> srdf_pairs;
  int samples = 1000;  // random configurations for the never/always test; >= 10
  uint64_t random_seed = 0;
};

// A scene's obstacles as FCL hierarchies in the world frame.
class ObstacleSet {
 public:
  // Builds a hierarchy per distinct mesh.
  explicit ObstacleSet(const std::vector<WorldObstacle> &obstacles);
  // Shares the hierarchies of a committed scene's collision world (nothing is built).
  // Throws INVALID_STATE for an uncommitted scene.
  explicit ObstacleSet(const Scene &scene);
  ~ObstacleSet();
  ObstacleSet(const ObstacleSet &) = delete;
  ObstacleSet &operator=(const ObstacleSet &) = delete;
  size_t size() const;
  const std::string &name(size_t i) const;

  struct Impl;
  const Impl &impl() const { return *impl_; }

 private:
  std::unique_ptr<const Impl> impl_;
};

// What a configuration collides with; link < 0 when it is free.
struct RobotContact {
  int link = -1;
  int other_link = -1;  // self-collision: the second link
  int obstacle = -1;    // obstacle index, or -1 for self-collision
};

class RobotCollision {
 public:
  // meshes: load_link_meshes(*model). An SRDF pair naming a link that is not in the model
  // is skipped with a warning. Throws OUT_OF_RANGE (samples), OUT_OF_MEMORY/INTERNAL
  // from FCL, TIMEOUT / CANCELLED (limits: polled before every mesh hierarchy is built
  // and before every pair test of the self-collision sampling; null: no limit).
  // rest: values of the joints off a chain (LinkPoses), one per model joint or empty.
  RobotCollision(std::shared_ptr<const RobotModel> model, const LinkMeshes &meshes,
                 const SelfCollisionOptions &options, std::vector<double> rest = {},
                 CallLimits *limits = nullptr);
  ~RobotCollision();
  RobotCollision(const RobotCollision &) = delete;
  RobotCollision &operator=(const RobotCollision &) = delete;

  const RobotModel &model() const { return *model_; }
  const LinkPoses &poses() const { return poses_; }
  const std::vector<LinkPair> &checked_pairs() const { return checked_; }
  const std::vector<LinkPair> &disabled_pairs() const { return disabled_; }
  bool has_geometry(int link) const;

  // world_T_link for every link (LinkPoses::in_world). First collision of a link with an
  // obstacle (links in model order, obstacles in scene order); then, if self is true,
  // the first colliding checked pair.
  RobotContact check(const std::vector<Isometry> &world_T_link, const ObstacleSet *obstacles,
                     bool self) const;

  // "link 'X' with obstacle 'G'" / "links 'A' and 'B'" / "free".
  std::string describe(const RobotContact &c, const ObstacleSet *obstacles) const;

 private:
  struct Impl;
  bool pair_collides(const std::vector<Isometry> &world_T_link, int a, int b) const;
  void compute_pairs(const SelfCollisionOptions &options, CallLimits *limits);

  std::shared_ptr<const RobotModel> model_;
  LinkPoses poses_;
  std::unique_ptr<Impl> impl_;
  std::vector<LinkPair> checked_, disabled_;
};

}  // namespace dp
