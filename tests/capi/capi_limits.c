/* C API, issue 16: odd but legal input as an integrator passes it never reaches
 * DP_ERR_INTERNAL, never blocks and never runs past its limit. Special files (a FIFO
 * without a writer, /dev/zero, a directory) are DP_ERR_IO for every loader; numbers
 * beyond a double are DP_ERR_PARSE naming the field; pose CSV defects (a byte-order
 * mark, a NUL in a cell, a denormal, an 8 MB cell); n = SIZE_MAX; IK, ranking and object
 * planning on 10^6 poses under a time limit and should_stop.
 * No timing is asserted here (bench_limits measures the overshoot): a loader that
 * blocked on a FIFO or read /dev/zero to its end would hang this test until ctest's
 * timeout; a time limit of 1 ns has run out at the first poll; a should_stop that says
 * stop at its third call, on work that takes far longer than three polls, shows that
 * the work polls it and stops at once (no fourth call). */
#define _POSIX_C_SOURCE 200809L
#include <stdint.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include "check.h"

#define UR5E DEMOPLAN_SOURCE_DIR "/examples/robots/ur5e_like.urdf"

static void write_bytes(const char *path, const char *data, size_t n) {
  FILE *f = fopen(path, "wb");
  CHECK(f != NULL);
  if (!f) return;
  CHECK(fwrite(data, 1, n, f) == n);
  fclose(f);
}

static void check_short_message(void) { CHECK(strlen(dp_last_error()) < 600); }

static void test_sizes(void) {
  double poses[14] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 1, 0, 0, 0};
  dp_demo *d = (dp_demo *)1;
  CHECK_STATUS(dp_demo_from_poses(poses, NULL, SIZE_MAX, &d), DP_ERR_OUT_OF_RANGE);
  CHECK(d == NULL);
  CHECK_MESSAGE("n = ");
  CHECK_STATUS(dp_demo_from_poses(poses, NULL, SIZE_MAX / 7 + 1, &d), DP_ERR_OUT_OF_RANGE);
  CHECK_STATUS(dp_demo_from_poses(poses, NULL, 2, &d), DP_OK);
  dp_demo_destroy(d);
}

static void test_special_files(void) {
  const char *fifo = "limits_fifo.csv";
  dp_demo *demo = NULL;
  dp_scene *scene = NULL;
  dp_path *path = NULL;
  dp_robot *robot = NULL;
  dp_mesh *mesh = NULL;
  unlink(fifo);
  CHECK(mkfifo(fifo, 0600) == 0);
  CHECK_STATUS(dp_demo_load_csv(fifo, &demo), DP_ERR_IO);
  CHECK_MESSAGE("limits_fifo.csv");
  CHECK_MESSAGE("FIFO");
  CHECK_STATUS(dp_scene_load(fifo, &scene), DP_ERR_IO);
  CHECK_MESSAGE("limits_fifo.csv");
  CHECK_STATUS(dp_path_load_json(fifo, &path), DP_ERR_IO);
  CHECK_STATUS(dp_robot_load_urdf(fifo, NULL, &robot), DP_ERR_IO);
  CHECK_MESSAGE("limits_fifo.csv");
  unlink(fifo);
  CHECK(mkfifo("limits_fifo.stl", 0600) == 0);
  CHECK_STATUS(dp_mesh_load("limits_fifo.stl", NULL, &mesh), DP_ERR_IO);
  CHECK_MESSAGE("FIFO");
  unlink("limits_fifo.stl");

  /* An endless file: refused by its kind, not read until a size cap. */
  CHECK_STATUS(dp_demo_load_csv("/dev/zero", &demo), DP_ERR_IO);
  CHECK_MESSAGE("character device");
  CHECK_STATUS(dp_scene_load("/dev/zero", &scene), DP_ERR_IO);
  CHECK_MESSAGE("character device");
  CHECK_STATUS(dp_robot_load_urdf("/dev/zero", NULL, &robot), DP_ERR_IO);
  CHECK_MESSAGE("character device");

  CHECK_STATUS(dp_demo_load_csv(".", &demo), DP_ERR_IO); /* was a parse error */
  CHECK_MESSAGE("directory");
  CHECK(demo == NULL && scene == NULL && path == NULL && robot == NULL && mesh == NULL);
}

