/* C API: robots from the project's URDF models, FK, IK (solved and unreachable),
 * timing of a joint path, trajectory buffers, and bad inputs. */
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
  CHECK_STATUS(dp_robot_from_urdf_string("<robot name='x'><link name='a'>", NULL, NULL, &r), DP_ERR_PARSE);
  CHECK_MESSAGE("XML error");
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
  const double path[18] = {0, -1, 1, -1, 1, 0, 0.5, -1.2, 1.3, -0.8, 1.1, 0.2, 1.0, -0.9, 1.0, -1.0, 0.9, 0.4};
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

int main(void) {
  test_load_and_info();
  test_fk_ik();
  test_timing();
  return dp_test_finish("capi_robot");
}
