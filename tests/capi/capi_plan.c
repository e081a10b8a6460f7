/* C API: object planning on the project's L insertion scene with its demonstration.
 * Every returned pose and every edge (at the validator's resolution, by our own slerp)
 * is re-checked with dp_scene_check_pose; a fixed seed with budgets counted in checks
 * gives the same path bit for bit; bad inputs get their statuses; should_stop cancels;
 * the path file is written. */
#include <float.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>

#include "check.h"

#define SCENES DEMOPLAN_SOURCE_DIR "/examples/scenes/"
#define DEG (3.14159265358979323846 / 180.0)

/* Pose between a and b at fraction t: linear position, slerp rotation (shorter arc). */
static void interpolate(const double *a, const double *b, double t, double out[7]) {
  double qb[4], dot = 0, theta, s, wa, wb, n = 0;
  int k;
  for (k = 0; k < 4; ++k) dot += a[3 + k] * b[3 + k];
  for (k = 0; k < 4; ++k) qb[k] = dot < 0 ? -b[3 + k] : b[3 + k];
  dot = fabs(dot);
  if (dot > 1) dot = 1;
  theta = acos(dot);
  s = sin(theta);
  if (s < 1e-12) {
    wa = 1 - t;
    wb = t;
  } else {
    wa = sin((1 - t) * theta) / s;
    wb = sin(t * theta) / s;
  }
  for (k = 0; k < 3; ++k) out[k] = (1 - t) * a[k] + t * b[k];
  for (k = 0; k < 4; ++k) out[3 + k] = wa * a[3 + k] + wb * qb[k];
  for (k = 0; k < 4; ++k) n += out[3 + k] * out[3 + k];
  n = sqrt(n);
  for (k = 0; k < 4; ++k) out[3 + k] /= n;
}

static int colliding(const dp_scene *scene, const double *pose) {
  dp_contact c;
  if (dp_scene_check_pose(scene, pose, &c) != DP_OK) return 1;
  return c.colliding;
}

/* 0 if every pose inside the bounds and free and every edge free when sampled at most
 * step_m and step_rad apart; else 1 + the index of the first bad edge or pose. */
static size_t first_bad(const dp_scene *scene, const double *poses, size_t n, double step_m,
                        double step_rad) {
  double lo[3], hi[3], p[7];
  size_t i;
  int k;
  dp_scene_bounds(scene, lo, hi);
  for (i = 0; i < n; ++i) {
    for (k = 0; k < 3; ++k)
      if (poses[7 * i + k] < lo[k] || poses[7 * i + k] > hi[k]) return i + 1;
    if (colliding(scene, &poses[7 * i])) return i + 1;
  }
  for (i = 0; i + 1 < n; ++i) {
    const double *a = &poses[7 * i], *b = &poses[7 * i + 7];
    double dt = 0, dot = 0, angle;
    int steps, s;
    for (k = 0; k < 3; ++k) dt += (b[k] - a[k]) * (b[k] - a[k]);
    dt = sqrt(dt);
    for (k = 0; k < 4; ++k) dot += a[3 + k] * b[3 + k];
    angle = 2 * acos(fabs(dot) > 1 ? 1 : fabs(dot));
    steps = (int)ceil(dt / step_m);
    if ((int)ceil(angle / step_rad) > steps) steps = (int)ceil(angle / step_rad);
    if (steps < 1) steps = 1;
    for (s = 1; s < steps; ++s) {
      interpolate(a, b, (double)s / steps, p);
      if (colliding(scene, p)) return i + 1;
    }
  }
  return 0;
}

static size_t path_poses(const dp_path *path, double **out) {
  size_t n = 0;
  CHECK_STATUS(dp_path_poses(path, NULL, 0, &n), DP_OK);
  *out = malloc(7 * (n ? n : 1) * sizeof(double));
  CHECK_STATUS(dp_path_poses(path, *out, n, &n), DP_OK);
  return n;
}

