/* C API, issue 16: the calls that got time_limit_s / should_stop after IK and ranking
 * (timing, rig calibration, mesh, scene and robot loading, marker detection) stop with
 * DP_ERR_TIMEOUT or DP_ERR_CANCELLED, leave no output behind, and still accept the
 * older, shorter defs; dp_plan_robot stops in every phase, its timing included.
 * No timing is asserted here: a time limit of 1 ns has always run out at the first poll,
 * and a should_stop that says stop at its n-th call is deterministic. The overshoot is
 * measured by bench_limits. */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include "check.h"

#define UR5E DEMOPLAN_SOURCE_DIR "/examples/robots/ur5e_like.urdf"
#define NEXTAGE DEMOPLAN_SOURCE_DIR "/examples/robots/nextage_like.urdf"
#define FRAME DEMOPLAN_SOURCE_DIR "/examples/recordings/l_insertion/camera0/frame_0039.jpg"

static int calls = 0;
static int stop_at_third(void *user) {
  (void)user;
  return ++calls >= 3;
}
static int stop_at = 0; /* stop_at_call says stop from its stop_at-th call on */
static int stop_at_call(void *user) {
  (void)user;
  return ++calls >= stop_at;
}
static int count_calls(void *user) {
  (void)user;
  ++calls;
  return 0;
}

/* n waypoints of a slow zigzag well inside the UR5e's limits. */
static double *zigzag(size_t n) {
  double *w = malloc(6 * n * sizeof *w);
  size_t i;
  int j;
  if (!w) return NULL;
  for (i = 0; i < n; ++i)
    for (j = 0; j < 6; ++j)
      w[6 * i + j] = 0.5 * sin(0.001 * (double)i * (j + 1)) + ((i & 1) ? 0.01 : 0.0);
  return w;
}

static void test_timing(void) {
  const size_t n = 200000;
  const double acc[6] = {2, 2, 2, 4, 4, 4};
  dp_robot_def rdef;
  dp_robot *r = NULL;
  dp_timing_def def;
  dp_trajectory *t = (dp_trajectory *)1;
  double *w = zigzag(n);
  CHECK(w != NULL);
  if (!w) return;
  dp_robot_def_init(&rdef);
  rdef.base_link = "base";
  rdef.tip_link = "tool0";
  CHECK_STATUS(dp_robot_load_urdf(UR5E, &rdef, &r), DP_OK);
  dp_timing_def_init(&def);
  CHECK(def.time_limit_s == DP_NO_TIME_LIMIT && def.should_stop == NULL && def.user == NULL);
  def.max_acceleration = acc;

  def.time_limit_s = 1e-9;
  CHECK_STATUS(dp_robot_time_parameterize(r, w, n, &def, &t), DP_ERR_TIMEOUT);
  CHECK_MESSAGE("time limit");
  CHECK(t == NULL);

  def.time_limit_s = DP_NO_TIME_LIMIT;
  def.should_stop = stop_at_third;
  calls = 0;
  CHECK_STATUS(dp_robot_time_parameterize(r, w, n, &def, &t), DP_ERR_CANCELLED);
  CHECK_MESSAGE("should_stop");
  CHECK(t == NULL && calls == 3);

  def.should_stop = NULL;
  def.time_limit_s = 0;
  CHECK_STATUS(dp_robot_time_parameterize(r, w, n, &def, &t), DP_ERR_OUT_OF_RANGE);
  CHECK_MESSAGE("time_limit_s");
  def.time_limit_s = NAN;
  CHECK_STATUS(dp_robot_time_parameterize(r, w, n, &def, &t), DP_ERR_NOT_FINITE);

  /* No limit, and a def from before the fields (its time_limit_s would be garbage). */
  def.time_limit_s = -5;
  def.struct_size = (uint32_t)offsetof(dp_timing_def, time_limit_s);
  CHECK_STATUS(dp_robot_time_parameterize(r, w, 2000, &def, &t), DP_OK);
  CHECK(t != NULL && dp_trajectory_count(t) > 2);
  dp_trajectory_destroy(t);
  free(w);
  dp_robot_destroy(r);
}

/* An OBJ grid of side x side vertices: the OBJ reader takes tens of ms on it, long after
 * the third should_stop call (polled every 1024 lines, at most every 0.1 ms). */
