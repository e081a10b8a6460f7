// C entry points for scenes and collision queries.
#include <cmath>
#include <cstring>
#include <limits>

#include "capi/barrier.hpp"
#include "capi/call_limits.hpp"
#include "capi/handles_geometry.hpp"
#include "io/scene_json.hpp"

using dp::capi::guard;
using dp::capi::require_ptr;

namespace {

constexpr size_t scene_def_v1_size = sizeof(dp_scene_def);
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Editing calls report a committed scene before looking at their other arguments.
dp::Scene &editable(dp_scene *scene) {
  require_ptr(scene, "scene");
  dp::require(!scene->scene->committed(), DP_ERR_INVALID_STATE,
              "the scene is committed and cannot be edited");
  return *scene->scene;
}

std::string name_of(const char *name, const char *what) {
  require_ptr(name, what);
  return name;
}

void copy3(const Eigen::Vector3d &v, double out[3]) {
  for (int i = 0; i < 3; ++i) out[i] = v[i];
}

void fill_contact(const dp::DistanceQuery &q, dp_contact *out) {
  out->colliding = q.colliding ? 1 : 0;
  out->obstacle_index = q.obstacle;
  out->distance = q.distance;
  copy3(q.point_object, out->point_object);
  copy3(q.point_obstacle, out->point_obstacle);
}

// Reads an optional pose (start or goal) for the getters.
void copy_pose(const std::optional<dp::Isometry> &pose, const char *what, double out[7]) {
  dp::require(pose.has_value(), DP_ERR_INVALID_STATE, std::string("the scene has no ") + what);
  if (out) dp::pose_to7(*pose, out);
}

}  // namespace

