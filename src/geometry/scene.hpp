// A scene: obstacles, the moving object, start and goal poses and position bounds. It is
// edited, then committed (which builds the collision world) and is immutable afterwards.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "geometry/collision_world.hpp"
#include "geometry/task_constraints.hpp"

namespace dp {

struct SceneObject {
  std::string name;
  std::shared_ptr<const Mesh> mesh;
  Isometry mesh_pose = Isometry::Identity();  // object_T_mesh
};

struct Bounds {
  Eigen::Vector3d min, max;
};

class Scene {
 public:
  // Edits; each throws INVALID_STATE once committed, and leaves the scene unchanged on
  // failure. Names are 1..63 bytes without control characters; obstacle names are unique.
  void add_obstacle(const std::string &name, std::shared_ptr<const Mesh> mesh,
                    const Isometry &pose);
  void set_object(const std::string &name, std::shared_ptr<const Mesh> mesh,
                  const Isometry &mesh_pose);
  void set_start(const Isometry &pose);
  void set_goal(const Isometry &pose);
  // Throws NOT_FINITE, OUT_OF_RANGE (min >= max on an axis).
  void set_bounds(const Eigen::Vector3d &min, const Eigen::Vector3d &max);
  // Throws what TaskConstraints::validate throws.
  void set_constraints(const TaskConstraints &constraints);

  // Requires object, start, goal and bounds (INVALID_STATE names what is missing).
  void commit();
  bool committed() const { return world_ != nullptr; }

  // Throws OUT_OF_BOUNDS (also for a pose outside the task constraints) or IN_COLLISION
  // naming start/goal (and the obstacle or the constraint); requires a committed scene.
  void validate() const;
  // "" if the pose is inside the bounds, else a sentence saying which axis is out.
  std::string bounds_violation(const Isometry &pose) const;

  const std::vector<WorldObstacle> &obstacles() const { return obstacles_; }
  const std::optional<SceneObject> &object() const { return object_; }
  const std::optional<Isometry> &start() const { return start_; }
  const std::optional<Isometry> &goal() const { return goal_; }
  const std::optional<Bounds> &bounds() const { return bounds_; }
  const TaskConstraints &constraints() const { return constraints_; }
  // The constraints bound to the start pose; null when there are none (or no start).
  std::shared_ptr<const ConstraintFrame> constraint_frame() const;
  // Throws INVALID_STATE if not committed.
  const CollisionWorld &world() const;

 private:
  void require_editable() const;
  std::vector<WorldObstacle> obstacles_;
  std::optional<SceneObject> object_;
  std::optional<Isometry> start_, goal_;
  std::optional<Bounds> bounds_;
  TaskConstraints constraints_;
  std::unique_ptr<const CollisionWorld> world_;
};

// Checks a name for an obstacle or object. Throws INVALID_ARGUMENT.
void require_valid_name(const std::string &name, const std::string &what);

}  // namespace dp
