/* C API: robots from the project's URDF models, FK, IK (solved and unreachable),
 * timing of a joint path, trajectory buffers, planning along the L insertion path,
 * collision checks, and bad inputs. */
#include <float.h>
#include <stdint.h>
#include <stdlib.h>

#include "check.h"

#define UR5E DEMOPLAN_SOURCE_DIR "/examples/robots/ur5e_like.urdf"
#define NEXTAGE DEMOPLAN_SOURCE_DIR "/examples/robots/nextage_like.urdf"

static dp_robot *load(const char *path, const char *base, const char *tip) {
  dp_robot *r = NULL;
  dp_robot_def def;
  dp_robot_def_init(&def);
  def.base_link = base;
  def.tip_link = tip;
  CHECK_STATUS(dp_robot_load_urdf(path, &def, &r), DP_OK);
  return r;
}

static void test_load_and_info(void) {
  dp_robot *r = (dp_robot *)1;
  dp_robot_def def;
  dp_joint_info info;
  size_t i, revolute = 0;

  CHECK_STATUS(dp_robot_load_urdf(NULL, NULL, &r), DP_ERR_NULL_POINTER);
  CHECK(r == NULL);
  CHECK_STATUS(dp_robot_load_urdf("/nonexistent.urdf", NULL, &r), DP_ERR_IO);
  CHECK_STATUS(dp_robot_from_urdf_string("<robot name='x'><link name='a'>", NULL, NULL, &r),
               DP_ERR_PARSE);
  CHECK_MESSAGE("XML error");
  /* Not UTF-8: TinyXML read past the end of the text on the 0xF8 lead byte (fuzz_urdf). */
  CHECK_STATUS(
      dp_robot_from_urdf_string("<robot name='x'><link name='a\xf8\xf8'/></robot>", NULL, NULL, &r),
      DP_ERR_PARSE);
  CHECK_MESSAGE("byte 0xF8 is not UTF-8");
  CHECK_STATUS(dp_robot_load_urdf(
                   DEMOPLAN_SOURCE_DIR "/tests/data/hostile/urdf_name_with_byte_f8.urdf", NULL, &r),
               DP_ERR_PARSE);
  CHECK_MESSAGE("line 2: byte 0xF8 is not UTF-8");
  CHECK(r == NULL);
  dp_robot_def_init(&def);
  def.tip_link = "nope";
  CHECK_STATUS(dp_robot_load_urdf(NEXTAGE, &def, &r), DP_ERR_UNKNOWN_NAME);
  CHECK_MESSAGE("tip link 'nope'");
  def.struct_size = 3;
  CHECK_STATUS(dp_robot_load_urdf(NEXTAGE, &def, &r), DP_ERR_BAD_STRUCT_SIZE);

  /* Without a chain: information only. */
  CHECK_STATUS(dp_robot_load_urdf(NEXTAGE, NULL, &r), DP_OK);
  CHECK(strcmp(dp_robot_name(r), "nextage_like") == 0);
  CHECK(dp_robot_link_count(r) == 16);
  CHECK(dp_robot_joint_count(r) == 15);
  CHECK(dp_robot_dof(r) == 0);
  for (i = 0; i < dp_robot_joint_count(r); ++i) {
    CHECK_STATUS(dp_robot_joint_info(r, i, &info), DP_OK);
    revolute += info.type == DP_JOINT_REVOLUTE;
  }
  CHECK(revolute == 15);
  CHECK_STATUS(dp_robot_joint_info(r, 15, &info), DP_ERR_OUT_OF_RANGE);
  {
    double q[1] = {0}, pose[7];
    CHECK_STATUS(dp_robot_fk(r, q, 1, pose), DP_ERR_INVALID_STATE);
  }
  dp_robot_destroy(r);
  dp_robot_destroy(NULL);

  /* The Nextage arm with its waist: the base defaults to the root link. */
  r = load(NEXTAGE, NULL, "RARM_JOINT5_Link");
  CHECK(dp_robot_dof(r) == 7);
  CHECK_STATUS(dp_robot_joint_info(r, (size_t)dp_robot_chain_joint(r, 0), &info), DP_OK);
  CHECK(strcmp(info.name, "CHEST_JOINT0") == 0);
  CHECK_NEAR(info.upper, 2.84489, 1e-15);
  CHECK_NEAR(info.max_velocity, 0.5, 1e-15);
  CHECK(dp_robot_chain_joint(r, 7) == -1);
  dp_robot_destroy(r);
}

