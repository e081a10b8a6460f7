#include "task/task_file.hpp"

#include <filesystem>

#include "core/error.hpp"
#include "core/input_file.hpp"
#include "core/input_limits.hpp"
#include "core/json_fields.hpp"
#include "task/section.hpp"

namespace dp::task {

namespace {

using nlohmann::json;

// A required key: `present` is what the read returned.
void need(bool present, const Section &s, const char *key) {
  require(present, DP_ERR_PARSE, s.at(key) + ": missing");
}

void read_recording(Section &top, const std::string &dir, TaskSpec &t) {
  const json *j = top.find("recording");
  if (!j) return;
  Section s(*j, "recording", dir);
  Recording r;
  dp_tracker_def_init(&r.tracker);
  need(s.file("rig", r.rig), s, "rig");
  need(s.file("objects", r.objects), s, "objects");
  need(s.text("moving", r.moving), s, "moving");
  need(s.text("fixed", r.fixed), s, "fixed");
  s.non_negative("smoothing_sigma_s", r.smoothing_sigma_s);
  s.pose("fixed_pose", r.scene_T_fixed);
  s.flag("tracking", r.tracker.tracking);
  s.non_negative("sync_tolerance_s", r.tracker.sync_tolerance_s);
  s.positive("huber_px", r.tracker.huber_px);
  s.positive("outlier_marker_px", r.tracker.outlier_marker_px);
  s.positive("reprojection_gate_px", r.tracker.reprojection_gate_px);
  s.positive("max_marker_distance_m", r.tracker.max_marker_distance_m);
  s.finish();
  t.recording = std::move(r);
}

void read_robot(Section &top, const std::string &dir, TaskSpec &t) {
  const json *j = top.find("robot");
  if (!j) return;
  Section s(*j, "robot", dir);
  Robot r;
  need(s.file("urdf", r.urdf), s, "urdf");
  need(s.text("tip_link", r.tip_link), s, "tip_link");
  s.text("base_link", r.base_link);
  s.file("srdf", r.srdf);
  s.file("joint_limits", r.joint_limits);
  s.pose("tool_pose", r.tool_pose);
  s.pose("base_pose", r.base_pose);
  s.pose("grasp", r.grasp);
  s.flag("require_meshes", r.require_meshes);
  s.integer("self_collision_samples", r.self_collision_samples);
  double v = 0;
  if (s.positive("velocity_scaling", v)) r.velocity_scaling = v;
  if (s.positive("acceleration_scaling", v)) r.acceleration_scaling = v;
  s.numbers("seed_joints", r.seed_joints);
  s.numbers("max_velocity", r.max_velocity);
  s.numbers("max_acceleration", r.max_acceleration);
  if (const json *dirs = s.find("package_dirs")) {
    require(dirs->is_array(), DP_ERR_PARSE,
            s.at("package_dirs") + ": expected an array of folders, got " +
                json_fields::describe(*dirs));
    for (size_t i = 0; i < dirs->size(); ++i)
      r.package_dirs.push_back(resolve(
          dir, json_fields::as_string((*dirs)[i], json_fields::index(s.at("package_dirs"), i))));
  }
  if (const json *rest = s.find("rest_joints")) {
    Section names(*rest, s.at("rest_joints"), dir);
    for (const auto &kv : rest->items()) {
      double value = 0;
      names.number(kv.key().c_str(), value);
      r.rest_joints.emplace_back(kv.key(), value);
    }
  }
  s.finish();
  t.robot = std::move(r);
}

void read_ranking(Section &top, TaskSpec &t) {
  dp_rank_def_init(&t.rank);
  t.rank.fit = DP_FIT_SPLINE;  // as dp_plan_object ranks without a def (and the CLI)
  const json *j = top.find("ranking");
  if (!j) return;
  Section s(*j, "ranking", "");
  std::string name;
  if (s.text("coordinate", name)) {
    require(dp_coordinate_from_name(name.c_str(), &t.rank.coordinate) == DP_OK, DP_ERR_UNKNOWN_NAME,
            s.at("coordinate") + ": unknown coordinate \"" + excerpt(name) +
                "\" (expected auto, x, y, z, roll, pitch, yaw or angle)");
  }
  if (s.text("fit", name)) {
    require(name == "polynomial" || name == "spline", DP_ERR_UNKNOWN_NAME,
            s.at("fit") + ": unknown fit \"" + excerpt(name) +
                "\" (expected \"polynomial\" or \"spline\")");
    t.rank.fit = name == "polynomial" ? DP_FIT_POLYNOMIAL : DP_FIT_SPLINE;
  }
  s.integer("degree", t.rank.degree);
  s.non_negative("smoothing", t.rank.smoothing);
  s.integer("derivative", t.rank.derivative);
  s.non_negative("min_range_m", t.rank.min_range_m);
  s.non_negative("min_range_rad", t.rank.min_range_rad);
  s.non_negative("min_confidence", t.rank.min_confidence);  // above 1: the ranking names it
  s.flag("weight_by_confidence", t.rank.weight_by_confidence);
  s.finish();
}

void read_planning(Section &top, TaskSpec &t) {
  dp_plan_def_init(&t.plan);
  t.planner = t.plan.planner;
  const json *j = top.find("planning");
  if (!j) return;
  Section s(*j, "planning", "");
  dp_plan_def &p = t.plan;
  s.text("planner", t.planner);
  s.count64("seed", p.seed);
  s.positive("segment_time", p.segment_time);
  s.positive("time_limit", p.time_limit);
  s.positive("first_try_time", p.first_try_time);
  s.number("budget_growth", p.budget_growth);
  s.non_negative("range", p.range);
  s.non_negative("checks_per_second", p.checks_per_second);
  s.non_negative("max_step_m", p.max_step_m);
  s.non_negative("max_step_rad", p.max_step_rad);
  s.non_negative("rotation_length", p.rotation_length);
  s.count("max_candidates", p.max_candidates);
  s.non_negative("min_separation_s", p.min_separation_s);
  s.positive("free_pose_radius", p.free_pose_radius);
  s.flag("postprocess", p.postprocess);
  s.flag("subdivide", p.subdivide);
  s.non_negative("split_try_time", p.split_try_time);
  s.positive("resolution", p.resolution);
  s.non_negative("clearance_margin", p.clearance_margin);
  s.count64("max_checks", p.max_checks);
  s.flag("local_moves", p.local_moves);
  s.finish();
}

void read_trajectory(Section &top, TaskSpec &t) {
  dp_robot_plan_def_init(&t.trajectory);
  const json *j = top.find("trajectory");
  if (!j) return;
  require(t.robot.has_value(), DP_ERR_PARSE,
          "trajectory: given without \"robot\" (the trajectory needs a robot)");
  Section s(*j, "trajectory", "");
  dp_robot_plan_def &d = t.trajectory;
  s.positive("default_max_acceleration", d.default_max_acceleration);
  s.positive("max_translation_step", d.max_translation_step);
  s.positive("max_rotation_step", d.max_rotation_step);
  s.positive("max_joint_step", d.max_joint_step);
  s.positive("check_resolution", d.check_resolution);
  s.non_negative("path_tolerance", d.path_tolerance);
  s.positive("rate_hz", d.rate_hz);
  s.positive("time_limit_s", d.time_limit_s);
  s.count64("random_seed", d.random_seed);
  s.flag("self_collision", d.self_collision);
  s.flag("check_held_object", d.check_held_object);
  s.finish();
}

TaskSpec read_task(const json &doc, const std::string &path) {
  const std::string dir = std::filesystem::path(path).parent_path().string();
  Section top(doc, "", dir);
  TaskSpec t;
  t.file = path;
  std::string format;
  if (top.text("format", format))
    require(format == "demoplan.task", DP_ERR_PARSE,
            "format: \"" + excerpt(format) + "\" is not \"demoplan.task\"");
  if (const json *v = top.find("version"))
    require(v->is_number_integer() && v->get<int64_t>() == 1, DP_ERR_UNSUPPORTED,
            "version: only version 1 is known, got " + excerpt(v->dump()));
  need(top.file("scene", t.scene), top, "scene");
  read_recording(top, dir, t);
  const bool csv = top.file("demonstration", t.demonstration);
  require(csv != t.recording.has_value(), DP_ERR_PARSE,
          csv ? "give either \"recording\" or \"demonstration\", not both"
              : "missing the demonstration: give \"recording\" (rig, objects, moving, fixed) or "
                "\"demonstration\" (a pose CSV)");
  read_robot(top, dir, t);
  read_ranking(top, t);
  read_planning(top, t);
  read_trajectory(top, t);
  top.positive("time_limit_s", t.time_limit_s);
  top.finish();
  return t;
}

}  // namespace

TaskSpec load_task_file(const std::string &path) {
  const std::string text = read_input_file(path, "task file", input_limit(DP_INPUT_JSON));
  try {
    return read_task(json_fields::parse_json(text), path);
  } catch (const Error &e) {
    throw Error(e.status(), path + ": " + e.what());
  }
}

}  // namespace dp::task
