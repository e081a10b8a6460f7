/* C API: demonstrations (arrays and CSV) and key-pose ranking, with every bad input. */
#include <stddef.h>
#include <stdlib.h>

#include "check.h"

#define N 60

/* A pitch step: the part tilts by 0.8 rad around t = 1 s while moving along x. */
static void make_poses(double *poses, double *times) {
  int i;
  for (i = 0; i < N; ++i) {
    double t = i / 30.0;
    double pitch = 0.8 / (1.0 + exp(-(t - 1.0) * 12.0));
    double *p = poses + 7 * i;
    times[i] = t;
    p[0] = 0.1 * t;
    p[1] = 0.0;
    p[2] = 0.05;
    p[3] = cos(pitch / 2);
    p[4] = 0.0;
    p[5] = sin(pitch / 2);
    p[6] = 0.0;
  }
}

/* Per-pose confidence: validated, copied out, and used by the ranking (a confidence
 * threshold leaves poses out; callers built before the two rank fields were appended
 * get the defaults). The two poorest poses sit on the step, where the ranking would
 * otherwise put its best key poses. */
static void check_confidence(const double *poses, const double *times) {
  double conf[N], out[N];
  dp_demo *demo = NULL, *plain = NULL;
  dp_ranking *ranking = NULL;
  dp_rank_def def;
  dp_keypose keys[N];
  size_t count = 0, k;
  int i;
  for (i = 0; i < N; ++i) conf[i] = 0.9;
  conf[30] = conf[29] = 0.2;

  CHECK_STATUS(dp_demo_from_poses_ex(poses, times, conf, N, &demo), DP_OK);
  CHECK(dp_demo_has_confidence(demo) == 1);
  CHECK(dp_demo_has_confidence(NULL) == 0);
  CHECK_STATUS(dp_demo_confidences(demo, out, N, &count), DP_OK);
  CHECK(count == N && out[30] == 0.2 && out[0] == 0.9);
  CHECK_STATUS(dp_demo_confidences(demo, out, N - 1, &count), DP_ERR_BUFFER_TOO_SMALL);
  CHECK_STATUS(dp_demo_confidences(NULL, out, N, &count), DP_ERR_NULL_POINTER);
  CHECK_STATUS(dp_demo_from_poses_ex(poses, times, NULL, N, &plain), DP_OK);
  CHECK(dp_demo_has_confidence(plain) == 0);
  CHECK_STATUS(dp_demo_confidences(plain, out, N, &count), DP_OK);
  CHECK(out[30] == 1.0);
  dp_demo_destroy(plain);
  plain = NULL;

  dp_rank_def_init(&def);
  CHECK(def.min_confidence == 0.0 && def.weight_by_confidence == 1);
  def.coordinate = DP_COORD_PITCH;
  def.min_confidence = 0.5;
  CHECK_STATUS(dp_demo_rank(demo, &def, &ranking), DP_OK);
  CHECK(dp_ranking_count(ranking) == N - 2);
  CHECK_STATUS(dp_ranking_keyposes(ranking, keys, N, &count), DP_OK);
  CHECK(count == N - 2);
  for (k = 0; k < count; ++k) CHECK(keys[k].index != 29 && keys[k].index != 30);
  dp_ranking_destroy(ranking);
  ranking = NULL;
  /* The struct as it was before min_confidence was appended: defaults, nothing left out. */
  def.struct_size = (uint32_t)offsetof(dp_rank_def, min_confidence);
  CHECK_STATUS(dp_demo_rank(demo, &def, &ranking), DP_OK);
  CHECK(dp_ranking_count(ranking) == N);
  dp_ranking_destroy(ranking);
  ranking = NULL;
  def.struct_size = sizeof def;
  def.min_confidence = 1.5;
  CHECK_STATUS(dp_demo_rank(demo, &def, &ranking), DP_ERR_OUT_OF_RANGE);
  CHECK_MESSAGE("min_confidence");
  CHECK(ranking == NULL);

  conf[7] = 1.01;
  CHECK_STATUS(dp_demo_from_poses_ex(poses, times, conf, N, &plain), DP_ERR_OUT_OF_RANGE);
  CHECK_MESSAGE("confidence[7]");
  CHECK(plain == NULL);
  conf[7] = NAN;
  CHECK_STATUS(dp_demo_from_poses_ex(poses, times, conf, N, &plain), DP_ERR_NOT_FINITE);
  CHECK_STATUS(dp_demo_from_poses_ex(NULL, times, conf, N, &plain), DP_ERR_NULL_POINTER);
  dp_demo_destroy(demo);
}