static void test_planners(void) {
  size_t i, n = dp_planner_count();
  int found = 0;
  CHECK(n >= 10);
  CHECK(strcmp(dp_planner_name(0), "DDRRTConnect") == 0);
  for (i = 0; i < n; ++i) {
    const char *name = dp_planner_name(i);
    found += !strcmp(name, "RRTConnect") + !strcmp(name, "BiTRRT") + !strcmp(name, "KPIECE1") +
             !strcmp(name, "LBKPIECE1") + !strcmp(name, "PRM") + !strcmp(name, "LazyPRM") +
             !strcmp(name, "RRT") + !strcmp(name, "EST") + !strcmp(name, "STRIDE");
  }
  CHECK(found == 9);
  CHECK(dp_planner_name(n) == NULL);
  CHECK(strcmp(dp_plan_status_name(DP_PLAN_SOLVED), "solved") == 0);
  CHECK(strcmp(dp_plan_status_name(DP_PLAN_CANCELLED), "cancelled") == 0);
  CHECK(dp_plan_status_name(4) == NULL);
}

static void test_defaults(void) {
  dp_plan_def def;
  dp_plan_def_init(&def);
  CHECK(def.struct_size == sizeof def);
  CHECK(strcmp(def.planner, "DDRRTConnect") == 0);
  CHECK(def.seed == 1);
  CHECK_NEAR(def.segment_time, 5.0, 0);
  CHECK_NEAR(def.budget_growth, 2.0, 0);
  CHECK_NEAR(def.split_try_time, 0.0, 0);
  CHECK(def.subdivide == 1 && def.max_candidates == 10);
  CHECK_NEAR(def.max_step_m, 0.0, 0);
  CHECK_NEAR(def.max_step_rad, 0.0, 0);
  CHECK_NEAR(def.resolution, 1e-4, 0);
  CHECK_NEAR(def.clearance_margin, 1e-4, 0);
  CHECK(def.max_checks == 0);
  CHECK(def.postprocess == 1 && def.should_stop == NULL && def.rank == NULL);
  dp_plan_def_init(NULL);
  CHECK(dp_path_status(NULL) == -1);
  CHECK(strcmp(dp_path_message(NULL), "") == 0);
  CHECK(dp_path_validity_checks(NULL) == 0);
  dp_path_destroy(NULL);
}

static dp_plan_def reproducible_def(uint64_t seed) {
  dp_plan_def def;
  dp_plan_def_init(&def);
  def.seed = seed;
  def.checks_per_second = 1e5; /* budgets in collision checks: same path on any machine */
  def.time_limit = 60;         /* a safety net only */
  return def;
}

static int progress_calls = 0;
static void on_progress(uint32_t attempts, uint32_t inserted, double elapsed, void *user) {
  (void)inserted;
  (void)user;
  CHECK(attempts == (uint32_t)progress_calls + 1);
  CHECK(elapsed >= 0);
  ++progress_calls;
}