static void write_grid_obj(const char *path, int side) {
  FILE *f = fopen(path, "w");
  int i, j;
  CHECK(f != NULL);
  if (!f) return;
  for (i = 0; i < side; ++i)
    for (j = 0; j < side; ++j) fprintf(f, "v %d %d %d\n", i, j, (i * j) % 7);
  for (i = 0; i + 1 < side; ++i)
    for (j = 0; j + 1 < side; ++j) {
      const int a = i * side + j + 1, b = a + 1, c = a + side, d = c + 1;
      fprintf(f, "f %d %d %d\nf %d %d %d\n", a, b, d, a, d, c);
    }
  fclose(f);
}

/* No helper process is left behind, running or unreaped. */
static void check_no_children(void) {
  int st;
  CHECK(waitpid(-1, &st, WNOHANG) == -1 && errno == ECHILD);
}

static void test_mesh_and_scene(void) {
  dp_mesh_load_def def;
  dp_scene_load_def sdef;
  dp_mesh *mesh = (dp_mesh *)1;
  dp_scene *scene = (dp_scene *)1;
  write_grid_obj("limits_grid.obj", 400);
  write_text("limits_grid_scene.json",
             "{\"obstacles\": [{\"name\": \"grid\", \"mesh\": \"limits_grid.obj\"}],"
             " \"object\": {\"name\": \"part\", \"mesh\": \"" DEMOPLAN_SOURCE_DIR
             "/examples/scenes/l_insertion/L.stl\"},"
             " \"start\": {\"xyz\": [0, 0, 500]}, \"goal\": {\"xyz\": [1, 0, 500]},"
             " \"bounds\": {\"min\": [-1, -1, -1], \"max\": [500, 500, 600]}}");

  dp_mesh_load_def_init(&def);
  CHECK(def.time_limit_s == DP_NO_TIME_LIMIT && def.should_stop == NULL && def.user == NULL);
  def.should_stop = stop_at_third;
  calls = 0;
  CHECK_STATUS(dp_mesh_load("limits_grid.obj", &def, &mesh), DP_ERR_CANCELLED);
  CHECK_MESSAGE("limits_grid.obj");
  CHECK_MESSAGE("cancelled by should_stop while reading the OBJ file");
  CHECK(mesh == NULL && calls == 3);
  check_no_children();
  def.should_stop = NULL;
  def.time_limit_s = 1e-9;
  CHECK_STATUS(dp_mesh_load("limits_grid.obj", &def, &mesh), DP_ERR_TIMEOUT);
  def.time_limit_s = -1;
  CHECK_STATUS(dp_mesh_load("limits_grid.obj", &def, &mesh), DP_ERR_OUT_OF_RANGE);
  CHECK_MESSAGE("time_limit_s");
  /* A def from before the fields: no limit, the whole grid. */
  def.struct_size = (uint32_t)offsetof(dp_mesh_load_def, time_limit_s);
  CHECK_STATUS(dp_mesh_load("limits_grid.obj", &def, &mesh), DP_OK);
  CHECK(dp_mesh_triangle_count(mesh) == 2 * 399 * 399);
  dp_mesh_destroy(mesh);

  dp_scene_load_def_init(&sdef);
  CHECK(sdef.time_limit_s == DP_NO_TIME_LIMIT && sdef.should_stop == NULL);
  sdef.should_stop = stop_at_third;
  calls = 0;
  CHECK_STATUS(dp_scene_load_v2("limits_grid_scene.json", &sdef, &scene), DP_ERR_CANCELLED);
  CHECK_MESSAGE("obstacles[0].mesh");
  CHECK(scene == NULL && calls == 3);
  check_no_children();
  sdef.should_stop = NULL;
  sdef.time_limit_s = 1e-9;
  CHECK_STATUS(dp_scene_load_v2("limits_grid_scene.json", &sdef, &scene), DP_ERR_TIMEOUT);
  CHECK(scene == NULL);
  sdef.time_limit_s = NAN;
  CHECK_STATUS(dp_scene_load_v2("limits_grid_scene.json", &sdef, &scene), DP_ERR_NOT_FINITE);
  sdef.struct_size = 3;
  CHECK_STATUS(dp_scene_load_v2("limits_grid_scene.json", &sdef, &scene), DP_ERR_BAD_STRUCT_SIZE);
  /* NULL def: dp_scene_load's behaviour. */
  CHECK_STATUS(
      dp_scene_load_v2(DEMOPLAN_SOURCE_DIR "/examples/scenes/l_insertion/scene.json", NULL, &scene),
      DP_OK);
  CHECK(scene != NULL && dp_scene_obstacle_count(scene) == 1);
  dp_scene_destroy(scene);
}