static void test_csv(void) {
  static const char bom[] =
      "\xEF\xBB\xBFt,x,y,z,qw,qx,qy,qz\n0.5,0,0,0,1,0,0,0\n0.75,1,0,0,1,0,0,0\n";
  static const char nul[] =
      "x,y,z,qw,qx,qy,qz\n0,0,0,1,0,0,0\n0,0,1\0"
      "23,1,0,0,0\n";
  dp_demo *demo = NULL;
  double pose[7], t = 0;
  char *big;
  size_t n = 8u << 20, at;

  write_text("limits_bom.csv", bom);
  CHECK_STATUS(dp_demo_load_csv("limits_bom.csv", &demo), DP_OK);
  CHECK(dp_demo_has_times(demo) == 1); /* the t column is not lost to the mark */
  CHECK_STATUS(dp_demo_pose(demo, 1, pose, &t), DP_OK);
  CHECK(t == 0.75);
  dp_demo_destroy(demo);
  demo = NULL;

  write_bytes("limits_nul.csv", nul, sizeof nul - 1);
  CHECK_STATUS(dp_demo_load_csv("limits_nul.csv", &demo), DP_ERR_PARSE);
  CHECK_MESSAGE("line 3, column 3 'z'");

  write_text("limits_denormal.csv", "x,y,z,qw,qx,qy,qz\n5e-324,0,0,1,0,0,0\n1,0,0,1,0,0,0\n");
  CHECK_STATUS(dp_demo_load_csv("limits_denormal.csv", &demo), DP_OK);
  CHECK_STATUS(dp_demo_pose(demo, 0, pose, NULL), DP_OK);
  CHECK(pose[0] == 5e-324);
  dp_demo_destroy(demo);
  demo = NULL;

  big = malloc(n + 100);
  CHECK(big != NULL);
  if (!big) return;
  strcpy(big, "x,y,z,qw,qx,qy,qz\n0,0,0,1,0,0,0\n0,0,");
  at = strlen(big);
  memset(big + at, '9', n);
  strcpy(big + at + n, "z,1,0,0,0\n");
  write_text("limits_bigcell.csv", big);
  free(big);
  CHECK_STATUS(dp_demo_load_csv("limits_bigcell.csv", &demo), DP_ERR_PARSE);
  CHECK_MESSAGE("bytes)");
  check_short_message();
}

static void test_json_numbers(void) {
  const char *cams[1] = {"limits_cam.yml"};
  dp_tracker *tracker = NULL;
  static const char yaml[] =
      "%YAML:1.0\n---\nimage_width: 640\nimage_height: 480\n"
      "camera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n"
      "   data: [ 500., 0., 320., 0., 510., 240., 0., 0., 1. ]\n"
      "distortion_coefficients: !!opencv-matrix\n   rows: 1\n   cols: 5\n   dt: d\n"
      "   data: [ 0.1, -0.2, 0., 0., 0.05 ]\n";
  char with_nul[sizeof yaml];
  dp_scene *scene = NULL;

  write_text("limits_cam.yml", yaml);
  write_text("limits_objects.json",
             "{\"dictionary\": \"DICT_6X6_250\", \"objects\": [{\"name\": \"L\", \"markers\": "
             "[{\"id\": 1, \"side\": 1e400}]}]}");
  CHECK_STATUS(dp_tracker_create(cams, NULL, 1, "limits_objects.json", NULL, &tracker),
               DP_ERR_PARSE);
  CHECK_MESSAGE("objects[0].markers[0].side");
  CHECK_MESSAGE("1e400");
  write_text("limits_rig.json",
             "{\"cameras\": [{\"calibration\": \"limits_cam.yml\", \"images\": \".\", "
             "\"world_T_camera\": {\"xyz\": [0, -1e400, 0]}}]}");
  write_text("limits_objects.json",
             "{\"dictionary\": \"DICT_6X6_250\", \"objects\": [{\"name\": \"L\", \"markers\": "
             "[{\"id\": 1, \"side\": 0.04}]}]}");
  CHECK_STATUS(
      dp_capture("limits_rig.json", "limits_objects.json", NULL, NULL, NULL, NULL, &tracker),
      DP_ERR_PARSE);
  CHECK_MESSAGE("cameras[0].world_T_camera.xyz[1]");
  write_text("limits_scene.json", "{\"units\": \"m\", \"bounds\": {\"min\": [0, 0, 1e999]}}");
  CHECK_STATUS(dp_scene_load("limits_scene.json", &scene), DP_ERR_PARSE);
  CHECK_MESSAGE("bounds.min[2]");

  /* A NUL byte in a calibration file. */
  memcpy(with_nul, yaml, sizeof yaml);
  with_nul[40] = '\0';
  write_bytes("limits_cam.yml", with_nul, sizeof yaml - 1);
  CHECK_STATUS(dp_tracker_create(cams, NULL, 1, "limits_objects.json", NULL, &tracker),
               DP_ERR_PARSE);
  CHECK_MESSAGE("NUL");
  CHECK(tracker == NULL && scene == NULL);
}

