/* Determinism (issue 15): the same inputs and seed, with budgets counted in collision
 * checks, give the same path file and the same trajectory files, byte for byte, across
 * runs and whether 1 or 4 threads plan at once. The path file also records measured
 * wall-clock seconds ("time_s", "total_time_s", "postprocess_time_s"), which no run can
 * repeat; those values alone are blanked before comparing. */
#include <pthread.h>
#include <stdlib.h>

#include "check.h"

#define SRC DEMOPLAN_SOURCE_DIR "/"
#define THREADS 4

static dp_demo *demo;
static dp_scene *scene;
static dp_robot *robot;

/* The whole file, or NULL. */
static char *slurp(const char *file, size_t *size) {
  FILE *f = fopen(file, "rb");
  char *text = NULL;
  long n;
  if (!f) return NULL;
  if (fseek(f, 0, SEEK_END) == 0 && (n = ftell(f)) >= 0 && fseek(f, 0, SEEK_SET) == 0 &&
      (text = malloc((size_t)n + 1)) != NULL) {
    *size = fread(text, 1, (size_t)n, f);
    text[*size] = 0;
  }
  fclose(f);
  return text;
}

/* Removes the number after every key ending in "time_s" (measured seconds); "budget_s"
 * stays: in check mode it is a count, not a clock. Returns the new length. */
static size_t blank_clock_fields(char *text) {
  char *p = text, *q;
  while ((p = strstr(p, "time_s\": ")) != NULL) {
    p += strlen("time_s\": ");
    for (q = p; *q && *q != ',' && *q != '\n' && *q != '}';) ++q;
    memmove(p, q, strlen(q) + 1);
  }
  return strlen(text);
}

typedef struct {
  int index, failed;
  char path_file[64], json_file[64], csv_file[64];
} job;

static void fail(job *j, dp_status s, const char *what) {
  fprintf(stderr, "run %d: %s: %s: %s\n", j->index, what, dp_status_string(s), dp_last_error());
  j->failed = 1;
}

/* Plans the L insertion and the robot's motion; writes the three files. */
static void *plan_and_write(void *arg) {
  job *j = arg;
  dp_plan_def pdef;
  dp_robot_plan_def rdef;
  dp_path *path = NULL;
  dp_trajectory *traj = NULL;
  double *poses = NULL;
  size_t n = 0;
  dp_status s;
  snprintf(j->path_file, sizeof j->path_file, "capi_determinism_path_%d.json", j->index);
  snprintf(j->json_file, sizeof j->json_file, "capi_determinism_traj_%d.json", j->index);
  snprintf(j->csv_file, sizeof j->csv_file, "capi_determinism_traj_%d.csv", j->index);
  dp_plan_def_init(&pdef);
  pdef.seed = 5;
  pdef.checks_per_second = 1e5;
  pdef.time_limit = 120; /* a safety net only */
  if ((s = dp_plan_object(scene, demo, &pdef, &path)) != DP_OK)
    return fail(j, s, "dp_plan_object"), NULL;
  if (dp_path_status(path) != DP_PLAN_SOLVED) j->failed = 1;
  if ((s = dp_path_write_json(path, j->path_file)) != DP_OK) fail(j, s, "dp_path_write_json");
  dp_path_poses(path, NULL, 0, &n);
  poses = malloc((7 * n + 1) * sizeof *poses);
  if (poses && dp_path_poses(path, poses, n, &n) == DP_OK) {
    const double base[7] = {-0.45, 0.2, 0.0, 1, 0, 0, 0},
                 grasp[7] = {-0.046, 0.0, 0.15, 1, 0, 0, 0};
    dp_robot_plan_def_init(&rdef);
    memcpy(rdef.world_T_base, base, sizeof base);
    memcpy(rdef.object_T_tool, grasp, sizeof grasp);
    rdef.velocity_scaling = 0.5;
    rdef.time_limit_s = 120; /* a safety net only */
    s = dp_plan_robot(robot, scene, poses, n, &rdef, &traj);
    if (s != DP_OK)
      fail(j, s, "dp_plan_robot");
    else if (dp_trajectory_count(traj) < 2)
      fail(j, s, dp_trajectory_message(traj));
    else {
      if ((s = dp_trajectory_write_json(traj, j->json_file)) != DP_OK) fail(j, s, "write_json");
      if ((s = dp_trajectory_write_csv(traj, j->csv_file)) != DP_OK) fail(j, s, "write_csv");
    }
  } else {
    j->failed = 1;
  }
  free(poses);
  dp_trajectory_destroy(traj);
  dp_path_destroy(path);
  return NULL;
}