/* A URDF of a base and a tip link joined by a revolute joint, each link's collision
 * shape the mesh `mesh`. */
static void write_two_link_urdf(const char *path, const char *mesh) {
  char text[2048];
  snprintf(
      text, sizeof text,
      "<robot name=\"two\">\n"
      "  <link name=\"base\"><collision><geometry><mesh "
      "filename=\"%s\"/></geometry></collision></link>\n"
      "  <link name=\"tip\"><collision><origin xyz=\"0 0 2\"/><geometry><mesh filename=\"%s\"/>"
      "</geometry></collision></link>\n"
      "  <joint name=\"j\" type=\"revolute\"><parent link=\"base\"/><child link=\"tip\"/>"
      "<axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" velocity=\"1\" effort=\"1\"/></joint>\n"
      "</robot>\n",
      mesh, mesh);
  write_text(path, text);
}

/* dp_robot_def.collision_at_load: the collision model (meshes, hierarchies, pairs) built
 * at load under the load's limit and should_stop; without it, dp_plan_robot builds it
 * under its own. Uses limits_grid.obj (test_mesh_and_scene). */
static void test_robot_load(void) {
  dp_robot_def def;
  dp_robot *r = (dp_robot *)1;
  size_t pairs = 0;
  write_two_link_urdf("limits_grid_robot.urdf", "limits_grid.obj");
  write_text("limits_box.obj",
             "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
             "f 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\nf 2 3 7\nf 2 7 6\n"
             "f 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n");
  write_two_link_urdf("limits_box_robot.urdf", "limits_box.obj");

  dp_robot_def_init(&def);
  CHECK(def.collision_at_load == 0 && def.time_limit_s == DP_NO_TIME_LIMIT &&
        def.should_stop == NULL && def.user == NULL);
  def.tip_link = "tip";
  def.collision_at_load = 1;
  def.should_stop = stop_at_third;
  calls = 0;
  /* Reading the small URDF polls once or twice; the 3.2e5-triangle mesh far longer. */
  CHECK_STATUS(dp_robot_load_urdf("limits_grid_robot.urdf", &def, &r), DP_ERR_CANCELLED);
  CHECK_MESSAGE("limits_grid.obj");
  CHECK_MESSAGE("should_stop");
  CHECK(r == NULL && calls == 3);
  check_no_children();
  def.should_stop = NULL;
  def.time_limit_s = 1e-9;
  CHECK_STATUS(dp_robot_load_urdf("limits_grid_robot.urdf", &def, &r), DP_ERR_TIMEOUT);
  CHECK(r == NULL);
  def.time_limit_s = NAN;
  CHECK_STATUS(dp_robot_load_urdf("limits_box_robot.urdf", &def, &r), DP_ERR_NOT_FINITE);
  CHECK_MESSAGE("time_limit_s");
  def.time_limit_s = DP_NO_TIME_LIMIT;
  def.collision_at_load = 2;
  CHECK_STATUS(dp_robot_load_urdf("limits_box_robot.urdf", &def, &r), DP_ERR_OUT_OF_RANGE);
  CHECK_MESSAGE("collision_at_load");

  /* Built at load: it no longer needs the mesh file. */
  def.collision_at_load = 1;
  CHECK_STATUS(dp_robot_load_urdf("limits_box_robot.urdf", &def, &r), DP_OK);
  CHECK(unlink("limits_box.obj") == 0);
  CHECK_STATUS(dp_robot_collision_pairs(r, 1, NULL, NULL, 0, &pairs), DP_OK);
  CHECK(pairs == 1); /* base and tip: adjacent */
  dp_robot_destroy(r);
  r = NULL;
  /* Built on first use (the default, and a def from before the fields): the mesh is
   * needed then. */
  def.struct_size = (uint32_t)offsetof(dp_robot_def, collision_at_load);
  CHECK_STATUS(dp_robot_load_urdf("limits_box_robot.urdf", &def, &r),
               DP_ERR_IO); /* require_meshes */
  def.require_meshes = 0;
  CHECK_STATUS(dp_robot_load_urdf("limits_box_robot.urdf", &def, &r), DP_OK);
  CHECK(r != NULL);
  dp_robot_destroy(r);
  r = NULL;

  /* dp_plan_robot builds a lazy model under its own limit: stopped while loading the
   * mesh, it reports the outcome like any other stop. */
  {
    dp_scene *scene = NULL;
    dp_robot_plan_def pdef;
    dp_trajectory *t = NULL;
    dp_robot_plan_report rep;
    const double pose[7] = {0.05, 0, 0.05, 1, 0, 0, 0};
    dp_robot_def_init(&def);
    def.tip_link = "tip";
    CHECK_STATUS(dp_robot_load_urdf("limits_grid_robot.urdf", &def, &r), DP_OK);
    CHECK_STATUS(
        dp_scene_load(DEMOPLAN_SOURCE_DIR "/examples/scenes/l_insertion/scene.json", &scene),
        DP_OK);
    dp_robot_plan_def_init(&pdef);
    pdef.should_stop = stop_at_third;
    calls = 0;
    CHECK_STATUS(dp_plan_robot(r, scene, pose, 1, &pdef, &t), DP_OK);
    CHECK_STATUS(dp_trajectory_plan_report(t, &rep), DP_OK);
    CHECK(rep.outcome == DP_ROBOT_PLAN_CANCELLED && calls == 3 && dp_trajectory_count(t) == 0);
    CHECK(strstr(dp_trajectory_message(t), "limits_grid.obj") != NULL);
    dp_trajectory_destroy(t);
    check_no_children();
    pdef.should_stop = NULL;
    pdef.time_limit_s = 1e-9;
    CHECK_STATUS(dp_plan_robot(r, scene, pose, 1, &pdef, &t), DP_OK);
    CHECK_STATUS(dp_trajectory_plan_report(t, &rep), DP_OK);
    CHECK(rep.outcome == DP_ROBOT_PLAN_TIMEOUT && dp_trajectory_count(t) == 0);
    dp_trajectory_destroy(t);
    pdef.time_limit_s = NAN;
    CHECK_STATUS(dp_plan_robot(r, scene, pose, 1, &pdef, &t), DP_ERR_NOT_FINITE);
    CHECK(t == NULL);
    dp_scene_destroy(scene);
    dp_robot_destroy(r);
  }
}