static int calls = 0;
static int stop_after_calls(void *user) {
  (void)user;
  return ++calls > 3;
}
static int stop_at_third(void *user) {
  (void)user;
  return ++calls >= 3;
}

static void test_ik_limits(void) {
  dp_robot_def rdef;
  dp_robot *r = NULL;
  dp_ik_def def;
  dp_ik_result res;
  const double zero[6] = {0, 0, 0, 0, 0, 0};
  const double far[7] = {2, 0, 0.3, 1, 0, 0, 0}; /* out of reach: every attempt fails */
  double q[6];

  dp_robot_def_init(&rdef);
  rdef.base_link = "base";
  rdef.tip_link = "tool0";
  CHECK_STATUS(dp_robot_load_urdf(UR5E, &rdef, &r), DP_OK);
  if (!r) return;
  dp_ik_def_init(&def);
  CHECK(def.time_limit_s == DP_NO_TIME_LIMIT && def.should_stop == NULL && def.user == NULL);

  /* At the documented maxima one call would run for hours: the limit ends it. */
  def.max_attempts = 1000000;
  def.max_iterations = 100000;
  def.time_limit_s = 0.05;
  CHECK_STATUS(dp_robot_ik(r, far, zero, 6, &def, q, &res), DP_ERR_TIMEOUT);
  CHECK_MESSAGE("time_limit_s ran out");
  /* Cut short: it tried, but far fewer than the attempts asked for. */
  CHECK(res.solved == 0 && res.attempts > 0 && res.attempts < def.max_attempts &&
        res.position_error > 0.8);

  def.time_limit_s = DP_NO_TIME_LIMIT;
  def.should_stop = stop_after_calls;
  calls = 0;
  CHECK_STATUS(dp_robot_ik(r, far, zero, 6, &def, q, &res), DP_ERR_CANCELLED);
  CHECK(calls == 4);

  /* A solvable pose is solved whatever the limit; invalid limits are named. */
  def.should_stop = NULL;
  def.max_attempts = 200;
  def.max_iterations = 60;
  def.time_limit_s = INFINITY;
  {
    double pose[7];
    const double q0[6] = {0.4, -1.2, 1.5, -0.9, 1.1, 0.3};
    CHECK_STATUS(dp_robot_fk(r, q0, 6, pose), DP_OK);
    CHECK_STATUS(dp_robot_ik(r, pose, zero, 6, &def, q, &res), DP_OK);
    CHECK(res.solved == 1);
  }
  def.time_limit_s = 0;
  CHECK_STATUS(dp_robot_ik(r, far, zero, 6, &def, q, &res), DP_ERR_OUT_OF_RANGE);
  CHECK_MESSAGE("time_limit_s");
  def.time_limit_s = NAN;
  CHECK_STATUS(dp_robot_ik(r, far, zero, 6, &def, q, &res), DP_ERR_NOT_FINITE);
  /* A caller built against the first dp_ik_def gets no limit. */
  def.struct_size = (uint32_t)offsetof(dp_ik_def, time_limit_s);
  def.max_attempts = 10;
  CHECK_STATUS(dp_robot_ik(r, far, zero, 6, &def, q, &res), DP_OK);
  CHECK(res.attempts == 10);
  dp_robot_destroy(r);
}