static void test_fk_ik(void) {
  dp_robot *r = load(UR5E, "base", "tool0");
  const double zero[6] = {0, 0, 0, 0, 0, 0};
  const double q0[6] = {0.4, -1.2, 1.5, -0.9, 1.1, 0.3};
  double pose[7], q[6], far[7] = {2, 0, 0.3, 1, 0, 0, 0}, bad_q[6];
  dp_ik_result res;
  dp_ik_def def;

  CHECK_STATUS(dp_robot_fk(r, zero, 6, pose), DP_OK);
  CHECK_NEAR(pose[0], -0.8172, 1e-12);
  CHECK_NEAR(pose[1], -0.2329, 1e-12);
  CHECK_NEAR(pose[2], 0.0628, 1e-12);
  CHECK_STATUS(dp_robot_fk(r, zero, 5, pose), DP_ERR_INVALID_ARGUMENT);
  CHECK_MESSAGE("q has 5 values");
  memcpy(bad_q, zero, sizeof bad_q);
  bad_q[2] = 4.0; /* the elbow stops at pi */
  CHECK_STATUS(dp_robot_fk(r, bad_q, 6, pose), DP_ERR_OUT_OF_RANGE);
  CHECK_MESSAGE("elbow_joint");
  bad_q[2] = NAN;
  CHECK_STATUS(dp_robot_fk(r, bad_q, 6, pose), DP_ERR_NOT_FINITE);

  CHECK_STATUS(dp_robot_fk(r, q0, 6, pose), DP_OK);
  CHECK_STATUS(dp_robot_ik(r, pose, zero, 6, NULL, q, &res), DP_OK);
  CHECK(res.solved == 1);
  CHECK(res.position_error <= 1e-5 && res.orientation_error <= 1e-5);
  {
    double check[7];
    CHECK_STATUS(dp_robot_fk(r, q, 6, check), DP_OK);
    CHECK_NEAR(check[0], pose[0], 1e-5);
    CHECK_NEAR(check[1], pose[1], 1e-5);
    CHECK_NEAR(check[2], pose[2], 1e-5);
  }
  /* Unreachable: not an error, a residual. */
  dp_ik_def_init(&def);
  def.max_attempts = 10;
  CHECK_STATUS(dp_robot_ik(r, far, zero, 6, &def, q, &res), DP_OK);
  CHECK(res.solved == 0);
  CHECK(res.attempts == 10);
  CHECK(res.position_error > 0.8);
  /* Bad inputs. */
  CHECK_STATUS(dp_robot_ik(r, pose, zero, 6, NULL, q, NULL), DP_ERR_NULL_POINTER);
  CHECK_STATUS(dp_robot_ik(r, pose, zero, 7, NULL, q, &res), DP_ERR_INVALID_ARGUMENT);
  far[3] = 2;
  CHECK_STATUS(dp_robot_ik(r, far, zero, 6, NULL, q, &res), DP_ERR_BAD_QUATERNION);
  def.position_tolerance = 0;
  CHECK_STATUS(dp_robot_ik(r, pose, zero, 6, &def, q, &res), DP_ERR_OUT_OF_RANGE);
  dp_robot_destroy(r);
}