/* True if a stop message names one of the timing's stages (robot/time_parameterization). */
static int names_timing(const char *m) {
  return strstr(m, "timing") != NULL || strstr(m, "laying out the samples") != NULL ||
         strstr(m, "sampling the trajectory") != NULL ||
         strstr(m, "stretching the profile") != NULL;
}

/* dp_plan_robot's timing polls should_stop: the Nextage-like robot of capi_robot moves L
 * between two poses of the L insertion's path 1 s apart, sampled so finely (3*10^5
 * samples) that timing is far the longest phase. A should_stop that says stop at its
 * K-th call, for K = 1, 2, ...: every run is cancelled at exactly its K-th call, and some
 * K falls while timing (the message names the stage). */
static void test_plan_robot_timing(void) {
  const char *rest_names[2] = {"LARM_JOINT1", "LARM_JOINT2"};
  const double rest_values[2] = {-0.01, -1.57};
  const double base[7] = {-0.45, 0.2, 0, 1, 0, 0, 0}, grasp[7] = {-0.046, 0, 0.15, 1, 0, 0, 0};
  dp_robot_def rdef;
  dp_robot *r = NULL;
  dp_scene *scene = NULL;
  dp_demo *demo = NULL;
  dp_robot_plan_def def;
  dp_trajectory *t = NULL;
  dp_robot_plan_report rep;
  double poses[14], duration = 0;
  int k, in_timing = 0, all_cancelled = 1;
  dp_robot_def_init(&rdef);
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
  CHECK_STATUS(dp_demo_pose(demo, 0, poses, NULL), DP_OK);
  CHECK_STATUS(dp_demo_pose(demo, 30, poses + 7, NULL), DP_OK); /* 17 mm on */
  dp_robot_plan_def_init(&def);
  memcpy(def.world_T_base, base, sizeof base);
  memcpy(def.object_T_tool, grasp, sizeof grasp);

  /* At 100 Hz it is solved; a should_stop that never says stop is asked all along. */
  def.should_stop = count_calls;
  calls = 0;
  CHECK_STATUS(dp_plan_robot(r, scene, poses, 2, &def, &t), DP_OK);
  CHECK_STATUS(dp_trajectory_plan_report(t, &rep), DP_OK);
  CHECK(rep.outcome == DP_ROBOT_PLAN_SOLVED && dp_trajectory_count(t) >= 2 && calls > 0);
  duration = dp_trajectory_duration(t);
  CHECK(duration > 0);
  dp_trajectory_destroy(t);
  t = NULL;

  def.rate_hz = duration > 0 && 3e5 / duration < 1e6 ? 3e5 / duration : 1e6;
  def.should_stop = stop_at_call;
  for (k = 1; k <= 1000 && !in_timing; ++k) {
    stop_at = k;
    calls = 0;
    CHECK_STATUS(dp_plan_robot(r, scene, poses, 2, &def, &t), DP_OK);
    if (!t) break;
    CHECK_STATUS(dp_trajectory_plan_report(t, &rep), DP_OK);
    if (rep.outcome != DP_ROBOT_PLAN_CANCELLED || calls != k || dp_trajectory_count(t) != 0) {
      all_cancelled = 0;
      fprintf(stderr, "K = %d: outcome %d after %d calls: %s\n", k, rep.outcome, calls,
              dp_trajectory_message(t));
    }
    in_timing = names_timing(dp_trajectory_message(t));
    dp_trajectory_destroy(t);
    t = NULL;
    if (!all_cancelled) break;
  }
  printf("dp_plan_robot at %.0f Hz: cancelled while timing at should_stop's call %d\n", def.rate_hz,
         k - 1);
  CHECK(all_cancelled);
  CHECK(in_timing);
  dp_demo_destroy(demo);
  dp_scene_destroy(scene);
  dp_robot_destroy(r);
}