static void write_file(const char *path, const char *text) {
  FILE *f = fopen(path, "w");
  if (!f) {
    perror(path);
    exit(2);
  }
  fputs(text, f);
  fclose(f);
}

int main(void) {
  static double poses[N * 7], times[N], buf[N * 7];
  dp_demo *demo = NULL, *other = (dp_demo *)1;
  dp_ranking *ranking = NULL;
  dp_rank_def def;
  dp_keypose keys[N];
  size_t count = 0;
  double t = 0, pose[7], ct[5], cv[5], cd[5];
  int32_t coord = -1;
  size_t i;

  make_poses(poses, times);

  /* Bad arguments: the output handle is NULLed, and each status names the problem. */
  CHECK_STATUS(dp_demo_from_poses(NULL, times, N, &other), DP_ERR_NULL_POINTER);
  CHECK(other == NULL);
  CHECK_STATUS(dp_demo_from_poses(poses, times, N, NULL), DP_ERR_NULL_POINTER);
  CHECK_STATUS(dp_demo_from_poses(poses, times, 0, &demo), DP_ERR_TOO_FEW_POSES);
  CHECK_STATUS(dp_demo_from_poses(poses, times, 1, &demo), DP_ERR_TOO_FEW_POSES);
  poses[7 * 5 + 1] = NAN;
  CHECK_STATUS(dp_demo_from_poses(poses, times, N, &demo), DP_ERR_NOT_FINITE);
  CHECK_MESSAGE("poses7[5]");
  poses[7 * 5 + 1] = 0.0;
  poses[7 * 9 + 3] = 2.0;
  CHECK_STATUS(dp_demo_from_poses(poses, times, N, &demo), DP_ERR_BAD_QUATERNION);
  CHECK_MESSAGE("poses7[9]");
  make_poses(poses, times);
  times[20] = times[19];
  CHECK_STATUS(dp_demo_from_poses(poses, times, N, &demo), DP_ERR_BAD_TIMESTAMPS);
  CHECK_MESSAGE("times[20]");
  times[20] = times[18];
  CHECK_STATUS(dp_demo_from_poses(poses, times, N, &demo), DP_ERR_BAD_TIMESTAMPS);
  times[20] = INFINITY;
  CHECK_STATUS(dp_demo_from_poses(poses, times, N, &demo), DP_ERR_NOT_FINITE);
  CHECK(demo == NULL);
  make_poses(poses, times);

  /* Without times: 1/30 s spacing. */
  CHECK_STATUS(dp_demo_from_poses(poses, NULL, N, &demo), DP_OK);
  CHECK(dp_demo_has_times(demo) == 0);
  CHECK_STATUS(dp_demo_pose(demo, 30, pose, &t), DP_OK);
  CHECK_NEAR(t, 1.0, 1e-15);
  dp_demo_destroy(demo);
  demo = NULL;

  CHECK_STATUS(dp_demo_from_poses(poses, times, N, &demo), DP_OK);
  CHECK(dp_demo_count(demo) == N);
  CHECK(dp_demo_count(NULL) == 0);
  CHECK(dp_demo_has_times(demo) == 1);
  CHECK_STATUS(dp_demo_poses(demo, NULL, 0, &count), DP_OK);
  CHECK(count == N);
  CHECK_STATUS(dp_demo_poses(demo, buf, N - 1, &count), DP_ERR_BUFFER_TOO_SMALL);
  CHECK(count == N);
  CHECK_STATUS(dp_demo_poses(demo, buf, N, NULL), DP_ERR_NULL_POINTER);
  CHECK_STATUS(dp_demo_poses(demo, buf, N, &count), DP_OK);
  for (i = 0; i < N * 7; ++i) CHECK_NEAR(buf[i], poses[i], 1e-15);
  CHECK_STATUS(dp_demo_times(demo, buf, N, &count), DP_OK);
  CHECK_NEAR(buf[N - 1], times[N - 1], 0);
  CHECK_STATUS(dp_demo_pose(demo, N, pose, &t), DP_ERR_OUT_OF_RANGE);
  CHECK_STATUS(dp_demo_pose(demo, 0, NULL, &t), DP_ERR_NULL_POINTER);

  /* Ranking: pitch is the coordinate that changes most sharply; the steepest pose is the
   * one nearest t = 1 s (index 30). */
  dp_rank_def_init(&def);
  CHECK(def.struct_size == sizeof def);
  CHECK(def.coordinate == DP_COORD_AUTO && def.fit == DP_FIT_POLYNOMIAL && def.derivative == 1);
  CHECK(def.degree == 7 && def.smoothing == 1e-2);
  def.fit = DP_FIT_SPLINE;
  def.smoothing = 1e-6;
  CHECK_STATUS(dp_demo_rank(demo, &def, &ranking), DP_OK);
  CHECK(dp_ranking_coordinate(ranking) == DP_COORD_PITCH);
  CHECK(dp_ranking_derivative_order(ranking) == 1 && dp_ranking_derivative_order(NULL) == 0);
  CHECK(dp_ranking_count(ranking) == N);
  CHECK_STATUS(dp_ranking_keyposes(ranking, keys, 3, &count), DP_ERR_BUFFER_TOO_SMALL);
  CHECK(count == N);
  CHECK_STATUS(dp_ranking_keyposes(ranking, keys, N, &count), DP_OK);
  CHECK(keys[0].index == 30);
  CHECK_NEAR(keys[0].t, 1.0, 1e-12);
  CHECK_NEAR(keys[0].derivative, 0.8 * 12 / 4, 0.05); /* logistic slope at its centre */
  CHECK_NEAR(keys[0].value, 0.4, 1e-9);
  for (i = 0; i < 7; ++i) CHECK_NEAR(keys[0].pose[i], poses[7 * 30 + i], 1e-15);
  for (i = 1; i < N; ++i) CHECK(fabs(keys[i - 1].derivative) >= fabs(keys[i].derivative));
  CHECK_STATUS(dp_ranking_curve(ranking, 5, ct, cv, cd), DP_OK);
  CHECK_NEAR(ct[0], 0, 0);
  CHECK_NEAR(ct[4], times[N - 1], 0);
  CHECK_NEAR(cv[0], 0.8 / (1 + exp(12.0)), 1e-3);
  CHECK_STATUS(dp_ranking_curve(ranking, 1, ct, cv, cd), DP_ERR_OUT_OF_RANGE);
  CHECK_STATUS(dp_ranking_curve(NULL, 5, ct, cv, cd), DP_ERR_NULL_POINTER);
  dp_ranking_destroy(ranking);
  ranking = NULL;

  /* Bad definitions. */
  dp_rank_def_init(&def);
  def.coordinate = 42;
  CHECK_STATUS(dp_demo_rank(demo, &def, &ranking), DP_ERR_UNKNOWN_NAME);
  CHECK(ranking == NULL);
  dp_rank_def_init(&def);
  def.fit = 9;
  CHECK_STATUS(dp_demo_rank(demo, &def, &ranking), DP_ERR_UNKNOWN_NAME);
  dp_rank_def_init(&def);
  def.degree = 31;
  CHECK_STATUS(dp_demo_rank(demo, &def, &ranking), DP_ERR_OUT_OF_RANGE);
  CHECK_MESSAGE("degree");
  {
    /* A polynomial needs more poses than its degree. */
    dp_demo *small = NULL;
    CHECK_STATUS(dp_demo_from_poses(poses, times, 5, &small), DP_OK);
    def.degree = 5;
    CHECK_STATUS(dp_demo_rank(small, &def, &ranking), DP_ERR_TOO_FEW_POSES);
    CHECK_MESSAGE("degree");
    def.degree = 4;
    CHECK_STATUS(dp_demo_rank(small, &def, &ranking), DP_OK);
    dp_ranking_destroy(ranking);
    ranking = NULL;
    dp_demo_destroy(small);
  }
  dp_rank_def_init(&def);
  def.degree = 0;
  CHECK_STATUS(dp_demo_rank(demo, &def, &ranking), DP_ERR_OUT_OF_RANGE);
  dp_rank_def_init(&def);
  def.derivative = 3;
  CHECK_STATUS(dp_demo_rank(demo, &def, &ranking), DP_ERR_OUT_OF_RANGE);
  CHECK_MESSAGE("derivative");
  dp_rank_def_init(&def);
  def.fit = DP_FIT_SPLINE;
  def.smoothing = -1;
  CHECK_STATUS(dp_demo_rank(demo, &def, &ranking), DP_ERR_OUT_OF_RANGE);
  def.smoothing = NAN;
  CHECK(dp_demo_rank(demo, &def, &ranking) < 0);
  dp_rank_def_init(&def);
  def.struct_size = 3;
  CHECK_STATUS(dp_demo_rank(demo, &def, &ranking), DP_ERR_BAD_STRUCT_SIZE);
  CHECK_STATUS(dp_demo_rank(NULL, NULL, &ranking), DP_ERR_NULL_POINTER);
  CHECK_STATUS(dp_demo_rank(demo, NULL, NULL), DP_ERR_NULL_POINTER);
  /* NULL def = defaults. */
  CHECK_STATUS(dp_demo_rank(demo, NULL, &ranking), DP_OK);
  CHECK(dp_ranking_coordinate(ranking) == DP_COORD_PITCH);
  dp_ranking_destroy(ranking);
  dp_ranking_destroy(NULL);

  CHECK_STATUS(dp_coordinate_from_name("pitch", &coord), DP_OK);
  CHECK(coord == DP_COORD_PITCH);
  CHECK_STATUS(dp_coordinate_from_name("pich", &coord), DP_ERR_UNKNOWN_NAME);
  CHECK_MESSAGE("pich");
  CHECK(strcmp(dp_coordinate_name(DP_COORD_ANGLE), "angle") == 0);
  CHECK(dp_coordinate_name(99) == NULL);
  dp_demo_destroy(demo);
  dp_demo_destroy(NULL);

  /* CSV files. */
  demo = (dp_demo *)1;
  CHECK_STATUS(dp_demo_load_csv("no_such_file.csv", &demo), DP_ERR_IO);
  CHECK(demo == NULL);
  CHECK_MESSAGE("no_such_file.csv");
  CHECK_STATUS(dp_demo_load_csv(NULL, &demo), DP_ERR_NULL_POINTER);
  write_file("empty.csv", "");
  CHECK_STATUS(dp_demo_load_csv("empty.csv", &demo), DP_ERR_PARSE);
  write_file("ragged.csv", "t,x,y,z,roll,pitch,yaw\n0,0,0,0,0,0,0\n0.1,0,0,0,0,0\n");
  CHECK_STATUS(dp_demo_load_csv("ragged.csv", &demo), DP_ERR_PARSE);
  CHECK_MESSAGE("line 3");
  write_file("noheader.csv", "0,0,0,0,0,0,0\n0.1,0,0,0,0,0,0\n");
  CHECK_STATUS(dp_demo_load_csv("noheader.csv", &demo), DP_ERR_PARSE);
  write_file("unknown.csv", "a,b,c\n1,2,3\n4,5,6\n");
  CHECK_STATUS(dp_demo_load_csv("unknown.csv", &demo), DP_ERR_UNKNOWN_NAME);
  write_file("good.csv",
             "t,x_mm,y_mm,z_mm,roll_deg,pitch_deg,yaw_deg\n0,0,0,0,0,0,0\n0.1,10,0,0,0,90,0\n");
  CHECK_STATUS(dp_demo_load_csv("good.csv", &demo), DP_OK);
  CHECK_STATUS(dp_demo_pose(demo, 1, pose, &t), DP_OK);
  CHECK_NEAR(pose[0], 0.01, 1e-15);
  CHECK_NEAR(pose[3], sqrt(0.5), 1e-12);
  CHECK_NEAR(pose[5], sqrt(0.5), 1e-12);
  CHECK_NEAR(t, 0.1, 0);
  dp_demo_destroy(demo);
  check_confidence(poses, times);
  return dp_test_finish("capi_demo");
}