static void test_timing(void) {
  dp_robot *r = load(UR5E, "base", "tool0");
  const double path[18] = {0,    -1,  1,   -1,  1,    0,   0.5,  -1.2, 1.3,
                           -0.8, 1.1, 0.2, 1.0, -0.9, 1.0, -1.0, 0.9,  0.4};
  const double acc[6] = {2, 2, 2, 4, 4, 4};
  dp_timing_def def;
  dp_trajectory *t = (dp_trajectory *)1;
  double *times, *pos, *vel, *accel;
  size_t n = 0, i, j, small = 0;

  dp_timing_def_init(&def);
  CHECK_STATUS(dp_robot_time_parameterize(r, path, 3, &def, &t), DP_ERR_NULL_POINTER);
  CHECK_MESSAGE("max_acceleration");
  CHECK(t == NULL);
  def.max_acceleration = acc;
  CHECK_STATUS(dp_robot_time_parameterize(r, path, 1, &def, &t), DP_ERR_TOO_FEW_POSES);
  def.rate_hz = 0;
  CHECK_STATUS(dp_robot_time_parameterize(r, path, 3, &def, &t), DP_ERR_OUT_OF_RANGE);
  def.rate_hz = 50;
  CHECK_STATUS(dp_robot_time_parameterize(r, path, 3, &def, &t), DP_OK);
  n = dp_trajectory_count(t);
  CHECK(n > 10);
  CHECK(dp_trajectory_dof(t) == 6);
  CHECK(strcmp(dp_trajectory_joint_name(t, 2), "elbow_joint") == 0);
  CHECK(dp_trajectory_joint_name(t, 6) == NULL);
  CHECK_STATUS(dp_trajectory_times(t, NULL, 0, &n), DP_OK);
  CHECK_STATUS(dp_trajectory_positions(t, (double *)&small, 1, &n), DP_ERR_BUFFER_TOO_SMALL);
  times = malloc(n * sizeof *times);
  pos = malloc(6 * n * sizeof *pos);
  vel = malloc(6 * n * sizeof *vel);
  accel = malloc(6 * n * sizeof *accel);
  CHECK_STATUS(dp_trajectory_times(t, times, n, &n), DP_OK);
  CHECK_STATUS(dp_trajectory_positions(t, pos, n, &n), DP_OK);
  CHECK_STATUS(dp_trajectory_velocities(t, vel, n, &n), DP_OK);
  CHECK_STATUS(dp_trajectory_accelerations(t, accel, n, &n), DP_OK);
  CHECK_NEAR(times[n - 1], dp_trajectory_duration(t), 1e-12);
  CHECK_NEAR(times[1], 0.02, 1e-12);
  for (j = 0; j < 6; ++j) {
    CHECK_NEAR(pos[j], path[j], 1e-12);
    CHECK_NEAR(pos[6 * (n - 1) + j], path[12 + j], 1e-9);
  }
  for (i = 0; i < n; ++i)
    for (j = 0; j < 6; ++j) {
      CHECK(fabs(vel[6 * i + j]) <= 3.141592653589793 * (1 + 1e-9)); /* URDF: 180 deg/s */
      CHECK(fabs(accel[6 * i + j]) <= acc[j] * (1 + 1e-9));
    }
  free(times);
  free(pos);
  free(vel);
  free(accel);
  dp_trajectory_destroy(t);
  dp_trajectory_destroy(NULL);
  {
    double outside[12] = {0, 0, 0, 0, 0, 0, 0, 0, 4, 0, 0, 0};
    CHECK_STATUS(dp_robot_time_parameterize(r, outside, 2, &def, &t), DP_ERR_OUT_OF_RANGE);
    CHECK_MESSAGE("waypoints[1][2] (elbow_joint)");
  }
  dp_robot_destroy(r);
}

static int stop_now(void *user) {
  ++*(int *)user;
  return 1;
}

/* The Nextage-like robot carrying L through the L insertion scene (placement, grasp
 * and rest pose of examples/robots/README.md); every sample is checked again through
 * dp_robot_check. Then the outcomes and bad inputs. */