/* File `a` and file `b` hold the same bytes (after blanking clocks if asked). */
static void same_bytes(const char *a, const char *b, int clocks) {
  size_t na = 0, nb = 0;
  char *ta = slurp(a, &na), *tb = slurp(b, &nb);
  CHECK(ta != NULL && tb != NULL && na > 100);
  if (ta && tb) {
    if (clocks) {
      na = blank_clock_fields(ta);
      nb = blank_clock_fields(tb);
    }
    if (na != nb || memcmp(ta, tb, na) != 0) {
      ++dp_test_failures;
      fprintf(stderr, "%s and %s differ\n", a, b);
    }
  }
  free(ta);
  free(tb);
}

static void compare(const job *ref, const job *j) {
  CHECK(!j->failed);
  same_bytes(ref->path_file, j->path_file, 1);
  same_bytes(ref->json_file, j->json_file, 0);
  same_bytes(ref->csv_file, j->csv_file, 0);
}

static void cleanup(const job *j) {
  remove(j->path_file);
  remove(j->json_file);
  remove(j->csv_file);
}

int main(void) {
  job runs[2 + THREADS];
  pthread_t t[THREADS];
  int i;
  dp_robot_def rdef;
  const char *rest_names[] = {"LARM_JOINT1", "LARM_JOINT2"};
  const double rest_values[] = {-0.01, -1.57};
  memset(runs, 0, sizeof runs);
  for (i = 0; i < 2 + THREADS; ++i) runs[i].index = i;
  dp_robot_def_init(&rdef);
  rdef.base_link = "WAIST";
  rdef.tip_link = "RARM_JOINT5_Link";
  rdef.rest_joint_names = rest_names;
  rdef.rest_joint_values = rest_values;
  rdef.rest_joint_count = 2;
  CHECK_STATUS(dp_demo_load_csv(SRC "examples/scenes/l_insertion/demo.csv", &demo), DP_OK);
  CHECK_STATUS(dp_scene_load(SRC "examples/scenes/l_insertion/scene.json", &scene), DP_OK);
  CHECK_STATUS(dp_robot_load_urdf(SRC "examples/robots/nextage_like.urdf", &rdef, &robot), DP_OK);
  if (!demo || !scene || !robot) return dp_test_finish("capi_determinism");

  /* Two runs one after the other, then four at once. */
  plan_and_write(&runs[0]);
  CHECK(!runs[0].failed);
  plan_and_write(&runs[1]);
  compare(&runs[0], &runs[1]);
  for (i = 0; i < THREADS; ++i)
    CHECK(pthread_create(&t[i], NULL, plan_and_write, &runs[2 + i]) == 0);
  for (i = 0; i < THREADS; ++i) pthread_join(t[i], NULL);
  for (i = 0; i < THREADS; ++i) compare(&runs[0], &runs[2 + i]);
  {
    /* The blanking hides only the clocks: the path file without them is still long. */
    size_t n = 0;
    char *text = slurp(runs[0].path_file, &n);
    CHECK(text && strstr(text, "\"poses\"") && strstr(text, "\"validity_checks\""));
    free(text);
  }
  if (!dp_test_failures) /* else kept, to see the difference */
    for (i = 0; i < 2 + THREADS; ++i) cleanup(&runs[i]);
  dp_robot_destroy(robot);
  dp_scene_destroy(scene);
  dp_demo_destroy(demo);
  return dp_test_finish("capi_determinism");
}
