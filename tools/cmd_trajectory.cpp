// `demoplan trajectory --scene SCENE.json --path PATH.json --robot URDF --base B --tip T
//  --grasp x,y,z,qw,qx,qy,qz [--base-pose x,y,z,qw,qx,qy,qz] [--rest-joints N=V,...]
//  [--joint-limits joint_limits.yaml] [--velocity-scaling S] [--acceleration-scaling S]
//  [--rate HZ] --out TRAJ.json [--csv TRAJ.csv] [--json] [--progress]`: the robot's joint
// trajectory carrying the scene's object along a planned object path (dp_plan_robot).
// PATH.json is a path file (docs/file-formats.md), as `demoplan plan --out` writes it,
// read by dp_path_load_json. TRAJ.json is written by dp_trajectory_write_json (shaped like ROS
// trajectory_msgs/JointTrajectory, docs/file-formats.md), TRAJ.csv by
// dp_trajectory_write_csv. Exits 3 when no trajectory was found (nothing is written
// then), after printing the report; 1 for bad input (an empty path file among them).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "cli_util.hpp"

namespace {

dp_robot_plan_def default_robot_plan_def() {
  dp_robot_plan_def def;
  dp_robot_plan_def_init(&def);
  return def;
}

// The CLI's one default of its own: a person at a terminal (or a CI job under a
// sanitizer) waits longer for a trajectory than the library's 10 s, which suits a cell
// controller's loop. Every other default is the library's (dp_robot_plan_def_init).
constexpr double kCliTimeLimit = 30.0;

struct Options {
  std::string scene, path, robot, base, tip, tool, grasp, base_pose, seed, srdf, out;
  std::string max_velocity, max_acceleration, rest, joint_limits, csv;
  std::vector<std::string> package_dirs;
  double rate = default_robot_plan_def().rate_hz, time_limit = kCliTimeLimit;
  double velocity_scaling = 1, acceleration_scaling = 1;
  bool velocity_scaling_given = false, acceleration_scaling_given = false;
  uint64_t random_seed = 0;
  bool no_meshes = false, json = false;
};

struct Handles {
  dp_scene *scene = nullptr;
  dp_robot *robot = nullptr;
  dp_trajectory *trajectory = nullptr;
  ~Handles() {
    dp_trajectory_destroy(trajectory);
    dp_robot_destroy(robot);
    dp_scene_destroy(scene);
  }
};

std::vector<double> parse_list(const std::string &text, const std::string &what) {
  size_t n = text.empty() ? 0 : 1;
  for (char c : text) n += c == ',';
  return cli::parse_numbers(text, n, what);
}

// One value for every joint, or one per joint.
std::vector<double> per_joint(const std::string &text, size_t dof, const std::string &what) {
  std::vector<double> v = parse_list(text, what);
  if (v.size() == 1) v.assign(dof, v[0]);
  if (v.size() != dof)
    throw CLI::ValidationError(what,
                               "give one value or " + std::to_string(dof) + " (one per joint)");
  for (double x : v)
    if (!(x > 0) || !std::isfinite(x))
      throw CLI::ValidationError(what, "every value must be finite and > 0");
  return v;
}

// The poses of a path file, read by dp_path_load_json (the library's one reader of the
// format, which names the file and the field of any error).
std::vector<double> read_path(const std::string &file) {
  dp_path *p = nullptr;
  cli::check(dp_path_load_json(file.c_str(), &p));
  std::unique_ptr<dp_path, void (*)(dp_path *)> owner(p, dp_path_destroy);
  std::vector<double> poses = cli::fetch<double>(
      [p](double *b, size_t c, size_t *n) { return dp_path_poses(p, b, c, n); }, 7);
  if (poses.empty()) {
    const char *status = dp_plan_status_name(dp_path_status(p));
    std::string why = std::string("\"poses\" is empty (status \"") + (status ? status : "?") + "\"";
    if (*dp_path_message(p)) why += std::string(": ") + dp_path_message(p);
    throw cli::CallError(
        DP_ERR_TOO_FEW_POSES,
        file + ": " + why +
            "): the object path has no pose for the robot to follow. `demoplan plan` exits 3 "
            "when it finds no path; plan again (e.g. with a larger --time-limit) and use its "
            "--out only when it exits 0");
  }
  return poses;
}

const char *outcome_name(int32_t o) {
  const char *name = dp_robot_plan_outcome_name(o);
  return name ? name : "unknown";
}

nlohmann::json report_json(const dp_trajectory *t, const dp_robot_plan_report &r) {
  return {{"outcome", outcome_name(r.outcome)},
          {"message", dp_trajectory_message(t)},
          {"samples", r.samples},
          {"followed", r.followed},
          {"breaks", r.breaks},
          {"ik_failures", r.ik_failures},
          {"blend_tolerance", r.blend_tolerance},
          {"time_scaling", r.time_scaling},
          {"seconds", r.seconds},
          {"points", dp_trajectory_count(t)},
          {"duration", dp_trajectory_duration(t)}};
}

// Library messages name the def's fields; the user gave flags.
const cli::Renames flag_names = {
    {"give def->max_velocity or a joint_limits.yaml", "give --max-velocity or --joint-limits"},
    {"def->max_velocity", "--max-velocity"},
    {"def->max_acceleration", "--max-acceleration"},
    {"def->seed", "--seed-joints"},
    {"def->rest_joint_values", "--rest-joints"},
    {"def->rest_joint_names", "--rest-joints"},
    {"def->world_T_base", "--base-pose"},
    {"def->object_T_tool", "--grasp"},
    {"def->tool_pose", "--tool"},
    {"def->velocity_scaling", "--velocity-scaling"},
    {"def->acceleration_scaling", "--acceleration-scaling"},
    {"def->rate_hz", "--rate"},
    {"def->time_limit_s", "--time-limit"},
    {"def->base_link", "--base"},
    {"def->tip_link", "--tip"},
    {"dp_robot_def.joint_limits_path", "--joint-limits"},
    {"seed[", "--seed-joints["}};

bool run_checked(const Options &o);

bool run(const Options &o) {
  return cli::user_terms(flag_names, [&] { return run_checked(o); });
}

void check_scaling(double s, const char *flag) {
  if (!(s > 0 && s <= 1)) throw CLI::ValidationError(flag, "a scaling factor must be in (0, 1]");
}

bool run_checked(const Options &o) {
  if (!(o.rate > 0 && o.rate <= 1e6))
    throw CLI::ValidationError("--rate", "must be in (0, 1e6] Hz");
  if (!(o.time_limit > 0) || !std::isfinite(o.time_limit))
    throw CLI::ValidationError("--time-limit", "must be finite and > 0 seconds");
  if (o.velocity_scaling_given) check_scaling(o.velocity_scaling, "--velocity-scaling");
  if (o.acceleration_scaling_given) check_scaling(o.acceleration_scaling, "--acceleration-scaling");
  Handles h;
  cli::progress("trajectory", "reading the scene " + o.scene);
  cli::check(dp_scene_load(o.scene.c_str(), &h.scene));
  const std::vector<double> poses = read_path(o.path);

  dp_robot_def rdef;
  dp_robot_def_init(&rdef);
  rdef.base_link = o.base.c_str();
  rdef.tip_link = o.tip.c_str();
  if (!o.tool.empty()) {
    const std::vector<double> t = cli::parse_numbers(o.tool, 7, "--tool");
    std::copy(t.begin(), t.end(), rdef.tool_pose);
  }
  std::vector<const char *> dirs;
  for (const std::string &d : o.package_dirs) dirs.push_back(d.c_str());
  rdef.package_dirs = dirs.data();
  rdef.package_dir_count = dirs.size();
  rdef.require_meshes = o.no_meshes ? 0 : 1;
  rdef.srdf_path = o.srdf.empty() ? nullptr : o.srdf.c_str();
  // --rest-joints NAME=VALUE,...: where joints off the chain stay.
  std::vector<std::string> rest_names;
  std::vector<double> rest_values;
  for (size_t start = 0; !o.rest.empty() && start <= o.rest.size();) {
    const size_t end = std::min(o.rest.find(',', start), o.rest.size());
    const std::string item = o.rest.substr(start, end - start);
    const size_t eq = item.find('=');
    if (eq == std::string::npos || eq == 0)
      throw CLI::ValidationError("--rest-joints", "'" + item + "' is not NAME=VALUE");
    rest_names.push_back(item.substr(0, eq));
    rest_values.push_back(cli::parse_numbers(item.substr(eq + 1), 1, "--rest-joints")[0]);
    start = end + 1;
  }
  std::vector<const char *> rest_ptrs;
  for (const std::string &s : rest_names) rest_ptrs.push_back(s.c_str());
  rdef.rest_joint_names = rest_ptrs.data();
  rdef.rest_joint_values = rest_values.data();
  rdef.rest_joint_count = rest_ptrs.size();
  rdef.joint_limits_path = o.joint_limits.empty() ? nullptr : o.joint_limits.c_str();
  cli::progress("trajectory", "loading the robot " + o.robot);
  cli::check(dp_robot_load_urdf(o.robot.c_str(), &rdef, &h.robot));
  const size_t dof = dp_robot_dof(h.robot);
  double default_vs = 1, default_as = 1;
  cli::check(dp_robot_default_scaling(h.robot, &default_vs, &default_as));

  dp_robot_plan_def def;
  dp_robot_plan_def_init(&def);
  const std::vector<double> grasp = cli::parse_numbers(o.grasp, 7, "--grasp");
  std::copy(grasp.begin(), grasp.end(), def.object_T_tool);
  if (!o.base_pose.empty()) {
    const std::vector<double> b = cli::parse_numbers(o.base_pose, 7, "--base-pose");
    std::copy(b.begin(), b.end(), def.world_T_base);
  }
  std::vector<double> seed, vmax, amax;
  if (!o.seed.empty()) {
    seed = parse_list(o.seed, "--seed-joints");
    def.seed = seed.data();
    if (seed.size() != dof)
      throw CLI::ValidationError("--seed-joints",
                                 "give " + std::to_string(dof) + " values (one per joint)");
  }
  if (!o.max_velocity.empty()) {
    vmax = per_joint(o.max_velocity, dof, "--max-velocity");
    def.max_velocity = vmax.data();
  }
  if (!o.max_acceleration.empty()) {
    amax = per_joint(o.max_acceleration, dof, "--max-acceleration");
    def.max_acceleration = amax.data();
  }
  def.rate_hz = o.rate;
  def.time_limit_s = o.time_limit;
  def.random_seed = o.random_seed;
  // Without the flags, the joint_limits file's default scaling factors (MoveIt's rule).
  def.velocity_scaling = o.velocity_scaling_given ? o.velocity_scaling : default_vs;
  def.acceleration_scaling = o.acceleration_scaling_given ? o.acceleration_scaling : default_as;
  cli::progress("trajectory", "planning the robot's motion along " +
                                  std::to_string(poses.size() / 7) + " path poses (time limit " +
                                  std::to_string(o.time_limit) + " s)");
  cli::check(dp_plan_robot(h.robot, h.scene, poses.data(), poses.size() / 7, &def, &h.trajectory));

  dp_robot_plan_report report;
  cli::check(dp_trajectory_plan_report(h.trajectory, &report));
  const bool solved = report.outcome == DP_ROBOT_PLAN_SOLVED;
  cli::progress("trajectory", std::string(outcome_name(report.outcome)) + " after " +
                                  std::to_string(report.seconds) + " s");
  if (solved) {
    cli::check(dp_trajectory_write_json(h.trajectory, o.out.c_str()));
    if (!o.csv.empty()) cli::check(dp_trajectory_write_csv(h.trajectory, o.csv.c_str()));
  }
  if (o.json) {
    nlohmann::json j = report_json(h.trajectory, report);
    j["velocity_scaling"] = def.velocity_scaling;
    j["acceleration_scaling"] = def.acceleration_scaling;
    j["out"] = solved ? nlohmann::json(o.out) : nlohmann::json(nullptr);
    j["csv"] = solved && !o.csv.empty() ? nlohmann::json(o.csv) : nlohmann::json(nullptr);
    cli::print_json(j);
  } else {
    std::printf("%s: %s\n", outcome_name(report.outcome), dp_trajectory_message(h.trajectory));
    std::printf(
        "%llu path samples, %llu followed, %llu break(s), %llu without IK; %.2f s of planning\n",
        static_cast<unsigned long long>(report.samples),
        static_cast<unsigned long long>(report.followed),
        static_cast<unsigned long long>(report.breaks),
        static_cast<unsigned long long>(report.ik_failures), report.seconds);
    if (solved)
      std::printf("trajectory: %zu points over %.3f s, %zu joints -> %s\n",
                  dp_trajectory_count(h.trajectory), dp_trajectory_duration(h.trajectory), dof,
                  o.out.c_str());
  }
  return solved;
}

cli::Register reg([](CLI::App &app) {
  auto o = std::make_shared<Options>();
  auto *cmd = app.add_subcommand(
      "trajectory", "Joint trajectory of a robot carrying the scene's object along an object path");
  cmd->add_option("--scene", o->scene, "Scene JSON (obstacles and the held object)")->required();
  cmd->add_option("--path", o->path,
                  "Object path file (format demoplan.path), as `demoplan plan --out` writes")
      ->required();
  cmd->add_option("--robot", o->robot, "URDF file")->required();
  cmd->add_option("--base", o->base, "Base link of the chain")->required();
  cmd->add_option("--tip", o->tip, "Tip link of the chain")->required();
  cmd->add_option("--grasp", o->grasp,
                  "object_T_tool: x,y,z,qw,qx,qy,qz (the tool frame in the object frame)")
      ->required();
  cmd->add_option(
         "--out", o->out,
         "Trajectory JSON to write (ROS JointTrajectory-shaped, format demoplan.trajectory)")
      ->required();
  cmd->add_option("--base-pose", o->base_pose,
                  "world_T_base: the base link in the scene, x,y,z,qw,qx,qy,qz");
  cmd->add_option("--tool", o->tool, "Tool frame in the tip frame: x,y,z,qw,qx,qy,qz");
  cmd->add_option("--seed-joints", o->seed,
                  "Start configuration hint (default: middle of the limits)");
  cmd->add_option("--rate", o->rate, "Sampling rate (Hz)")->capture_default_str();
  cmd->add_option("--max-velocity", o->max_velocity,
                  "rad/s: one value, or one per joint (default: URDF)");
  cmd->add_option(
      "--max-acceleration", o->max_acceleration,
      "rad/s^2: one value, or one per joint (default: --joint-limits, else 1 for every joint)");
  cmd->add_option(
      "--joint-limits", o->joint_limits,
      "MoveIt joint_limits.yaml: max_velocity / max_acceleration per joint (overrides the URDF)");
  auto *vs =
      cmd->add_option("--velocity-scaling", o->velocity_scaling,
                      "Scale the velocity limits, (0, 1] (default: the --joint-limits file's "
                      "default_velocity_scaling_factor, else 1)");
  auto *as =
      cmd->add_option("--acceleration-scaling", o->acceleration_scaling,
                      "Scale the acceleration limits, (0, 1] (default: the --joint-limits file's "
                      "default_acceleration_scaling_factor, else 1)");
  cmd->add_option("--csv", o->csv, "Also write the trajectory as CSV (one row per point)");
  cmd->add_option("--time-limit", o->time_limit, "Planning time limit (s)")->capture_default_str();
  cmd->add_option("--random-seed", o->random_seed, "Seed of IK restarts and joint planning")
      ->capture_default_str();
  cmd->add_option(
      "--rest-joints", o->rest,
      "Joints off the chain (e.g. the other arm): NAME=VALUE,... (rad or m; default 0)");
  cmd->add_option("--srdf", o->srdf, "SRDF whose disable_collisions pairs are not checked");
  cmd->add_option("--package-dir", o->package_dirs,
                  "Folder searched for package:// paths (repeatable)");
  cmd->add_flag("--no-meshes", o->no_meshes, "Drop collision meshes that cannot be found");
  cmd->add_flag("--json", o->json, "Machine-readable report");
  cmd->callback([o, vs, as] {
    o->velocity_scaling_given = vs->count() > 0;
    o->acceleration_scaling_given = as->count() > 0;
    if (!run(*o)) cli::exit_code() = cli::kNotReached;
  });
});

}  // namespace
