/* The header's thread rules, called from 8 threads (issue 15): each thread makes its own
 * handles and ranks a demonstration, checks scene poses, plans the object (budgets in
 * collision checks, fixed seed), solves IK and detects markers in a shipped image; every
 * result must equal the single-threaded one byte for byte. Then the shared-object rules:
 * one committed scene, demonstration, ranking and robot used by 8 threads at once, and
 * dp_last_error kept per thread. Runs in the normal suite and under TSan (make test-tsan). */
#include <pthread.h>
#include <stdint.h>
#include <stdlib.h>

#include "check.h"

#define THREADS 8
#define SRC DEMOPLAN_SOURCE_DIR "/"
#define DEMO_CSV SRC "examples/scenes/l_insertion/demo.csv"
#define SCENE_JSON SRC "examples/scenes/l_insertion/scene.json"
#define URDF SRC "examples/robots/ur5e_like.urdf"
#define FRAME SRC "examples/recordings/l_insertion/camera0/frame_0000.jpg"
#define WARNING_SCENE "capi_threads_warning_scene.json"

/* Every number a thread computed, appended in a fixed order: compared with memcmp. */
typedef struct {
  double *v;
  size_t n, cap;
  int failed; /* a call failed (its check already printed) */
  /* What the reference must have done for the comparison to mean something. */
  int plan_status, ik_solved, markers;
} results;

static void put(results *r, double x) {
  if (r->n == r->cap) {
    size_t cap = r->cap ? 2 * r->cap : 1024;
    double *v = realloc(r->v, cap * sizeof *v);
    if (!v) {
      r->failed = 1;
      return;
    }
    r->v = v;
    r->cap = cap;
  }
  r->v[r->n++] = x;
}

/* A call made from a worker thread: the check macros are not thread-safe, so a failure
 * is recorded in the thread's results and reported by the main thread. */
static int ok(results *r, dp_status s, const char *what) {
  if (s == DP_OK) return 1;
  fprintf(stderr, "%s: %s: %s\n", what, dp_status_string(s), dp_last_error());
  r->failed = 1;
  return 0;
}

/* The shared objects of the second part (NULL in the first: each thread loads its own). */
typedef struct {
  const dp_demo *demo;
  const dp_scene *scene;
  const dp_robot *robot;
} shared;

static void rank_part(results *r, const dp_demo *demo) {
  dp_rank_def def;
  dp_ranking *ranking = NULL;
  dp_keypose *keys;
  size_t n = 0, i, k;
  dp_rank_def_init(&def);
  def.fit = DP_FIT_SPLINE;
  if (!ok(r, dp_demo_rank(demo, &def, &ranking), "dp_demo_rank")) return;
  dp_ranking_keyposes(ranking, NULL, 0, &n);
  keys = malloc((n + 1) * sizeof *keys);
  if (keys && ok(r, dp_ranking_keyposes(ranking, keys, n, &n), "dp_ranking_keyposes"))
    for (i = 0; i < n; ++i) {
      put(r, (double)keys[i].index);
      put(r, keys[i].derivative);
      for (k = 0; k < 7; ++k) put(r, keys[i].pose[k]);
    }
  free(keys);
  dp_ranking_destroy(ranking);
}

static void scene_part(results *r, const dp_scene *scene, const dp_demo *demo) {
  size_t n = dp_demo_count(demo), i;
  for (i = 0; i < n; i += 7) {
    double pose[7];
    dp_contact c;
    if (!ok(r, dp_demo_pose(demo, i, pose, NULL), "dp_demo_pose")) return;
    if (!ok(r, dp_scene_distance(scene, pose, &c), "dp_scene_distance")) return;
    put(r, c.colliding);
    put(r, c.obstacle_index);
    put(r, c.distance);
  }
}

static void plan_part(results *r, const dp_scene *scene, const dp_demo *demo) {
  dp_plan_def def;
  dp_path *path = NULL;
  size_t n = 0, i;
  double *poses;
  dp_plan_def_init(&def);
  def.seed = 5;
  def.checks_per_second = 1e5; /* budgets in collision checks: the same path on any machine */
  def.time_limit = 120;        /* a safety net only, never reached */
  if (!ok(r, dp_plan_object(scene, demo, &def, &path), "dp_plan_object")) return;
  r->plan_status = dp_path_status(path);
  put(r, dp_path_status(path));
  put(r, (double)dp_path_validity_checks(path));
  dp_path_poses(path, NULL, 0, &n);
  poses = malloc((7 * n + 1) * sizeof *poses);
  if (poses && ok(r, dp_path_poses(path, poses, n, &n), "dp_path_poses"))
    for (i = 0; i < 7 * n; ++i) put(r, poses[i]);
  free(poses);
  dp_path_destroy(path);
}