/* The 50-byte pixel pattern of issue 15's fuzz finding (branch issue15b,
 * tests/fuzz/findings/image_opencv_detect_85s_at_1024px), rows side + 7 bytes apart:
 * small squares everywhere, 2*10^4 marker candidates at 1024 px, where OpenCV's
 * detectMarkers took 85 s. */
static unsigned char *textured_squares(int side, size_t *stride) {
  static const unsigned char pattern[50] = {
      0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0x29, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff,
      0xff, 0x69, 0x4d, 0x72, 0x97, 0xbc, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,
      0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x73, 0x73, 0x73, 0x73, 0x73, 0x73, 0x73,
      0x73, 0x73, 0x73, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xff, 0xff};
  size_t i;
  unsigned char *px;
  *stride = (size_t)side + 7;
  px = malloc(*stride * (size_t)side);
  if (!px) return NULL;
  for (i = 0; i < *stride * (size_t)side; ++i) px[i] = pattern[i % 50];
  return px;
}

/* Same markers, same order, same corners. */
static int same_markers(const dp_marker *a, size_t na, const dp_marker *b, size_t nb) {
  size_t i;
  if (na != nb) return 0;
  for (i = 0; i < na; ++i)
    if (a[i].id != b[i].id || memcmp(a[i].corners, b[i].corners, sizeof a[i].corners) != 0)
      return 0;
  return 1;
}

/* dp_detect_def.time_limit_s / should_stop: a detection of the textured image is
 * stopped at once (the call does not wait for OpenCV), the limit gives the same markers
 * as no limit on a normal frame, and the older def is still accepted. */