/* dp_capture: more cameras than a tracker takes are rejected before any file is
 * opened; an undecodable video is an error, not DP_OK with 0 frames. Uses the files
 * test_json_numbers wrote. */
static void test_capture(void) {
  dp_tracker *tracker = NULL;
  FILE *f = fopen("limits_65.json", "w");
  int i;
  CHECK(f != NULL);
  if (!f) return;
  fputs("{\"cameras\": [", f);
  for (i = 0; i < 65; ++i)
    fprintf(f,
            "%s{\"calibration\": \"nonexistent%d.yml\", \"images\": \".\", \"world_T_camera\": "
            "{\"xyz\": [0, 0, 0]}}",
            i ? ", " : "", i);
  fputs("]}", f);
  fclose(f);
  CHECK_STATUS(
      dp_capture("limits_65.json", "limits_objects.json", NULL, NULL, NULL, NULL, &tracker),
      DP_ERR_OUT_OF_RANGE);
  CHECK_MESSAGE("65 cameras");

  write_text("limits_cam.yml",
             "%YAML:1.0\n---\nimage_width: 640\nimage_height: 480\n"
             "camera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n"
             "   data: [ 500., 0., 320., 0., 510., 240., 0., 0., 1. ]\n"
             "distortion_coefficients: !!opencv-matrix\n   rows: 1\n   cols: 5\n   dt: d\n"
             "   data: [ 0.1, -0.2, 0., 0., 0.05 ]\n");
  write_text("limits_bad.mp4", "this is not a video, whatever its name says\n");
  write_text("limits_video_rig.json",
             "{\"cameras\": [{\"calibration\": \"limits_cam.yml\", \"video\": \"limits_bad.mp4\", "
             "\"world_T_camera\": {\"xyz\": [0, 0, 0]}}]}");
  CHECK_STATUS(
      dp_capture("limits_video_rig.json", "limits_objects.json", NULL, NULL, NULL, NULL, &tracker),
      DP_ERR_PARSE);
  CHECK_MESSAGE("limits_bad.mp4");
  CHECK(tracker == NULL);
}

/* Timing at an absurdly low but legal rate still starts at t = 0 and ends at T. */
static void test_timing_rate(void) {
  dp_robot_def rdef;
  dp_robot *r = NULL;
  const double path[12] = {0, -1, 1, -1, 1, 0, 0.5, -1.2, 1.3, -0.8, 1.1, 0.2};
  const double acc[6] = {2, 2, 2, 4, 4, 4};
  dp_timing_def def;
  dp_trajectory *t = NULL;
  double times[4];
  size_t n = 0;
  const double rates[2] = {1e-300, 1e-310};
  int k;
  dp_robot_def_init(&rdef);
  rdef.base_link = "base";
  rdef.tip_link = "tool0";
  CHECK_STATUS(dp_robot_load_urdf(UR5E, &rdef, &r), DP_OK);
  dp_timing_def_init(&def);
  def.max_acceleration = acc;
  for (k = 0; k < 2; ++k) {
    def.rate_hz = rates[k];
    CHECK_STATUS(dp_robot_time_parameterize(r, path, 2, &def, &t), DP_OK);
    CHECK_STATUS(dp_trajectory_times(t, times, 4, &n), DP_OK);
    CHECK(n == 2);
    CHECK(times[0] == 0.0);
    CHECK(n == 2 && times[1] == dp_trajectory_duration(t) && times[1] > 0);
    dp_trajectory_destroy(t);
    t = NULL;
  }
  dp_robot_destroy(r);
}

/* dp_plan_object's clock starts at the call: checking, ranking and choosing candidates
 * on a 10^6-pose demonstration spend the call's time limit and poll should_stop (they
 * ran for seconds before the planner's clock started). The stop is reported with the
 * stage it came in, which is one of those before the planner. */