static void ik_part(results *r, const dp_robot *robot) {
  size_t dof = dp_robot_dof(robot), j;
  int k;
  dp_ik_def def;
  dp_ik_def_init(&def);
  def.random_seed = 7;
  for (k = 0; k < 10 && dof == 6; ++k) {
    double q0[6], seed[6] = {0, -1.2, 1.2, -1.0, -1.5, 0}, q[6], pose[7];
    dp_ik_result res;
    for (j = 0; j < 6; ++j) q0[j] = 0.3 * sin(1.7 * (double)k + (double)j) + seed[j];
    if (!ok(r, dp_robot_fk(robot, q0, 6, pose), "dp_robot_fk")) return;
    pose[0] += 0.01 * k; /* a pose near, not at, the seed's */
    if (!ok(r, dp_robot_ik(robot, pose, seed, 6, &def, q, &res), "dp_robot_ik")) return;
    r->ik_solved += res.solved;
    put(r, res.solved);
    put(r, res.attempts);
    for (j = 0; j < 6; ++j) put(r, q[j]);
  }
}

static void detect_part(results *r) {
  dp_detect_def def;
  dp_marker m[32];
  size_t n = 0, i, k;
  dp_detect_def_init(&def);
  def.dictionary = "DICT_5X5_100";
  if (!ok(r, dp_detect_markers_file(FRAME, &def, m, 32, &n), "dp_detect_markers_file")) return;
  r->markers = (int)n;
  put(r, (double)n);
  for (i = 0; i < n; ++i) {
    put(r, m[i].id);
    for (k = 0; k < 8; ++k) put(r, m[i].corners[k]);
  }
}

/* One thread's whole job: with s == NULL on handles of its own. */
static results run(const shared *s) {
  results r = {NULL, 0, 0, 0, -1, 0, 0};
  dp_demo *demo = NULL;
  dp_scene *scene = NULL;
  dp_robot *robot = NULL;
  const dp_demo *d = s ? s->demo : NULL;
  const dp_scene *sc = s ? s->scene : NULL;
  const dp_robot *rb = s ? s->robot : NULL;
  if (!s) {
    dp_robot_def def;
    dp_robot_def_init(&def);
    def.base_link = "base";
    def.tip_link = "tool0";
    if (ok(&r, dp_demo_load_csv(DEMO_CSV, &demo), "dp_demo_load_csv")) d = demo;
    if (ok(&r, dp_scene_load(SCENE_JSON, &scene), "dp_scene_load")) sc = scene;
    if (ok(&r, dp_robot_load_urdf(URDF, &def, &robot), "dp_robot_load_urdf")) rb = robot;
  }
  if (d && sc && rb) {
    rank_part(&r, d);
    scene_part(&r, sc, d);
    plan_part(&r, sc, d);
    ik_part(&r, rb);
    detect_part(&r);
  }
  dp_robot_destroy(robot);
  dp_scene_destroy(scene);
  dp_demo_destroy(demo);
  return r;
}

typedef struct {
  const shared *s;
  results r;
} job;

static void *thread_main(void *arg) {
  job *j = arg;
  j->r = run(j->s);
  return NULL;
}

/* Runs `run` on THREADS threads at once and compares each result with `ref`. */
static void run_threads(const shared *s, const results *ref, const char *what) {
  pthread_t t[THREADS];
  job jobs[THREADS];
  int i, started[THREADS];
  for (i = 0; i < THREADS; ++i) {
    jobs[i].s = s;
    started[i] = pthread_create(&t[i], NULL, thread_main, &jobs[i]) == 0;
    CHECK(started[i]);
  }
  for (i = 0; i < THREADS; ++i) {
    if (!started[i]) continue;
    pthread_join(t[i], NULL);
    CHECK(!jobs[i].r.failed);
    CHECK(jobs[i].r.n == ref->n);
    if (jobs[i].r.n == ref->n && memcmp(jobs[i].r.v, ref->v, ref->n * sizeof(double)) != 0) {
      ++dp_test_failures;
      fprintf(stderr, "%s: thread %d's results differ from the single-threaded ones\n", what, i);
    }
    free(jobs[i].r.v);
  }
}

/* The log sink may be called from any thread that calls into demoplan (the header's
 * rule): it counts under a lock, and the threads swap it while the others log. */
