#include "geometry/scene.hpp"

#include <cmath>
#include <sstream>

#include "core/error.hpp"

namespace dp {
namespace {

std::string fmt(double v) {
  std::ostringstream s;
  s.precision(9);
  s << v;
  return s.str();
}

std::string position(const Isometry &pose) {
  const Eigen::Vector3d p = pose.translation();
  return "(" + fmt(p.x()) + ", " + fmt(p.y()) + ", " + fmt(p.z()) + ")";
}

}  // namespace

void require_valid_name(const std::string &name, const std::string &what) {
  require(!name.empty() && name.size() <= 63, DP_ERR_INVALID_ARGUMENT,
          what + " must be 1..63 bytes long, got " + std::to_string(name.size()));
  for (unsigned char c : name)
    require(c >= 0x20 && c != 0x7f, DP_ERR_INVALID_ARGUMENT,
            what + " contains a control character");
}

void Scene::require_editable() const {
  require(!committed(), DP_ERR_INVALID_STATE, "the scene is committed and cannot be edited");
}

void Scene::add_obstacle(const std::string &name, std::shared_ptr<const Mesh> mesh,
                         const Isometry &pose) {
  require_editable();
  require_valid_name(name, "obstacle name");
  for (const WorldObstacle &o : obstacles_)
    require(o.name != name, DP_ERR_INVALID_ARGUMENT,
            "an obstacle named '" + name + "' already exists");
  require(mesh != nullptr, DP_ERR_NULL_POINTER, "mesh is NULL");
  obstacles_.push_back({name, std::move(mesh), pose});
}

void Scene::set_object(const std::string &name, std::shared_ptr<const Mesh> mesh,
                       const Isometry &mesh_pose) {
  require_editable();
  require_valid_name(name, "object name");
  require(mesh != nullptr, DP_ERR_NULL_POINTER, "mesh is NULL");
  object_ = SceneObject{name, std::move(mesh), mesh_pose};
}

void Scene::set_start(const Isometry &pose) {
  require_editable();
  start_ = pose;
}

void Scene::set_goal(const Isometry &pose) {
  require_editable();
  goal_ = pose;
}

void Scene::set_bounds(const Eigen::Vector3d &min, const Eigen::Vector3d &max) {
  require_editable();
  static const char *axis[] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    require(std::isfinite(min[i]) && std::isfinite(max[i]), DP_ERR_NOT_FINITE,
            std::string("bounds on ") + axis[i] + " are not finite");
    require(min[i] < max[i], DP_ERR_OUT_OF_RANGE,
            std::string("bounds on ") + axis[i] + ": min " + fmt(min[i]) + " is not below max " +
                fmt(max[i]));
  }
  bounds_ = Bounds{min, max};
}

void Scene::set_constraints(const TaskConstraints &constraints) {
  require_editable();
  constraints.validate();
  constraints_ = constraints;
}

std::shared_ptr<const ConstraintFrame> Scene::constraint_frame() const {
  if (!constraints_.any() || !start_) return nullptr;
  return std::make_shared<const ConstraintFrame>(constraints_, *start_);
}

void Scene::commit() {
  require_editable();
  std::string missing;
  if (!object_) missing += ", object";
  if (!start_) missing += ", start";
  if (!goal_) missing += ", goal";
  if (!bounds_) missing += ", bounds";
  if (!missing.empty())
    throw Error(DP_ERR_INVALID_STATE, "cannot commit: the scene has no " + missing.substr(2));
  world_ = std::make_unique<const CollisionWorld>(obstacles_, object_->mesh, object_->mesh_pose);
}

const CollisionWorld &Scene::world() const {
  require(committed(), DP_ERR_INVALID_STATE, "the scene is not committed (call dp_scene_commit)");
  return *world_;
}

std::string Scene::bounds_violation(const Isometry &pose) const {
  static const char *axis[] = {"x", "y", "z"};
  const Eigen::Vector3d p = pose.translation();
  for (int i = 0; i < 3; ++i) {
    if (p[i] < bounds_->min[i])
      return std::string(axis[i]) + " = " + fmt(p[i]) + " is below the minimum " +
             fmt(bounds_->min[i]);
    if (p[i] > bounds_->max[i])
      return std::string(axis[i]) + " = " + fmt(p[i]) + " is above the maximum " +
             fmt(bounds_->max[i]);
  }
  return "";
}

void Scene::validate() const {
  const CollisionWorld &w = world();
  const std::pair<const char *, const Isometry *> poses[] = {{"start", &*start_},
                                                             {"goal", &*goal_}};
  for (const auto &[label, pose] : poses) {
    const std::string out = bounds_violation(*pose);
    require(out.empty(), DP_ERR_OUT_OF_BOUNDS,
            std::string(label) + " pose at " + position(*pose) + " is outside the bounds: " + out);
    if (const auto frame = constraint_frame()) {
      const std::string why = frame->violation(*pose);
      require(why.empty(), DP_ERR_OUT_OF_BOUNDS,
              std::string(label) + " pose at " + position(*pose) +
                  " violates the task constraints: " + why);
    }
    const int hit = w.first_collision(*pose);
    require(hit < 0, DP_ERR_IN_COLLISION,
            std::string(label) + " pose at " + position(*pose) + ": object '" + object_->name +
                "' collides with obstacle '" + (hit >= 0 ? obstacles_[hit].name : "") + "'");
  }
}

}  // namespace dp