static void test_detection(void) {
  dp_detect_def def;
  dp_image im;
  dp_marker inline_found[64], worker_found[64];
  size_t n_inline = 0, n_worker = 0, count = 12345, stride = 0;
  unsigned char *px = textured_squares(1024, &stride);
  CHECK(px != NULL);
  if (!px) return;
  im.data = px;
  im.width = 1024;
  im.height = 1024;
  im.stride = stride;
  im.format = DP_PIXEL_GRAY8;
  dp_detect_def_init(&def);
  CHECK(def.time_limit_s == DP_NO_TIME_LIMIT && def.should_stop == NULL && def.user == NULL);
  def.dictionary = "DICT_APRILTAG_36h11";
  def.should_stop = stop_at_third;
  calls = 0;
  CHECK_STATUS(dp_detect_markers(&im, &def, NULL, 0, &count), DP_ERR_CANCELLED);
  CHECK_MESSAGE("should_stop");
  CHECK_MESSAGE("detecting markers");
  CHECK(calls == 3 && count == 12345);
  def.refinement = DP_CORNERS_APRILTAG; /* OpenCV's AprilTag search: one uninterruptible call */
  calls = 0;
  CHECK_STATUS(dp_detect_markers(&im, &def, NULL, 0, &count), DP_ERR_CANCELLED);
  CHECK(calls == 3 && count == 12345);
  def.refinement = DP_CORNERS_EDGES;
  def.should_stop = NULL;
  def.time_limit_s = 1e-9;
  CHECK_STATUS(dp_detect_markers(&im, &def, NULL, 0, &count), DP_ERR_TIMEOUT);
  CHECK_MESSAGE("time limit");
  CHECK(count == 12345);
  def.time_limit_s = 0;
  CHECK_STATUS(dp_detect_markers(&im, &def, NULL, 0, &count), DP_ERR_OUT_OF_RANGE);
  CHECK_MESSAGE("time_limit_s");
  def.time_limit_s = NAN;
  CHECK_STATUS(dp_detect_markers(&im, &def, NULL, 0, &count), DP_ERR_NOT_FINITE);
  free(px);

  /* A rendered frame of the example recording: with a limit (on the worker) the same
   * markers as without (on the calling thread); from a file too. */
  dp_detect_def_init(&def);
  def.dictionary = "DICT_5X5_100";
  CHECK_STATUS(dp_detect_markers_file(FRAME, &def, inline_found, 64, &n_inline), DP_OK);
  CHECK(n_inline >= 4);
  def.time_limit_s = 600;
  def.should_stop = count_calls;
  calls = 0;
  CHECK_STATUS(dp_detect_markers_file(FRAME, &def, worker_found, 64, &n_worker), DP_OK);
  CHECK(calls >= 1);
  CHECK(same_markers(inline_found, n_inline, worker_found, n_worker));
  /* A def from before the fields: no limit, the same markers. */
  def.time_limit_s = -1; /* not read */
  def.struct_size = (uint32_t)offsetof(dp_detect_def, time_limit_s);
  CHECK_STATUS(dp_detect_markers_file(FRAME, &def, worker_found, 64, &n_worker), DP_OK);
  CHECK(same_markers(inline_found, n_inline, worker_found, n_worker));
}

/* Last thing before exit: an AprilTag search on the texture, abandoned at once, so the
 * process exits while its worker still runs (the library waits for it at exit; a crash
 * or hang there fails this test). */
static void abandon_before_exit(void) {
  dp_detect_def def;
  size_t stride = 0, count = 0;
  unsigned char *px = textured_squares(1024, &stride);
  dp_image im;
  CHECK(px != NULL);
  if (!px) return;
  im.data = px;
  im.width = im.height = 1024;
  im.stride = stride;
  im.format = DP_PIXEL_GRAY8;
  dp_detect_def_init(&def);
  def.dictionary = "DICT_APRILTAG_36h11";
  def.refinement = DP_CORNERS_APRILTAG;
  def.should_stop = stop_at_call;
  stop_at = 2;
  calls = 0;
  CHECK_STATUS(dp_detect_markers(&im, &def, NULL, 0, &count), DP_ERR_CANCELLED);
  free(px); /* the worker has its own copy */
}

int main(void) {
  test_timing();
  test_mesh_and_scene();
  test_robot_load();
  test_plan_robot_timing();
  test_detection();
  abandon_before_exit();
  return dp_test_finish("capi_call_limits");
}