static void test_guided(const dp_scene *scene, const dp_demo *demo) {
  dp_plan_def def = reproducible_def(3);
  dp_path *a = NULL, *b = NULL, *c = NULL;
  double *pa = NULL, *pb = NULL, *pc = NULL, start[7], goal[7];
  size_t na, nb, nc, n, k;
  uint64_t used[64], cands[64];
  dp_path_segment segs[64];

  def.progress = on_progress;
  CHECK_STATUS(dp_plan_object(scene, demo, &def, &a), DP_OK);
  CHECK(a != NULL);
  if (!a) return;
  printf("guided L: %s in %.1f ms, %llu checks\n", dp_path_message(a), 1e3 * dp_path_total_time(a),
         (unsigned long long)dp_path_validity_checks(a));
  CHECK(dp_path_status(a) == DP_PLAN_SOLVED);
  CHECK(progress_calls >= 1);
  CHECK(strcmp(dp_path_planner(a), "DDRRTConnect") == 0);
  CHECK(dp_path_seed(a) == 3);
  CHECK(dp_path_validity_checks(a) > 0);
  na = path_poses(a, &pa);
  CHECK(na >= 2);
  dp_scene_start(scene, start);
  dp_scene_goal(scene, goal);
  for (k = 0; k < 7; ++k) {
    CHECK_NEAR(pa[k], start[k], 1e-12);
    CHECK_NEAR(pa[7 * (na - 1) + k], goal[k], 1e-12);
  }
  CHECK(first_bad(scene, pa, na, 0.5e-3, 0.5 * DEG) == 0);
  {
    /* The certificate: the default resolution, the L's radius, a positive clearance. */
    dp_path_certificate cert;
    CHECK_STATUS(dp_path_get_certificate(a, &cert), DP_OK);
    CHECK_NEAR(cert.resolution, 1e-4, 0);
    CHECK(cert.part_radius > 0.05 && cert.part_radius < 0.2);
    CHECK(cert.min_clearance >= 0 && cert.min_clearance < 0.01);
    CHECK_NEAR(cert.clearance_step, 1e-3, 1e-15);
    CHECK_STATUS(dp_path_get_certificate(NULL, &cert), DP_ERR_NULL_POINTER);
    CHECK_STATUS(dp_path_get_certificate(a, NULL), DP_ERR_NULL_POINTER);
    printf("certificate: resolution %.3f mm, R %.1f mm, min clearance %.3f mm\n",
           1e3 * cert.resolution, 1e3 * cert.part_radius, 1e3 * cert.min_clearance);
  }
  free(pb);
  n = 0;
  CHECK_STATUS(dp_path_raw_poses(a, NULL, 0, &n), DP_OK);
  pb = malloc(7 * n * sizeof(double));
  CHECK_STATUS(dp_path_raw_poses(a, pb, n, &n), DP_OK);
  CHECK(first_bad(scene, pb, n, 0.5e-3, 0.5 * DEG) == 0);
  free(pb);
  pb = NULL;

  /* Key poses and segments. */
  CHECK_STATUS(dp_path_candidates(a, cands, 64, &n), DP_OK);
  CHECK(n >= 1 && n <= 10);
  CHECK_STATUS(dp_path_used_keyposes(a, used, 64, &n), DP_OK);
  for (k = 0; k + 1 < n; ++k) CHECK(used[k] < used[k + 1]); /* demonstration order */
  CHECK_STATUS(dp_path_segments(a, segs, 64, &k), DP_OK);
  CHECK(k == n + 1);
  CHECK(segs[0].from == DP_WAYPOINT_START && segs[k - 1].to == DP_WAYPOINT_GOAL);
  if (n > 0) CHECK(segs[0].to == (int64_t)used[0]);
  for (n = 0; n < k; ++n) CHECK(segs[n].solved == 1 && segs[n].planner && segs[n].attempts >= 1);
  CHECK_STATUS(dp_path_segments(a, segs, 0, &n), DP_ERR_BUFFER_TOO_SMALL);
  CHECK(n == k);
  CHECK_STATUS(dp_path_poses(a, pa, na - 1, &n), DP_ERR_BUFFER_TOO_SMALL);
  CHECK_STATUS(dp_path_poses(a, pa, na, NULL), DP_ERR_NULL_POINTER);
  CHECK_STATUS(dp_path_replaced(a, NULL, 0, &n), DP_OK);

  /* Same seed, same path; another seed, another path. */
  def.progress = NULL;
  CHECK_STATUS(dp_plan_object(scene, demo, &def, &b), DP_OK);
  def.seed = 4;
  CHECK_STATUS(dp_plan_object(scene, demo, &def, &c), DP_OK);
  nb = path_poses(b, &pb);
  nc = path_poses(c, &pc);
  CHECK(na == nb && memcmp(pa, pb, 7 * na * sizeof(double)) == 0);
  CHECK(dp_path_validity_checks(a) == dp_path_validity_checks(b));
  CHECK(dp_path_status(c) == DP_PLAN_SOLVED);
  CHECK(nc != na || memcmp(pa, pc, 7 * na * sizeof(double)) != 0);
  CHECK(first_bad(scene, pc, nc, 0.5e-3, 0.5 * DEG) == 0);

  /* The path file. */
  {
    const char *file = "capi_plan_path.json";
    char text[64] = {0};
    FILE *f;
    CHECK_STATUS(dp_path_write_json(a, file), DP_OK);
    f = fopen(file, "rb");
    CHECK(f != NULL);
    if (f) {
      CHECK(fread(text, 1, sizeof text - 1, f) > 0);
      fclose(f);
      CHECK(strstr(text, "\"format\"") != NULL || strstr(text, "demoplan.path") != NULL);
    }
    CHECK_STATUS(dp_path_write_json(a, "/nonexistent-dir/x.json"), DP_ERR_IO);
    CHECK_MESSAGE("nonexistent-dir");
    CHECK_STATUS(dp_path_write_json(NULL, file), DP_ERR_NULL_POINTER);
    remove(file);
  }
  free(pa);
  free(pb);
  free(pc);
  dp_path_destroy(a);
  dp_path_destroy(b);
  dp_path_destroy(c);
}

