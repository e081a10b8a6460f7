// `demoplan scene info SCENE.json [--json]`
// `demoplan scene check SCENE.json --pose x,y,z,roll,pitch,yaw [--degrees] [--json]`
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "cli_util.hpp"

namespace {

using nlohmann::json;

struct SceneHandle {
  dp_scene *s = nullptr;
  ~SceneHandle() { dp_scene_destroy(s); }
};

std::vector<double> rpy_of(const double pose[7]) {
  double rpy[3];
  cli::check(dp_quat_to_rpy(pose + 3, rpy));
  return {rpy[0] + 0.0, rpy[1] + 0.0, rpy[2] + 0.0};  // + 0.0 turns -0 into 0
}

json pose_json(const double pose[7]) {
  return {{"pose", std::vector<double>(pose, pose + 7)},
          {"xyz", std::vector<double>(pose, pose + 3)},
          {"rpy", rpy_of(pose)}};
}

std::string pose_text(const double pose[7]) {
  const std::vector<double> r = rpy_of(pose);
  char buf[160];
  std::snprintf(buf, sizeof buf, "xyz (%.6g, %.6g, %.6g) m  rpy (%.4g, %.4g, %.4g) deg", pose[0],
                pose[1], pose[2], r[0] * 180 / M_PI, r[1] * 180 / M_PI, r[2] * 180 / M_PI);
  return buf;
}

// Bounds, collision and clearance of one pose, as the C API reports them.
struct PoseReport {
  bool in_bounds = true;
  std::string out_axis;
  dp_contact contact{};
  std::string obstacle;  // nearest or colliding obstacle's name, "" if none
};

PoseReport report(const dp_scene *scene, const double pose[7]) {
  PoseReport r;
  double lo[3], hi[3];
  cli::check(dp_scene_bounds(scene, lo, hi));
  static const char *axis[] = {"x", "y", "z"};
  for (int i = 0; i < 3 && r.in_bounds; ++i)
    if (pose[i] < lo[i] || pose[i] > hi[i]) {
      r.in_bounds = false;
      r.out_axis = axis[i];
    }
  cli::check(dp_scene_distance(scene, pose, &r.contact));
  if (r.contact.obstacle_index >= 0)
    r.obstacle = dp_scene_obstacle_name(scene, static_cast<size_t>(r.contact.obstacle_index));
  return r;
}

json report_json(const PoseReport &r) {
  json j = {
      {"in_bounds", r.in_bounds},
      {"colliding", r.contact.colliding == 1},
      {"obstacle", r.obstacle.empty() ? json(nullptr) : json(r.obstacle)},
      {"distance", std::isfinite(r.contact.distance) ? json(r.contact.distance) : json(nullptr)}};
  if (!r.in_bounds) j["out_of_bounds_axis"] = r.out_axis;
  if (!std::isnan(r.contact.point_object[0])) {
    j["point_object"] = std::vector<double>(r.contact.point_object, r.contact.point_object + 3);
    j["point_obstacle"] =
        std::vector<double>(r.contact.point_obstacle, r.contact.point_obstacle + 3);
  }
  return j;
}

std::string report_text(const PoseReport &r) {
  std::string s;
  if (!r.in_bounds) s += "OUT OF BOUNDS on " + r.out_axis + "; ";
  if (r.contact.colliding) return s + "IN COLLISION with '" + r.obstacle + "'";
  if (r.obstacle.empty()) return s + "free (no obstacles)";
  char buf[128];
  std::snprintf(buf, sizeof buf, "free, %.4g mm from '%s'", r.contact.distance * 1000,
                r.obstacle.c_str());
  return s + buf;
}

void info(const std::string &path, bool as_json) {
  SceneHandle scene;
  cli::check(dp_scene_load(path.c_str(), &scene.s));
  const size_t n = dp_scene_obstacle_count(scene.s);
  double lo[3], hi[3], start[7], goal[7];
  cli::check(dp_scene_bounds(scene.s, lo, hi));
  cli::check(dp_scene_start(scene.s, start));
  cli::check(dp_scene_goal(scene.s, goal));
  const PoseReport rs = report(scene.s, start), rg = report(scene.s, goal);
  const dp_status valid = dp_scene_validate(scene.s);
  const std::string why = valid == DP_OK ? "" : dp_last_error();

  if (as_json) {
    json obstacles = json::array();
    for (size_t i = 0; i < n; ++i) {
      double pose[7];
      size_t tri = 0;
      cli::check(dp_scene_obstacle_info(scene.s, i, pose, &tri));
      json o = pose_json(pose);
      o["index"] = i;
      o["name"] = dp_scene_obstacle_name(scene.s, i);
      o["triangles"] = tri;
      obstacles.push_back(o);
    }
    json js = pose_json(start), jg = pose_json(goal);
    js.update(report_json(rs));
    jg.update(report_json(rg));
    cli::print_json(
        {{"file", path},
         {"obstacles", obstacles},
         {"object",
          {{"name", dp_scene_object_name(scene.s)},
           {"triangles", dp_scene_object_triangles(scene.s)}}},
         {"bounds",
          {{"min", std::vector<double>(lo, lo + 3)}, {"max", std::vector<double>(hi, hi + 3)}}},
         {"start", js},
         {"goal", jg},
         {"valid", valid == DP_OK},
         {"validation", valid == DP_OK ? json(nullptr) : json(why)}});
    return;
  }
  std::printf("scene %s\n", path.c_str());
  std::printf("obstacles: %zu\n", n);
  for (size_t i = 0; i < n; ++i) {
    double pose[7];
    size_t tri = 0;
    cli::check(dp_scene_obstacle_info(scene.s, i, pose, &tri));
    std::printf("  [%zu] %-20s %7zu triangles  %s\n", i, dp_scene_obstacle_name(scene.s, i), tri,
                pose_text(pose).c_str());
  }
  std::printf("object: %s, %zu triangles\n", dp_scene_object_name(scene.s),
              dp_scene_object_triangles(scene.s));
  std::printf("bounds: min (%.6g, %.6g, %.6g) max (%.6g, %.6g, %.6g) m\n", lo[0], lo[1], lo[2],
              hi[0], hi[1], hi[2]);
  std::printf("start: %s\n       %s\n", pose_text(start).c_str(), report_text(rs).c_str());
  std::printf("goal:  %s\n       %s\n", pose_text(goal).c_str(), report_text(rg).c_str());
  std::printf("valid: %s\n", valid == DP_OK ? "yes" : ("no: " + why).c_str());
}

void check_pose(const std::string &path, const std::string &pose_arg, bool degrees, bool as_json) {
  const std::vector<double> v = cli::parse_numbers(pose_arg, 6, "--pose");
  double rpy[3] = {v[3], v[4], v[5]}, pose[7] = {v[0], v[1], v[2], 1, 0, 0, 0};
  if (degrees)
    for (double &a : rpy) a *= M_PI / 180;
  SceneHandle scene;
  cli::check(dp_scene_load(path.c_str(), &scene.s));
  cli::check(dp_rpy_to_quat(rpy, pose + 3));
  const PoseReport r = report(scene.s, pose);
  if (as_json) {
    json j = pose_json(pose);
    j.update(report_json(r));
    j["file"] = path;
    cli::print_json(j);
    return;
  }
  std::printf("pose %s\n%s\n", pose_text(pose).c_str(), report_text(r).c_str());
}

cli::Register reg([](CLI::App &app) {
  auto *scene = app.add_subcommand("scene", "Inspect a scene and check poses against it");
  scene->require_subcommand(1);

  auto info_path = std::make_shared<std::string>();
  auto info_json = std::make_shared<bool>(false);
  auto *i = scene->add_subcommand("info", "Obstacles, object, bounds, start and goal validity");
  i->add_option("scene", *info_path, "Scene JSON file")->required();
  i->add_flag("--json", *info_json, "Machine-readable output");
  i->callback([=] { info(*info_path, *info_json); });

  auto check_path = std::make_shared<std::string>();
  auto pose = std::make_shared<std::string>();
  auto deg = std::make_shared<bool>(false);
  auto check_json = std::make_shared<bool>(false);
  auto *c = scene->add_subcommand("check", "Collision, distance and nearest obstacle of one pose");
  c->add_option("scene", *check_path, "Scene JSON file")->required();
  c->add_option("--pose", *pose, "x,y,z,roll,pitch,yaw (m, rad; R = Rz(yaw) Ry(pitch) Rx(roll))")
      ->required();
  c->add_flag("--degrees", *deg, "roll, pitch, yaw of --pose are in degrees");
  c->add_flag("--json", *check_json, "Machine-readable output");
  c->callback([=] { check_pose(*check_path, *pose, *deg, *check_json); });
});

}  // namespace