static pthread_mutex_t log_lock = PTHREAD_MUTEX_INITIALIZER;
static long log_messages = 0;
static void count_log(int32_t level, const char *message, void *user) {
  (void)level;
  (void)user;
  if (!message) return;
  pthread_mutex_lock(&log_lock);
  ++log_messages;
  pthread_mutex_unlock(&log_lock);
}

/* dp_last_error is per thread: each thread fails in its own way and reads its own message,
 * while the others fail too. */
static void *error_main(void *arg) {
  intptr_t i = (intptr_t)arg;
  char file[64];
  dp_demo *demo = NULL;
  int k;
  snprintf(file, sizeof file, "capi_threads_missing_%d.csv", (int)i);
  for (k = 0; k < 200; ++k) {
    if (dp_demo_load_csv(file, &demo) != DP_ERR_IO || !strstr(dp_last_error(), file))
      return (void *)1;
    if (k % 50 == 0 && dp_set_log_callback(count_log, NULL, DP_LOG_DEBUG) != DP_OK)
      return (void *)1;
  }
  {
    /* A scene with an unknown key loads with a warning, logged on this thread. */
    dp_scene *scene = NULL;
    if (dp_scene_load(WARNING_SCENE, &scene) != DP_OK) return (void *)1;
    dp_scene_destroy(scene);
  }
  return NULL;
}

static void test_errors_per_thread(void) {
  pthread_t t[THREADS];
  intptr_t i;
  write_text(WARNING_SCENE,
             "{\"obstacles\": [{\"name\": \"G\", \"mesh\": \"" SRC
             "examples/scenes/l_insertion/G.stl\","
             " \"pose\": {\"xyz\": [0, 0, 0], \"quat_wxyz\": [1, 0, 0, 0]}}],"
             " \"object\": {\"name\": \"L\", \"mesh\": \"" SRC
             "examples/scenes/l_insertion/L.stl\"},"
             " \"start\": {\"xyz\": [0.044, 0, 0.04], \"quat_wxyz\": [1, 0, 0, 0]},"
             " \"goal\": {\"xyz\": [0.0625, 0, 0.0009], \"quat_wxyz\": [1, 0, 0, 0]},"
             " \"bounds\": {\"min\": [-0.09, -0.03, -0.005], \"max\": [0.14, 0.03, 0.07]},"
             " \"unknown_key_for_a_warning\": 1}\n");
  for (i = 0; i < THREADS; ++i) CHECK(pthread_create(&t[i], NULL, error_main, (void *)i) == 0);
  for (i = 0; i < THREADS; ++i) {
    void *bad = NULL;
    pthread_join(t[i], &bad);
    CHECK(bad == NULL);
  }
  remove(WARNING_SCENE);
}

int main(void) {
  results ref;
  long logged;
  CHECK_STATUS(dp_set_log_callback(count_log, NULL, DP_LOG_DEBUG), DP_OK);
  ref = run(NULL); /* single-threaded, on its own handles */
  CHECK(!ref.failed);
  CHECK(ref.plan_status == DP_PLAN_SOLVED);
  CHECK(ref.ik_solved == 10);
  CHECK(ref.markers >= 4);
  printf("reference: %zu numbers, plan status %d, %d of 10 IK solved, %d markers\n", ref.n,
         ref.plan_status, ref.ik_solved, ref.markers);
  run_threads(NULL, &ref, "separate handles");
  {
    /* The immutable objects shared: one committed scene, demonstration and robot. */
    shared s = {NULL, NULL, NULL};
    dp_demo *demo = NULL;
    dp_scene *scene = NULL;
    dp_robot *robot = NULL;
    dp_robot_def def;
    dp_robot_def_init(&def);
    def.base_link = "base";
    def.tip_link = "tool0";
    CHECK_STATUS(dp_demo_load_csv(DEMO_CSV, &demo), DP_OK);
    CHECK_STATUS(dp_scene_load(SCENE_JSON, &scene), DP_OK);
    CHECK_STATUS(dp_robot_load_urdf(URDF, &def, &robot), DP_OK);
    s.demo = demo;
    s.scene = scene;
    s.robot = robot;
    if (demo && scene && robot) run_threads(&s, &ref, "shared handles");
    dp_robot_destroy(robot);
    dp_scene_destroy(scene);
    dp_demo_destroy(demo);
  }
  test_errors_per_thread();
  pthread_mutex_lock(&log_lock);
  logged = log_messages;
  pthread_mutex_unlock(&log_lock);
  printf("log messages: %ld\n", logged);
  CHECK(logged >= THREADS); /* at least each thread's warning */
  dp_set_log_callback(NULL, NULL, DP_LOG_ERROR);
  free(ref.v);
  return dp_test_finish("capi_threads");
}
