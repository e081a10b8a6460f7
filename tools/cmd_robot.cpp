// `demoplan robot info URDF [--base B] [--tip T] [--json]`
// `demoplan robot fk URDF --base B --tip T --joints q1,q2,... [--json]`
// `demoplan robot ik URDF --base B --tip T --pose x,y,z,qw,qx,qy,qz [--seed-joints ...]
//  [--json]`: exits 3 when IK finds no solution (after printing the closest one).
// Common: --tool x,y,z,qw,qx,qy,qz (tip_T_tool), --package-dir DIR (repeatable),
// --no-meshes (kinematics only: missing mesh files are dropped).
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "cli_util.hpp"

namespace {

struct RobotOptions {
  std::string urdf, base, tip, tool, joints, pose, seed;
  std::vector<std::string> package_dirs;
  bool no_meshes = false, json = false;
  double tolerance = 1e-5;
  int attempts = 200;
  uint64_t random_seed = 0;
};

struct RobotHandle {
  dp_robot *r = nullptr;
  ~RobotHandle() { dp_robot_destroy(r); }
};

// Comma-separated numbers, any count.
std::vector<double> parse_list(const std::string &text, const std::string &what) {
  size_t n = text.empty() ? 0 : 1;
  for (char c : text) n += c == ',';
  return cli::parse_numbers(text, n, what);
}

void load(const RobotOptions &o, RobotHandle &robot) {
  dp_robot_def def;
  dp_robot_def_init(&def);
  def.base_link = o.base.empty() ? nullptr : o.base.c_str();
  def.tip_link = o.tip.empty() ? nullptr : o.tip.c_str();
  if (!o.tool.empty()) {
    const std::vector<double> t = cli::parse_numbers(o.tool, 7, "--tool");
    std::copy(t.begin(), t.end(), def.tool_pose);
  }
  std::vector<const char *> dirs;
  for (const std::string &d : o.package_dirs) dirs.push_back(d.c_str());
  def.package_dirs = dirs.data();
  def.package_dir_count = dirs.size();
  def.require_meshes = o.no_meshes ? 0 : 1;
  cli::check(dp_robot_load_urdf(o.urdf.c_str(), &def, &robot.r));
}

const char *type_name(int32_t t) {
  static const char *const names[] = {"fixed",     "revolute", "continuous",
                                      "prismatic", "floating", "planar"};
  return t >= 0 && t <= 5 ? names[t] : "unknown";
}

nlohmann::json joint_json(const dp_joint_info &j) {
  nlohmann::json out = {
      {"name", j.name},        {"type", type_name(j.type)},      {"parent", j.parent_link},
      {"child", j.child_link}, {"max_velocity", j.max_velocity}, {"max_effort", j.max_effort}};
  if (j.has_position_limits) out["limits"] = {j.lower, j.upper};
  if (j.mimic_joint)
    out["mimic"] = {
        {"joint", j.mimic_joint}, {"multiplier", j.mimic_multiplier}, {"offset", j.mimic_offset}};
  return out;
}

std::vector<dp_joint_info> chain_joints(const dp_robot *r) {
  std::vector<dp_joint_info> out(dp_robot_dof(r));
  for (size_t k = 0; k < out.size(); ++k)
    cli::check(dp_robot_joint_info(r, static_cast<size_t>(dp_robot_chain_joint(r, k)), &out[k]));
  return out;
}

void info(const RobotOptions &o) {
  RobotHandle robot;
  load(o, robot);
  const dp_robot *r = robot.r;
  std::vector<dp_joint_info> joints(dp_robot_joint_count(r));
  for (size_t i = 0; i < joints.size(); ++i) cli::check(dp_robot_joint_info(r, i, &joints[i]));
  if (o.json) {
    nlohmann::json j = {{"name", dp_robot_name(r)}};
    std::vector<std::string> links;
    for (size_t i = 0; i < dp_robot_link_count(r); ++i)
      links.emplace_back(dp_robot_link_name(r, i));
    j["links"] = links;
    j["joints"] = nlohmann::json::array();
    for (const dp_joint_info &ji : joints) j["joints"].push_back(joint_json(ji));
    if (!o.tip.empty()) {
      std::vector<std::string> names;
      for (const dp_joint_info &ji : chain_joints(r)) names.emplace_back(ji.name);
      j["chain"] = {
          {"base", o.base.empty() ? "(root link)" : o.base}, {"tip", o.tip}, {"joints", names}};
    }
    cli::print_json(j);
    return;
  }
  std::printf("robot %s: %zu links, %zu joints\n", dp_robot_name(r), dp_robot_link_count(r),
              joints.size());
  std::printf("%-28s %-10s %-24s %-24s %22s %8s %8s\n", "joint", "type", "parent", "child",
              "limits [rad|m]", "vel", "effort");
  for (const dp_joint_info &j : joints) {
    char limits[64] = "-";
    if (j.has_position_limits)
      std::snprintf(limits, sizeof limits, "[%.5g, %.5g]", j.lower, j.upper);
    std::printf("%-28s %-10s %-24s %-24s %22s %8.4g %8.4g%s%s\n", j.name, type_name(j.type),
                j.parent_link, j.child_link, limits, j.max_velocity, j.max_effort,
                j.mimic_joint ? "  mimics " : "", j.mimic_joint ? j.mimic_joint : "");
  }
  if (!o.tip.empty()) {
    std::printf("\nchain %s -> %s: %zu joints:", o.base.empty() ? "(root link)" : o.base.c_str(),
                o.tip.c_str(), dp_robot_dof(r));
    for (const dp_joint_info &j : chain_joints(r)) std::printf(" %s", j.name);
    std::printf("\n");
  }
}

void print_pose(const char *label, const double *p) {
  std::printf("%s x y z [m] %.6f %.6f %.6f  qw qx qy qz %.6f %.6f %.6f %.6f\n", label, p[0], p[1],
              p[2], p[3], p[4], p[5], p[6]);
}

void fk(const RobotOptions &o) {
  RobotHandle robot;
  load(o, robot);
  const std::vector<double> q = parse_list(o.joints, "--joints");
  double pose[7];
  cli::check(dp_robot_fk(robot.r, q.data(), q.size(), pose));
  if (o.json) {
    cli::print_json({{"base", o.base},
                     {"tip", o.tip},
                     {"joints", q},
                     {"pose", std::vector<double>(pose, pose + 7)}});
    return;
  }
  print_pose("pose", pose);
}

// The middle of each joint's range (0 for a joint without limits).
std::vector<double> middle_seed(const dp_robot *r) {
  std::vector<double> seed;
  for (const dp_joint_info &j : chain_joints(r))
    seed.push_back(j.has_position_limits ? (j.lower + j.upper) / 2 : 0.0);
  return seed;
}

bool ik(const RobotOptions &o) {
  RobotHandle robot;
  load(o, robot);
  const std::vector<double> pose = cli::parse_numbers(o.pose, 7, "--pose");
  const std::vector<double> seed =
      o.seed.empty() ? middle_seed(robot.r) : parse_list(o.seed, "--seed-joints");
  dp_ik_def def;
  dp_ik_def_init(&def);
  def.position_tolerance = def.orientation_tolerance = o.tolerance;
  def.max_attempts = o.attempts;
  def.random_seed = o.random_seed;
  std::vector<double> q(dp_robot_dof(robot.r));
  dp_ik_result res;
  cli::check(dp_robot_ik(robot.r, pose.data(), seed.data(), seed.size(), &def, q.data(), &res));
  std::vector<std::string> names;
  for (const dp_joint_info &j : chain_joints(robot.r)) names.emplace_back(j.name);
  if (o.json) {
    cli::print_json({{"solved", res.solved == 1},
                     {"joint_names", names},
                     {"joints", q},
                     {"position_error", res.position_error},
                     {"orientation_error", res.orientation_error},
                     {"attempts", res.attempts},
                     {"iterations", res.iterations}});
  } else {
    std::printf("%s after %d attempt(s), %d iterations: residual %.3g m, %.3g rad\n",
                res.solved ? "solved" : "NO SOLUTION (closest configuration below)", res.attempts,
                res.iterations, res.position_error, res.orientation_error);
    for (size_t i = 0; i < q.size(); ++i) std::printf("  %-24s %12.8f\n", names[i].c_str(), q[i]);
  }
  return res.solved == 1;
}

void add_common(CLI::App *cmd, RobotOptions &o, bool chain_required) {
  cmd->add_option("urdf", o.urdf, "URDF file")->required();
  auto *base = cmd->add_option("--base", o.base, "Base link of the chain (default: the root link)");
  auto *tip = cmd->add_option("--tip", o.tip, "Tip link of the chain");
  if (chain_required) {
    base->required();
    tip->required();
  }
  cmd->add_option("--tool", o.tool, "Tool frame in the tip frame: x,y,z,qw,qx,qy,qz");
  cmd->add_option("--package-dir", o.package_dirs,
                  "Folder searched for package:// paths (repeatable)");
  cmd->add_flag("--no-meshes", o.no_meshes,
                "Kinematics only: drop collision meshes that cannot be found");
  cmd->add_flag("--json", o.json, "Machine-readable output");
}

cli::Register reg([](CLI::App &app) {
  auto *robot =
      app.add_subcommand("robot", "URDF robots: information, forward and inverse kinematics");
  robot->require_subcommand(1);
  auto o = std::make_shared<RobotOptions>();

  auto *info_cmd = robot->add_subcommand("info", "Links, joints with limits, and a chain's joints");
  add_common(info_cmd, *o, false);
  info_cmd->callback([o] { info(*o); });

  auto *fk_cmd = robot->add_subcommand("fk", "Pose of the tool frame for joint values");
  add_common(fk_cmd, *o, true);
  fk_cmd->add_option("--joints", o->joints, "q1,q2,... (rad or m, one per chain joint)")
      ->required();
  fk_cmd->callback([o] { fk(*o); });

  auto *ik_cmd = robot->add_subcommand("ik", "Joint values that put the tool frame at a pose");
  add_common(ik_cmd, *o, true);
  ik_cmd->add_option("--pose", o->pose, "Target x,y,z,qw,qx,qy,qz (m, unit quaternion)")
      ->required();
  ik_cmd->add_option("--seed-joints", o->seed,
                     "Start configuration (default: middle of the limits)");
  ik_cmd->add_option("--tolerance", o->tolerance, "Position (m) and rotation (rad) tolerance")
      ->capture_default_str();
  ik_cmd->add_option("--attempts", o->attempts, "Seed plus random restarts")->capture_default_str();
  ik_cmd->add_option("--random-seed", o->random_seed, "Seed of the restarts")
      ->capture_default_str();
  ik_cmd->callback([o] {
    // No solution is not a library error; the exit code still tells scripts.
    if (!ik(*o)) cli::exit_code() = cli::kNotReached;
  });
});

}  // namespace