static void test_plan_robot(void) {
  const char *rest_names[2] = {"LARM_JOINT1", "LARM_JOINT2"};
  const double rest_values[2] = {-0.01, -1.57};
  const double base[7] = {-0.45, 0.2, 0, 1, 0, 0, 0}, grasp[7] = {-0.046, 0, 0.15, 1, 0, 0, 0};
  dp_robot_def rdef;
  dp_robot *r = NULL;
  dp_scene *scene = NULL;
  dp_demo *demo = NULL;
  dp_trajectory *t = (dp_trajectory *)1;
  dp_robot_plan_def def;
  dp_robot_plan_report rep;
  dp_robot_contact contact;
  double *poses, *q;
  size_t n = 0, count = 0, i, checked = 0, disabled = 0;
  int32_t pairs[2 * 200], reasons[200];
  int stops = 0;

  dp_robot_def_init(&rdef);
  CHECK(rdef.self_collision_samples == 1000 && rdef.srdf_path == NULL);
  rdef.base_link = "WAIST";
  rdef.tip_link = "RARM_JOINT5_Link";
  rdef.rest_joint_names = rest_names;
  rdef.rest_joint_values = rest_values;
  rdef.rest_joint_count = 2;
  CHECK_STATUS(dp_robot_load_urdf(NEXTAGE, &rdef, &r), DP_OK);
  CHECK_STATUS(dp_scene_load(DEMOPLAN_SOURCE_DIR "/examples/scenes/l_insertion/scene.json", &scene),
               DP_OK);
  CHECK_STATUS(
      dp_demo_load_csv(DEMOPLAN_SOURCE_DIR "/examples/scenes/l_insertion/true_path.csv", &demo),
      DP_OK);
  CHECK_STATUS(dp_demo_poses(demo, NULL, 0, &n), DP_OK);
  poses = malloc(7 * n * sizeof *poses);
  CHECK_STATUS(dp_demo_poses(demo, poses, n, &n), DP_OK);

  /* Self-collision pairs: computed, each pair either checked or disabled. */
  CHECK_STATUS(dp_robot_collision_pairs(r, 0, NULL, NULL, 0, &checked), DP_OK);
  CHECK_STATUS(dp_robot_collision_pairs(r, 1, pairs, reasons, 200, &disabled), DP_OK);
  CHECK(checked > 0 && disabled > 0 && checked + disabled == 120);
  CHECK(reasons[0] >= DP_PAIR_ADJACENT && reasons[0] <= DP_PAIR_ALWAYS);
  CHECK_STATUS(dp_robot_collision_pairs(r, 2, NULL, NULL, 0, &count), DP_ERR_OUT_OF_RANGE);

  dp_robot_plan_def_init(&def);
  CHECK(def.rate_hz == 100 && def.self_collision == 1 && def.check_held_object == 1);
  memcpy(def.world_T_base, base, sizeof base);
  memcpy(def.object_T_tool, grasp, sizeof grasp);
  CHECK_STATUS(dp_plan_robot(r, scene, poses, n, &def, &t), DP_OK);
  CHECK_STATUS(dp_trajectory_plan_report(t, &rep), DP_OK);
  CHECK(rep.outcome == DP_ROBOT_PLAN_SOLVED);
  CHECK(rep.samples >= n && rep.followed > 0);
  CHECK(strstr(dp_trajectory_message(t), "followed") != NULL);
  CHECK(dp_trajectory_dof(t) == 7);
  count = dp_trajectory_count(t);
  CHECK(count > 100);
  q = malloc(7 * count * sizeof *q);
  CHECK_STATUS(dp_trajectory_positions(t, q, count, &count), DP_OK);
  for (i = 0; i < count; ++i) {
    CHECK_STATUS(dp_robot_check(r, scene, base, q + 7 * i, 7, &contact), DP_OK);
    CHECK(contact.colliding == 0);
  }
  /* The last configuration puts L at the goal. */
  {
    double tool[7], goal[7], object_in_base[7], world_T_object[7], tool_T_object[7];
    CHECK_STATUS(dp_robot_fk(r, q + 7 * (count - 1), 7, tool), DP_OK);
    CHECK_STATUS(dp_pose_inverse(grasp, tool_T_object), DP_OK);
    CHECK_STATUS(dp_pose_compose(tool, tool_T_object, object_in_base), DP_OK);
    CHECK_STATUS(dp_pose_compose(base, object_in_base, world_T_object), DP_OK);
    CHECK_STATUS(dp_scene_goal(scene, goal), DP_OK);
    CHECK_NEAR(world_T_object[0], goal[0], 1e-5);
    CHECK_NEAR(world_T_object[2], goal[2], 1e-5);
  }
  free(q);
  dp_trajectory_destroy(t);

  /* The scene's block where the hand is: dp_robot_check names the obstacle. */
  {
    const double here[7] = {0, 0, 0, -1.0, 0, -0.5, 0};
    double hand[7];
    CHECK_STATUS(dp_robot_fk(r, here, 7, hand), DP_OK);
    {
      const double moved[7] = {-hand[0], -hand[1], -hand[2], 1, 0, 0, 0};
      CHECK_STATUS(dp_robot_check(r, scene, moved, here, 7, &contact), DP_OK);
      CHECK(contact.colliding == 1);
    }
  }

  /* Huge time limits mean "no limit": they neither time out at once nor overflow. */
  {
    const double huge[3] = {1e10, DBL_MAX, INFINITY};
    for (i = 0; i < 3; ++i) {
      def.time_limit_s = huge[i];
      CHECK_STATUS(dp_plan_robot(r, scene, poses, n, &def, &t), DP_OK);
      CHECK_STATUS(dp_trajectory_plan_report(t, &rep), DP_OK);
      CHECK(rep.outcome == DP_ROBOT_PLAN_SOLVED);
      dp_trajectory_destroy(t);
    }
    def.time_limit_s = NAN;
    CHECK_STATUS(dp_plan_robot(r, scene, poses, n, &def, &t), DP_ERR_NOT_FINITE);
    CHECK_MESSAGE("time_limit_s");
    def.time_limit_s = 0;
    CHECK_STATUS(dp_plan_robot(r, scene, poses, n, &def, &t), DP_ERR_OUT_OF_RANGE);
    CHECK_MESSAGE("time_limit_s");
    def.time_limit_s = 10;
  }

  /* Outcomes: cancelled, out of reach. */
  def.should_stop = stop_now;
  def.user = &stops;
  CHECK_STATUS(dp_plan_robot(r, scene, poses, n, &def, &t), DP_OK);
  CHECK_STATUS(dp_trajectory_plan_report(t, &rep), DP_OK);
  CHECK(rep.outcome == DP_ROBOT_PLAN_CANCELLED);
  CHECK(stops > 0);
  CHECK(dp_trajectory_count(t) == 0);
  dp_trajectory_destroy(t);
  def.should_stop = NULL;
  def.world_T_base[0] = -3;
  CHECK_STATUS(dp_plan_robot(r, scene, poses, n, &def, &t), DP_OK);
  CHECK_STATUS(dp_trajectory_plan_report(t, &rep), DP_OK);
  CHECK(rep.outcome == DP_ROBOT_PLAN_NO_IK);
  dp_trajectory_destroy(t);
  def.world_T_base[0] = -0.45;

  /* Bad inputs. */
  CHECK_STATUS(dp_plan_robot(r, NULL, poses, n, &def, &t), DP_ERR_NULL_POINTER);
  CHECK(t == NULL);
  CHECK_STATUS(dp_plan_robot(r, scene, poses, 0, &def, &t), DP_ERR_TOO_FEW_POSES);
  poses[7 * 3 + 3] = 2;
  CHECK_STATUS(dp_plan_robot(r, scene, poses, n, &def, &t), DP_ERR_BAD_QUATERNION);
  CHECK_MESSAGE("object_poses7[3]");
  poses[7 * 3 + 3] = 1;
  def.max_joint_step = 0;
  CHECK_STATUS(dp_plan_robot(r, scene, poses, n, &def, &t), DP_ERR_OUT_OF_RANGE);
  def.max_joint_step = 0.2;
  def.default_max_acceleration = -1;
  CHECK_STATUS(dp_plan_robot(r, scene, poses, n, &def, &t), DP_ERR_OUT_OF_RANGE);
  def.default_max_acceleration = 1;
  def.struct_size = 5;
  CHECK_STATUS(dp_plan_robot(r, scene, poses, n, &def, &t), DP_ERR_BAD_STRUCT_SIZE);
  CHECK_STATUS(dp_robot_check(r, scene, base, poses, 3, &contact), DP_ERR_INVALID_ARGUMENT);
  dp_robot_destroy(r);

  rest_names[1] = "NO_SUCH_JOINT";
  CHECK_STATUS(dp_robot_load_urdf(NEXTAGE, &rdef, &r), DP_ERR_UNKNOWN_NAME);
  CHECK_MESSAGE("NO_SUCH_JOINT");
  rest_names[1] = "LARM_JOINT2";
  rdef.srdf_path = "/nonexistent.srdf";
  CHECK_STATUS(dp_robot_load_urdf(NEXTAGE, &rdef, &r), DP_ERR_IO);
  CHECK(r == NULL);
  free(poses);
  dp_demo_destroy(demo);
  dp_scene_destroy(scene);
}

/* The outcome names the reports use, from the library (one table, in the core). */
static void test_outcome_names(void) {
  static const char *const names[] = {"solved",  "no_ik",     "planning_failed",
                                      "timeout", "cancelled", "in_collision"};
  static const int32_t codes[] = {DP_ROBOT_PLAN_SOLVED,          DP_ROBOT_PLAN_NO_IK,
                                  DP_ROBOT_PLAN_PLANNING_FAILED, DP_ROBOT_PLAN_TIMEOUT,
                                  DP_ROBOT_PLAN_CANCELLED,       DP_ROBOT_PLAN_IN_COLLISION};
  for (size_t i = 0; i < sizeof codes / sizeof codes[0]; ++i) {
    const char *name = dp_robot_plan_outcome_name(codes[i]);
    CHECK(name != NULL && strcmp(name, names[i]) == 0);
  }
  CHECK(dp_robot_plan_outcome_name(-1) == NULL);
  CHECK(dp_robot_plan_outcome_name(6) == NULL);
}

int main(void) {
  test_outcome_names();
  test_load_and_info();
  test_fk_ik();
  test_timing();
  test_plan_robot();
  return dp_test_finish("capi_robot");
}