static void test_plan_big_demo(void) {
  const size_t n = 1000000;
  dp_scene *scene = NULL;
  dp_demo *demo = NULL;
  dp_path *path = NULL;
  dp_plan_def def;
  double start[7], goal[7], *poses;
  size_t i;
  int k, max_candidates[2] = {10, 0};
  CHECK_STATUS(dp_scene_load(DEMOPLAN_SOURCE_DIR "/examples/scenes/l_insertion/scene.json", &scene),
               DP_OK);
  if (!scene) return;
  CHECK_STATUS(dp_scene_start(scene, start), DP_OK);
  CHECK_STATUS(dp_scene_goal(scene, goal), DP_OK);
  poses = malloc(7 * n * sizeof *poses);
  CHECK(poses != NULL);
  if (!poses) return;
  for (i = 0; i < n; ++i) {
    const double f = (double)i / (double)(n - 1);
    int c;
    for (c = 0; c < 3; ++c) poses[7 * i + c] = (1 - f) * start[c] + f * goal[c];
    for (c = 3; c < 7; ++c) poses[7 * i + c] = start[c];
    poses[7 * i + 2] += 0.01 * sin(20 * f); /* something for the ranking to rank */
  }
  CHECK_STATUS(dp_demo_from_poses(poses, NULL, n, &demo), DP_OK);
  free(poses);
  for (k = 0; k < 2; ++k) {
    dp_plan_def_init(&def);
    def.max_candidates = (uint32_t)max_candidates[k];
    def.time_limit = 1e-9;
    CHECK_STATUS(dp_plan_object(scene, demo, &def, &path), DP_OK);
    CHECK(dp_path_status(path) == DP_PLAN_TIMEOUT);
    CHECK(strstr(dp_path_message(path), "time limit ran out while") != NULL);
    dp_path_destroy(path);
    path = NULL;

    def.time_limit = INFINITY;
    def.should_stop = stop_at_third;
    calls = 0;
    CHECK_STATUS(dp_plan_object(scene, demo, &def, &path), DP_OK);
    CHECK(dp_path_status(path) == DP_PLAN_CANCELLED);
    CHECK(calls == 3);
    CHECK(strstr(dp_path_message(path), "cancelled by should_stop while") != NULL);
    CHECK(strstr(dp_path_message(path), "1000000 poses") != NULL ||
          strstr(dp_path_message(path), "rank") != NULL);
    dp_path_destroy(path);
    path = NULL;
  }
  /* dp_demo_rank alone: its own limit and should_stop. */
  {
    dp_rank_def rank;
    dp_ranking *ranking = (dp_ranking *)1;
    dp_rank_def_init(&rank);
    CHECK(rank.time_limit_s == DP_NO_TIME_LIMIT && rank.should_stop == NULL);
    rank.fit = DP_FIT_SPLINE;
    rank.time_limit_s = 1e-9;
    CHECK_STATUS(dp_demo_rank(demo, &rank, &ranking), DP_ERR_TIMEOUT);
    CHECK(ranking == NULL);
    rank.time_limit_s = INFINITY;
    rank.should_stop = stop_at_third;
    calls = 0;
    CHECK_STATUS(dp_demo_rank(demo, &rank, &ranking), DP_ERR_CANCELLED);
    CHECK_MESSAGE("should_stop");
    CHECK(ranking == NULL && calls == 3);
    rank.should_stop = NULL;
    rank.time_limit_s = -1;
    CHECK_STATUS(dp_demo_rank(demo, &rank, &ranking), DP_ERR_OUT_OF_RANGE);
    CHECK_MESSAGE("time_limit_s");
    /* The first dp_rank_def, without the limit fields, is still accepted. */
    rank.struct_size = (uint32_t)offsetof(dp_rank_def, time_limit_s);
    rank.fit = DP_FIT_POLYNOMIAL;
    CHECK_STATUS(dp_demo_rank(demo, &rank, &ranking), DP_OK);
    CHECK(dp_ranking_count(ranking) == n);
    dp_ranking_destroy(ranking);
  }
  dp_demo_destroy(demo);
  dp_scene_destroy(scene);
}

int main(void) {
  test_sizes();
  test_special_files();
  test_csv();
  test_json_numbers();
  test_ik_limits();
  test_capture();
  test_timing_rate();
  test_plan_big_demo();
  return dp_test_finish("capi_limits");
}