/* Says stop from its stop_at-th call on, counting its calls. */
static int calls = 0, stop_at = 0;
static int stop_at_call(void *user) {
  (void)user;
  return ++calls >= stop_at;
}

/* No timing is asserted (bench_limits measures the overshoot): a limit shows in the
 * outcome, should_stop in how many times it was called. */
static void test_limits(const dp_scene *scene) {
  dp_plan_def def;
  dp_path *p = NULL;
  size_t n = 1;

  /* Unguided, the L insertion is not solved within 0.2 s: the limit ends the call. */
  dp_plan_def_init(&def);
  def.time_limit = 0.2;
  CHECK_STATUS(dp_plan_object(scene, NULL, &def, &p), DP_OK);
  CHECK(dp_path_status(p) == DP_PLAN_TIMEOUT);
  CHECK(strstr(dp_path_message(p), "time limit") != NULL);
  CHECK_STATUS(dp_path_poses(p, NULL, 0, &n), DP_OK);
  CHECK(n == 0);
  dp_path_destroy(p);
  p = NULL;

  /* should_stop: cancelled at the call that first says so (no call after it). */
  dp_plan_def_init(&def);
  def.time_limit = 20;
  def.should_stop = stop_at_call;
  stop_at = 3;
  calls = 0;
  CHECK_STATUS(dp_plan_object(scene, NULL, &def, &p), DP_OK);
  CHECK(dp_path_status(p) == DP_PLAN_CANCELLED);
  CHECK(calls == 3);
  CHECK(strstr(dp_path_message(p), "cancel") != NULL);
  dp_path_destroy(p);
  p = NULL;

  /* Huge time limits mean "no limit": the seconds-to-clock conversion saturates instead
   * of overflowing (which timed out at once), so only should_stop ends these calls (at
   * its 50th call, far into planning), unless the planner solves it first. */
  {
    const double huge[4] = {1e10, 1e300, DBL_MAX, INFINITY};
    int i;
    for (i = 0; i < 4; ++i) {
      dp_plan_def_init(&def);
      def.time_limit = huge[i];
      def.segment_time = huge[i];
      def.should_stop = stop_at_call;
      stop_at = 50;
      calls = 0;
      CHECK_STATUS(dp_plan_object(scene, NULL, &def, &p), DP_OK);
      CHECK(dp_path_status(p) == DP_PLAN_CANCELLED || dp_path_status(p) == DP_PLAN_SOLVED);
      CHECK(dp_path_status(p) == DP_PLAN_SOLVED || calls == 50);
      dp_path_destroy(p);
      p = NULL;
    }
  }
}

static void load_scene_with(const char *dir, const double *start, dp_scene **out) {
  char path[512];
  dp_mesh *g = NULL, *l = NULL;
  double goal[7], lo[3] = {-0.09, -0.03, -0.005}, hi[3] = {0.14, 0.03, 0.07};
  const double identity[7] = {0, 0, 0, 1, 0, 0, 0};
  snprintf(path, sizeof path, "%s/G.stl", dir);
  CHECK_STATUS(dp_mesh_load(path, NULL, &g), DP_OK);
  snprintf(path, sizeof path, "%s/L.stl", dir);
  CHECK_STATUS(dp_mesh_load(path, NULL, &l), DP_OK);
  CHECK_STATUS(dp_scene_create(NULL, out), DP_OK);
  CHECK_STATUS(dp_scene_add_obstacle(*out, "G", g, identity), DP_OK);
  CHECK_STATUS(dp_scene_set_object(*out, "L", l, NULL), DP_OK);
  memcpy(goal, identity, sizeof goal);
  goal[0] = 0.0625;
  goal[2] = 0.0009;
  CHECK_STATUS(dp_scene_set_start(*out, start), DP_OK);
  CHECK_STATUS(dp_scene_set_goal(*out, goal), DP_OK);
  CHECK_STATUS(dp_scene_set_bounds(*out, lo, hi), DP_OK);
  dp_mesh_destroy(g);
  dp_mesh_destroy(l);
}

