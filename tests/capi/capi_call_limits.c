/* C API, issue 16: the calls that got time_limit_s / should_stop after IK and ranking
 * (timing, rig calibration, mesh and scene loading) stop with DP_ERR_TIMEOUT or
 * DP_ERR_CANCELLED, leave no output behind, and still accept the older, shorter defs.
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

#include "check.h"

#define UR5E DEMOPLAN_SOURCE_DIR "/examples/robots/ur5e_like.urdf"

static int calls = 0;
static int stop_at_third(void *user) {
  (void)user;
  return ++calls >= 3;
}

/* n waypoints of a slow zigzag well inside the UR5e's limits. */
static double *zigzag(size_t n) {
  double *w = malloc(6 * n * sizeof *w);
  size_t i;
  int j;
  if (!w) return NULL;
  for (i = 0; i < n; ++i)
    for (j = 0; j < 6; ++j) w[6 * i + j] = 0.5 * sin(0.001 * (double)i * (j + 1)) + ((i & 1) ? 0.01 : 0.0);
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

/* An OBJ grid of side x side vertices: assimp takes tens of ms on it, long after the
 * third should_stop call (1 ms apart while the loader runs). */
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
  CHECK_MESSAGE("killed");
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
  CHECK_STATUS(dp_scene_load_v2(DEMOPLAN_SOURCE_DIR "/examples/scenes/l_insertion/scene.json", NULL, &scene),
               DP_OK);
  CHECK(scene != NULL && dp_scene_obstacle_count(scene) == 1);
  dp_scene_destroy(scene);
}

int main(void) {
  test_timing();
  test_mesh_and_scene();
  return dp_test_finish("capi_call_limits");
}
