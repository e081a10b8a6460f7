/* C API: version, status strings, last error, log callback, pose helpers. */
#include "check.h"

static int log_calls = 0;
static void count_logs(int32_t level, const char *message, void *user) {
  (void)level;
  (void)message;
  ++*(int *)user;
}

int main(void) {
  double q[4], rpy[3], pose[7], m[16], out[7];
  const double rpy_in[3] = {0.2, -0.3, 1.1};
  const double nan_rpy[3] = {0.0, NAN, 0.0};
  const double ident[7] = {0, 0, 0, 1, 0, 0, 0};
  const double shifted[7] = {1, 2, 3, 0, 1, 0, 0};
  const double zero_q[7] = {0, 0, 0, 0, 0, 0, 0};
  int i;

  CHECK(dp_version_number() == DP_VERSION_NUMBER);
  {
    /* The string the macros spell, whatever the version. */
    char want[32];
    snprintf(want, sizeof want, "%d.%d.%d", DP_VERSION_MAJOR, DP_VERSION_MINOR, DP_VERSION_PATCH);
    CHECK(strcmp(dp_version_string(), want) == 0);
  }
  CHECK(strstr(dp_status_string(DP_ERR_PARSE), "DP_ERR_PARSE") != NULL);
  CHECK(strcmp(dp_status_string(-9999), "unknown status") == 0);
  /* Every defined status has its own text. */
  for (i = 0; i >= DP_ERR_NO_SOLUTION; --i)
    CHECK(strcmp(dp_status_string(i), "unknown status") != 0);

  dp_clear_error();
  CHECK(strcmp(dp_last_error(), "") == 0);
  CHECK_STATUS(dp_rpy_to_quat(NULL, q), DP_ERR_NULL_POINTER);
  CHECK_MESSAGE("rpy is NULL");
  CHECK_STATUS(dp_rpy_to_quat(rpy_in, NULL), DP_ERR_NULL_POINTER);
  CHECK_STATUS(dp_rpy_to_quat(nan_rpy, q), DP_ERR_NOT_FINITE);
  CHECK_MESSAGE("element 1");
  CHECK_STATUS(dp_rpy_to_quat(rpy_in, q), DP_OK);
  CHECK_STATUS(dp_quat_to_rpy(q, rpy), DP_OK);
  for (i = 0; i < 3; ++i) CHECK_NEAR(rpy[i], rpy_in[i], 1e-12);
  /* A failure message stays until the next failure. */
  CHECK_MESSAGE("element 1");

  CHECK_STATUS(dp_quat_to_rpy(zero_q + 3, rpy), DP_ERR_BAD_QUATERNION);
  CHECK_STATUS(dp_pose_to_matrix(zero_q, m), DP_ERR_BAD_QUATERNION);
  CHECK_STATUS(dp_pose_to_matrix(shifted, m), DP_OK);
  /* 180 degrees about x: y -> -y, z -> -z. */
  CHECK_NEAR(m[0], 1, 1e-15);
  CHECK_NEAR(m[5], -1, 1e-15);
  CHECK_NEAR(m[10], -1, 1e-15);
  CHECK_NEAR(m[3], 1, 0);
  CHECK_NEAR(m[7], 2, 0);
  CHECK_NEAR(m[11], 3, 0);
  CHECK_STATUS(dp_matrix_to_pose(m, pose), DP_OK);
  for (i = 0; i < 7; ++i) CHECK_NEAR(pose[i], shifted[i], 1e-12);

  CHECK_STATUS(dp_pose_compose(shifted, ident, out), DP_OK);
  for (i = 0; i < 7; ++i) CHECK_NEAR(out[i], shifted[i], 1e-15);
  CHECK_STATUS(dp_pose_relative(shifted, shifted, out), DP_OK);
  for (i = 0; i < 7; ++i) CHECK_NEAR(out[i], ident[i], 1e-15);
  /* Aliasing the output with an input is allowed. */
  memcpy(out, shifted, sizeof out);
  CHECK_STATUS(dp_pose_inverse(out, out), DP_OK);
  CHECK_STATUS(dp_pose_compose(out, shifted, out), DP_OK);
  for (i = 0; i < 7; ++i) CHECK_NEAR(out[i], ident[i], 1e-15);
  CHECK_STATUS(dp_pose_compose(zero_q, ident, out), DP_ERR_BAD_QUATERNION);
  CHECK_MESSAGE("a:");

  CHECK_STATUS(dp_set_log_callback(count_logs, &log_calls, 99), DP_ERR_OUT_OF_RANGE);
  CHECK_STATUS(dp_set_log_callback(count_logs, &log_calls, DP_LOG_DEBUG), DP_OK);
  CHECK_STATUS(dp_set_log_callback(NULL, NULL, DP_LOG_WARNING), DP_OK);
  return dp_test_finish("capi_core");
}