static void test_bad_input(const dp_scene *scene, const dp_demo *demo) {
  dp_plan_def def;
  dp_path *p = (dp_path *)1;
  dp_scene *s = NULL;
  dp_demo *d = NULL;
  double start[7] = {0.044, 0, 0.04, 1, 0, 0, 0}, poses[14], times[2] = {0, 1};
  dp_rank_def rank;
  int k;

  CHECK_STATUS(dp_plan_object(NULL, demo, NULL, &p), DP_ERR_NULL_POINTER);
  CHECK(p == NULL);
  CHECK_STATUS(dp_plan_object(scene, demo, NULL, NULL), DP_ERR_NULL_POINTER);

  dp_plan_def_init(&def);
  def.time_limit = 0;
  CHECK_STATUS(dp_plan_object(scene, demo, &def, &p), DP_ERR_OUT_OF_RANGE);
  CHECK_MESSAGE("time_limit");
  def.time_limit = -1;
  CHECK_STATUS(dp_plan_object(scene, demo, &def, &p), DP_ERR_OUT_OF_RANGE);
  dp_plan_def_init(&def);
  def.segment_time = 0;
  CHECK_STATUS(dp_plan_object(scene, demo, &def, &p), DP_ERR_OUT_OF_RANGE);
  CHECK_MESSAGE("segment_time");
  dp_plan_def_init(&def);
  def.time_limit = NAN;
  CHECK_STATUS(dp_plan_object(scene, demo, &def, &p), DP_ERR_NOT_FINITE);
  dp_plan_def_init(&def);
  def.max_step_m = -1;
  CHECK_STATUS(dp_plan_object(scene, demo, &def, &p), DP_ERR_OUT_OF_RANGE);
  CHECK_MESSAGE("max_step_m");
  dp_plan_def_init(&def);
  def.resolution = 0;
  CHECK_STATUS(dp_plan_object(scene, demo, &def, &p), DP_ERR_OUT_OF_RANGE);
  CHECK_MESSAGE("resolution");
  dp_plan_def_init(&def);
  CHECK(def.local_moves == 1);
  def.local_moves = 2;
  CHECK_STATUS(dp_plan_object(scene, demo, &def, &p), DP_ERR_OUT_OF_RANGE);
  CHECK_MESSAGE("local_moves");
  dp_plan_def_init(&def);
  def.clearance_margin = -1e-3;
  CHECK_STATUS(dp_plan_object(scene, demo, &def, &p), DP_ERR_OUT_OF_RANGE);
  CHECK_MESSAGE("clearance_margin");
  dp_plan_def_init(&def);
  def.planner = "NoSuchPlanner";
  CHECK_STATUS(dp_plan_object(scene, demo, &def, &p), DP_ERR_UNKNOWN_NAME);
  CHECK_MESSAGE("NoSuchPlanner");
  CHECK_MESSAGE("RRTConnect"); /* the known names are listed */
  dp_plan_def_init(&def);
  def.struct_size = 3;
  CHECK_STATUS(dp_plan_object(scene, demo, &def, &p), DP_ERR_BAD_STRUCT_SIZE);
  dp_plan_def_init(&def);
  def.split_try_time = -0.001;
  CHECK_STATUS(dp_plan_object(scene, demo, &def, &p), DP_ERR_OUT_OF_RANGE);
  CHECK_MESSAGE("split_try_time");
  /* A caller built before split_try_time was appended passes the shorter struct: the
   * field it does not know keeps its default (the garbage here is never read). */
  dp_plan_def_init(&def);
  def.struct_size = (uint32_t)offsetof(dp_plan_def, split_try_time);
  def.split_try_time = -5;
  def.time_limit = 10;
  CHECK_STATUS(dp_plan_object(scene, demo, &def, &p), DP_OK);
  CHECK(p != NULL && dp_path_status(p) == DP_PLAN_SOLVED);
  dp_path_destroy(p);
  p = NULL;
  dp_plan_def_init(&def);
  dp_rank_def_init(&rank);
  rank.degree = 0;
  rank.fit = DP_FIT_POLYNOMIAL;
  def.rank = &rank;
  CHECK_STATUS(dp_plan_object(scene, demo, &def, &p), DP_ERR_OUT_OF_RANGE);
  CHECK(p == NULL);

  /* A scene being edited (it has no object yet): not committed. */
  CHECK_STATUS(dp_scene_create(NULL, &s), DP_OK);
  CHECK_STATUS(dp_plan_object(s, NULL, NULL, &p), DP_ERR_INVALID_STATE);
  CHECK_MESSAGE("not committed");
  dp_scene_destroy(s);
  s = NULL;

  /* Start in collision (the foot in G's base), start out of bounds. */
  start[0] = 0.0625;
  start[2] = -0.001;
  load_scene_with(SCENES "l_insertion", start, &s);
  CHECK_STATUS(dp_scene_commit(s), DP_OK);
  CHECK_STATUS(dp_plan_object(s, demo, NULL, &p), DP_ERR_IN_COLLISION);
  CHECK_MESSAGE("start");
  dp_scene_destroy(s);
  s = NULL;
  start[0] = 0.5;
  start[2] = 0.04;
  load_scene_with(SCENES "l_insertion", start, &s);
  CHECK_STATUS(dp_scene_commit(s), DP_OK);
  CHECK_STATUS(dp_plan_object(s, NULL, NULL, &p), DP_ERR_OUT_OF_BOUNDS);
  CHECK_MESSAGE("start");
  dp_scene_destroy(s);
  s = NULL;

  /* A demonstration none of whose poses lies in the scene (here: in millimetres). */
  for (k = 0; k < 2; ++k) {
    poses[7 * k + 0] = 44.0 + k;
    poses[7 * k + 1] = 0;
    poses[7 * k + 2] = 40.0;
    poses[7 * k + 3] = 1;
    poses[7 * k + 4] = poses[7 * k + 5] = poses[7 * k + 6] = 0;
  }
  CHECK_STATUS(dp_demo_from_poses(poses, times, 2, &d), DP_OK);
  CHECK_STATUS(dp_plan_object(scene, d, NULL, &p), DP_ERR_OUT_OF_BOUNDS);
  CHECK_MESSAGE("demo");
  dp_demo_destroy(d);
  d = NULL;

  /* Every candidate deep in collision with no free pose near it: reported as skipped, and
   * planning goes on (unguided recovery rounds) until the work limit: timeout, never a
   * premature "infeasible". */
  for (k = 0; k < 2; ++k) {
    poses[7 * k + 0] = 0.06 + 0.001 * k;
    poses[7 * k + 2] = -0.004;
  }
  CHECK_STATUS(dp_demo_from_poses(poses, times, 2, &d), DP_OK);
  dp_plan_def_init(&def);
  def.free_pose_radius = 0.001;
  def.segment_time = 0.05;
  def.checks_per_second = 1e5;
  def.max_checks = 30000;
  def.rank = &rank;
  dp_rank_def_init(&rank);
  rank.coordinate = DP_COORD_X;
  rank.fit = DP_FIT_POLYNOMIAL;
  rank.degree = 1;
  CHECK_STATUS(dp_plan_object(scene, d, &def, &p), DP_OK);
  CHECK(dp_path_status(p) == DP_PLAN_TIMEOUT || dp_path_status(p) == DP_PLAN_SOLVED);
  if (dp_path_status(p) == DP_PLAN_TIMEOUT) CHECK(strstr(dp_path_message(p), "work limit") != NULL);
  printf("every candidate colliding: %s\n", dp_path_message(p));
  dp_path_destroy(p);
  dp_demo_destroy(d);
}

int main(void) {
  dp_scene *scene = NULL;
  dp_demo *demo = NULL;
  test_planners();
  test_defaults();
  CHECK_STATUS(dp_scene_load(SCENES "l_insertion/scene.json", &scene), DP_OK);
  CHECK_STATUS(dp_demo_load_csv(SCENES "l_insertion/demo.csv", &demo), DP_OK);
  if (scene && demo) {
    test_guided(scene, demo);
    test_limits(scene);
    test_bad_input(scene, demo);
  }
  dp_demo_destroy(demo);
  dp_scene_destroy(scene);
  return dp_test_finish("capi_plan");
}
