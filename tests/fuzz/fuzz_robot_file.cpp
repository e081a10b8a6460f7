// A file that dp_robot_load_urdf reads beside the URDF: the SRDF (FUZZ_SRDF) or
// MoveIt's joint_limits.yaml (FUZZ_JOINT_LIMITS), with the shipped UR5e-like URDF.
#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerInitialize(int *, char ***) {
  fuzz::copy_project_file("examples/robots/ur5e_like.urdf", "robot.urdf");
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  dp_robot_def def;
  dp_robot_def_init(&def);
  def.base_link = "base";
  def.tip_link = "tool0";
  def.require_meshes = 0;  // the URDF's meshes are not copied: kinematics only
#if defined(FUZZ_SRDF)
  const std::string file = fuzz::write_file("robot.srdf", data, size);
  def.srdf_path = file.c_str();
#elif defined(FUZZ_JOINT_LIMITS)
  const std::string file = fuzz::write_file("joint_limits.yaml", data, size);
  def.joint_limits_path = file.c_str();
#else
#error "define FUZZ_SRDF or FUZZ_JOINT_LIMITS"
#endif
  dp_robot *robot = nullptr;
  const std::string urdf = fuzz::dir() + "/robot.urdf";
  const dp_status s = dp_robot_load_urdf(urdf.c_str(), &def, &robot);
  fuzz::require_expected(s, "dp_robot_load_urdf");
  fuzz::require((s == DP_OK) == (robot != nullptr), "handle and status disagree");
  if (robot) {
    double v[6], a[6];
    fuzz::require_expected(dp_robot_chain_limits(robot, v, a, 6), "dp_robot_chain_limits");
    dp_robot_destroy(robot);
  }
  return 0;
}