extern "C" {

void dp_scene_def_init(dp_scene_def *def) {
  if (!def) return;
  def->struct_size = sizeof(dp_scene_def);
  def->reserved = 0;
}

dp_status dp_scene_create(const dp_scene_def *def, dp_scene **out) {
  if (out) *out = nullptr;
  return guard(__func__, [&] {
    require_ptr(out, "out");
    dp::capi::read_def(def, dp_scene_def_init, scene_def_v1_size, "def");
    auto s = std::make_unique<dp_scene>();
    s->scene = std::make_unique<dp::Scene>();
    *out = dp::capi::hand_out(std::move(s));
  });
}

dp_status dp_scene_load(const char *json_path, dp_scene **out) {
  if (out) *out = nullptr;
  return guard(__func__, [&] {
    require_ptr(out, "out");
    require_ptr(json_path, "json_path");
    auto s = std::make_unique<dp_scene>();
    s->scene = dp::load_scene_json(json_path);
    *out = dp::capi::hand_out(std::move(s));
  });
}

void dp_scene_load_def_init(dp_scene_load_def *def) {
  if (!def) return;
  std::memset(def, 0, sizeof *def);
  def->struct_size = sizeof *def;
  def->time_limit_s = DP_NO_TIME_LIMIT;
}

dp_status dp_scene_load_v2(const char *json_path, const dp_scene_load_def *def, dp_scene **out) {
  if (out) *out = nullptr;
  return guard(__func__, [&] {
    require_ptr(out, "out");
    require_ptr(json_path, "json_path");
    const dp_scene_load_def d =
        dp::capi::read_def(def, dp_scene_load_def_init, sizeof(dp_scene_load_def), "def");
    dp::CallLimits limits = dp::capi::call_limits(d.time_limit_s, d.should_stop, d.user);
    auto s = std::make_unique<dp_scene>();
    s->scene = dp::load_scene_json(json_path, &limits);
    *out = dp::capi::hand_out(std::move(s));
  });
}

void dp_scene_destroy(dp_scene *scene) { dp::capi::destroy_handle(scene, __func__); }

dp_status dp_scene_add_obstacle(dp_scene *scene, const char *name, const dp_mesh *mesh,
                                const double pose[7]) {
  return guard(__func__, [&] {
    dp::Scene &s = editable(scene);
    const std::string n = name_of(name, "name");
    require_ptr(mesh, "mesh");
    require_ptr(pose, "pose");
    s.add_obstacle(n, mesh->mesh, dp::pose_from7(pose, "pose"));
  });
}

dp_status dp_scene_set_object(dp_scene *scene, const char *name, const dp_mesh *mesh,
                              const double mesh_pose[7]) {
  return guard(__func__, [&] {
    dp::Scene &s = editable(scene);
    const std::string n = name_of(name, "name");
    require_ptr(mesh, "mesh");
    s.set_object(n, mesh->mesh,
                 mesh_pose ? dp::pose_from7(mesh_pose, "mesh_pose") : dp::Isometry::Identity());
  });
}

dp_status dp_scene_set_start(dp_scene *scene, const double pose[7]) {
  return guard(__func__, [&] {
    dp::Scene &s = editable(scene);
    require_ptr(pose, "pose");
    s.set_start(dp::pose_from7(pose, "pose"));
  });
}

dp_status dp_scene_set_goal(dp_scene *scene, const double pose[7]) {
  return guard(__func__, [&] {
    dp::Scene &s = editable(scene);
    require_ptr(pose, "pose");
    s.set_goal(dp::pose_from7(pose, "pose"));
  });
}

dp_status dp_scene_set_bounds(dp_scene *scene, const double min_xyz[3], const double max_xyz[3]) {
  return guard(__func__, [&] {
    dp::Scene &s = editable(scene);
    require_ptr(min_xyz, "min_xyz");
    require_ptr(max_xyz, "max_xyz");
    dp::require_finite(min_xyz, 3, "min_xyz");
    dp::require_finite(max_xyz, 3, "max_xyz");
    s.set_bounds(Eigen::Vector3d(min_xyz[0], min_xyz[1], min_xyz[2]),
                 Eigen::Vector3d(max_xyz[0], max_xyz[1], max_xyz[2]));
  });
}

void dp_scene_constraints_init(dp_scene_constraints *c) {
  if (!c) return;
  std::memset(c, 0, sizeof *c);
  c->struct_size = sizeof *c;
  c->frame = DP_FRAME_START;
}

dp_status dp_scene_set_constraints(dp_scene *scene, const dp_scene_constraints *c) {
  return guard(__func__, [&] {
    dp::Scene &s = editable(scene);
    if (!c) {
      s.set_constraints(dp::TaskConstraints());
      return;
    }
    const dp_scene_constraints d = dp::capi::read_def(c, dp_scene_constraints_init, sizeof *c, "c");
    dp::require(
        d.frame == DP_FRAME_START || d.frame == DP_FRAME_SCENE, DP_ERR_OUT_OF_RANGE,
        "frame must be DP_FRAME_START (0) or DP_FRAME_SCENE (1), got " + std::to_string(d.frame));
    dp::require((d.bounded & ~(DP_AXIS_ROLL | DP_AXIS_PITCH | DP_AXIS_YAW)) == 0,
                DP_ERR_OUT_OF_RANGE,
                "bounded takes DP_AXIS_ROLL, DP_AXIS_PITCH and DP_AXIS_YAW only");
    dp::require((d.locked & ~63u) == 0, DP_ERR_OUT_OF_RANGE,
                "locked takes DP_AXIS_* bits only (X, Y, Z, ROLL, PITCH, YAW)");
    dp::TaskConstraints t;
    t.frame = d.frame == DP_FRAME_START ? dp::TaskConstraints::Frame::start
                                        : dp::TaskConstraints::Frame::scene;
    for (int i = 0; i < 3; ++i) {
      t.rotation_bounded[i] = (d.bounded & (DP_AXIS_ROLL << i)) != 0;
      t.rpy_min[i] = d.rpy_min[i];
      t.rpy_max[i] = d.rpy_max[i];
    }
    for (int i = 0; i < 6; ++i) t.locked[i] = (d.locked & (1u << i)) != 0;
    s.set_constraints(t);
  });
}

dp_status dp_scene_get_constraints(const dp_scene *scene, dp_scene_constraints *out) {
  return guard(__func__, [&] {
    require_ptr(scene, "scene");
    require_ptr(out, "out");
    const uint32_t size = out->struct_size;
    dp::capi::check_struct_size(size, sizeof *out, sizeof *out, "out");
    dp_scene_constraints_init(out);
    const dp::TaskConstraints &t = scene->scene->constraints();
    out->frame = t.frame == dp::TaskConstraints::Frame::start ? DP_FRAME_START : DP_FRAME_SCENE;
    for (int i = 0; i < 3; ++i) {
      if (t.rotation_bounded[i]) out->bounded |= DP_AXIS_ROLL << i;
      out->rpy_min[i] = t.rotation_bounded[i] ? t.rpy_min[i] : 0;
      out->rpy_max[i] = t.rotation_bounded[i] ? t.rpy_max[i] : 0;
    }
    for (int i = 0; i < 6; ++i)
      if (t.locked[i]) out->locked |= 1u << i;
  });
}

dp_status dp_scene_commit(dp_scene *scene) {
  return guard(__func__, [&] { editable(scene).commit(); });
}

int32_t dp_scene_is_committed(const dp_scene *scene) {
  return dp::capi::live(scene, __func__) && scene->scene->committed() ? 1 : 0;
}

dp_status dp_scene_validate(const dp_scene *scene) {
  return guard(__func__, [&] {
    require_ptr(scene, "scene");
    scene->scene->validate();
  });
}

size_t dp_scene_obstacle_count(const dp_scene *scene) {
  return dp::capi::live(scene, __func__) ? scene->scene->obstacles().size() : 0;
}

const char *dp_scene_obstacle_name(const dp_scene *scene, size_t i) {
  if (!dp::capi::live(scene, __func__) || i >= scene->scene->obstacles().size()) return nullptr;
  return scene->scene->obstacles()[i].name.c_str();
}

dp_status dp_scene_obstacle_info(const dp_scene *scene, size_t i, double pose[7],
                                 size_t *triangles) {
  return guard(__func__, [&] {
    require_ptr(scene, "scene");
    const auto &obstacles = scene->scene->obstacles();
    dp::require(i < obstacles.size(), DP_ERR_OUT_OF_RANGE,
                "obstacle index " + std::to_string(i) + " is not below the obstacle count " +
                    std::to_string(obstacles.size()));
    if (pose) dp::pose_to7(obstacles[i].pose, pose);
    if (triangles) *triangles = obstacles[i].mesh->triangles.size();
  });
}

dp_status dp_scene_obstacle_mesh(const dp_scene *scene, size_t i, dp_mesh **out) {
  if (out) *out = nullptr;
  return guard(__func__, [&] {
    require_ptr(scene, "scene");
    require_ptr(out, "out");
    const auto &obstacles = scene->scene->obstacles();
    dp::require(i < obstacles.size(), DP_ERR_OUT_OF_RANGE,
                "obstacle index " + std::to_string(i) + " is not below the obstacle count " +
                    std::to_string(obstacles.size()));
    // The mesh is immutable and shared: the new handle is another owner, not a copy.
    *out = dp::capi::hand_out(std::unique_ptr<dp_mesh>(new dp_mesh{obstacles[i].mesh}));
  });
}

const char *dp_scene_object_name(const dp_scene *scene) {
  if (!dp::capi::live(scene, __func__) || !scene->scene->object()) return nullptr;
  return scene->scene->object()->name.c_str();
}

size_t dp_scene_object_triangles(const dp_scene *scene) {
  if (!dp::capi::live(scene, __func__) || !scene->scene->object()) return 0;
  return scene->scene->object()->mesh->triangles.size();
}

dp_status dp_scene_start(const dp_scene *scene, double pose[7]) {
  return guard(__func__, [&] {
    require_ptr(scene, "scene");
    copy_pose(scene->scene->start(), "start", pose);
  });
}

dp_status dp_scene_goal(const dp_scene *scene, double pose[7]) {
  return guard(__func__, [&] {
    require_ptr(scene, "scene");
    copy_pose(scene->scene->goal(), "goal", pose);
  });
}

dp_status dp_scene_bounds(const dp_scene *scene, double min_xyz[3], double max_xyz[3]) {
  return guard(__func__, [&] {
    require_ptr(scene, "scene");
    const auto &b = scene->scene->bounds();
    dp::require(b.has_value(), DP_ERR_INVALID_STATE, "the scene has no bounds");
    if (min_xyz) copy3(b->min, min_xyz);
    if (max_xyz) copy3(b->max, max_xyz);
  });
}

dp_status dp_scene_check_pose(const dp_scene *scene, const double pose[7], dp_contact *out) {
  return guard(__func__, [&] {
    require_ptr(scene, "scene");
    require_ptr(pose, "pose");
    require_ptr(out, "out");
    const dp::CollisionWorld &world = scene->scene->world();
    const int hit = world.first_collision(dp::pose_from7(pose, "pose"));
    out->colliding = hit >= 0 ? 1 : 0;
    out->obstacle_index = hit;
    out->distance = kNaN;
    for (int i = 0; i < 3; ++i) out->point_object[i] = out->point_obstacle[i] = kNaN;
  });
}

dp_status dp_scene_distance(const dp_scene *scene, const double pose[7], dp_contact *out) {
  return guard(__func__, [&] {
    require_ptr(scene, "scene");
    require_ptr(pose, "pose");
    require_ptr(out, "out");
    fill_contact(scene->scene->world().distance(dp::pose_from7(pose, "pose")), out);
  });
}

}  // extern "C"
