/* C API: dp_path_load_json reads back what dp_path_write_json wrote. The L insertion is
 * planned (budgets in collision checks: the same path every run), written, loaded, and
 * every accessor of the loaded path must return exactly what the planned one returns;
 * the loaded path written and loaded again too. Then a small hand-made file with only
 * the required keys, and every kind of bad file with its status and message. */
#include <stdint.h>
#include <stdlib.h>

#include "check.h"

#define L_DIR DEMOPLAN_SOURCE_DIR "/examples/scenes/l_insertion/"

/* dp_path_poses or dp_path_raw_poses. */
typedef dp_status (*doubles_fn)(const dp_path *, double *, size_t, size_t *);

/* Copies the poses into a new malloc'ed array; returns their count. */
static size_t poses_of(const dp_path *p, doubles_fn fn, double **out) {
  size_t n = 0;
  CHECK_STATUS(fn(p, NULL, 0, &n), DP_OK);
  *out = (double *)malloc((n ? n : 1) * 7 * sizeof(double));
  CHECK_STATUS(fn(p, *out, n, &n), DP_OK);
  return n;
}

/* Pose numbers equal within tol (0: bit for bit). */
static void same_numbers(const double *a, const double *b, size_t n, double tol) {
  size_t i;
  double worst = 0;
  if (tol == 0) {
    CHECK(memcmp(a, b, n * sizeof(double)) == 0);
    return;
  }
  for (i = 0; i < n; ++i)
    if (fabs(a[i] - b[i]) > worst) worst = fabs(a[i] - b[i]);
  CHECK(worst <= tol);
}

static void same_poses(const dp_path *a, const dp_path *b, doubles_fn fn, double tol) {
  double *pa = NULL, *pb = NULL;
  size_t na = poses_of(a, fn, &pa), nb = poses_of(b, fn, &pb);
  CHECK(na == nb);
  if (na == nb) same_numbers(pa, pb, 7 * na, tol);
  free(pa);
  free(pb);
}

static void same_indices(const dp_path *a, const dp_path *b,
                         dp_status (*fn)(const dp_path *, uint64_t *, size_t, size_t *)) {
  uint64_t ia[512], ib[512];
  size_t na = 0, nb = 0, i;
  CHECK_STATUS(fn(a, ia, 512, &na), DP_OK);
  CHECK_STATUS(fn(b, ib, 512, &nb), DP_OK);
  CHECK(na == nb);
  for (i = 0; i < na && i < nb; ++i) CHECK(ia[i] == ib[i]);
}

/* Every dp_path_* accessor of b returns what a's returns, doubles bit for bit except
 * pose numbers, which may differ by pose_tol. */
static void same_path(const dp_path *a, const dp_path *b, double pose_tol) {
  dp_path_segment sa[256], sb[256];
  dp_replaced_keypose ra[64], rb[64];
  size_t na = 0, nb = 0, i;
  CHECK(dp_path_status(a) == dp_path_status(b));
  CHECK(strcmp(dp_path_message(a), dp_path_message(b)) == 0);
  CHECK(strcmp(dp_path_planner(a), dp_path_planner(b)) == 0);
  CHECK(dp_path_seed(a) == dp_path_seed(b));
  CHECK(dp_path_validity_checks(a) == dp_path_validity_checks(b));
  CHECK(dp_path_total_time(a) == dp_path_total_time(b));
  same_poses(a, b, dp_path_poses, pose_tol);
  same_poses(a, b, dp_path_raw_poses, pose_tol);
  same_indices(a, b, dp_path_used_keyposes);
  same_indices(a, b, dp_path_candidates);
  CHECK_STATUS(dp_path_segments(a, sa, 256, &na), DP_OK);
  CHECK_STATUS(dp_path_segments(b, sb, 256, &nb), DP_OK);
  CHECK(na == nb && na >= 1);
  for (i = 0; i < na && i < nb; ++i) {
    CHECK(sa[i].from == sb[i].from);
    CHECK(sa[i].to == sb[i].to);
    CHECK(strcmp(sa[i].planner, sb[i].planner) == 0);
    CHECK(sa[i].time_s == sb[i].time_s);
    CHECK(sa[i].attempts == sb[i].attempts);
    CHECK(sa[i].solved == sb[i].solved);
  }
  CHECK_STATUS(dp_path_replaced(a, ra, 64, &na), DP_OK);
  CHECK_STATUS(dp_path_replaced(b, rb, 64, &nb), DP_OK);
  CHECK(na == nb);
  for (i = 0; i < na && i < nb; ++i) {
    CHECK(ra[i].index == rb[i].index);
    same_numbers(ra[i].original, rb[i].original, 7, pose_tol);
    same_numbers(ra[i].replacement, rb[i].replacement, 7, pose_tol);
    CHECK(ra[i].distance == rb[i].distance);
    CHECK(ra[i].translation_m == rb[i].translation_m);
    CHECK(ra[i].rotation_rad == rb[i].rotation_rad);
  }
}

static void planned_path_round_trips(void) {
  dp_scene *scene = NULL;
  dp_demo *demo = NULL;
  dp_path *planned = NULL, *loaded = NULL, *again = NULL;
  dp_plan_def def;
  dp_replaced_keypose r[64];
  size_t n = 0;
  const char *file = "capi_path_load_planned.json", *file2 = "capi_path_load_again.json";

  CHECK_STATUS(dp_scene_load(L_DIR "scene.json", &scene), DP_OK);
  CHECK_STATUS(dp_demo_load_csv(L_DIR "demo.csv", &demo), DP_OK);
  dp_plan_def_init(&def);
  def.seed = 1;
  def.checks_per_second = 1e5; /* reproducible; this one replaces colliding key poses */
  def.time_limit = 20;
  CHECK_STATUS(dp_plan_object(scene, demo, &def, &planned), DP_OK);
  if (!planned) goto done;
  CHECK(dp_path_status(planned) == DP_PLAN_SOLVED);
  CHECK_STATUS(dp_path_replaced(planned, r, 64, &n), DP_OK);
  if (n == 0) printf("note: this plan replaced no key pose; replaced[] is compared empty\n");

  CHECK_STATUS(dp_path_write_json(planned, file), DP_OK);
  CHECK_STATUS(dp_path_load_json(file, &loaded), DP_OK);
  CHECK(loaded != NULL);
  if (loaded) same_path(planned, loaded, 0);

  /* A loaded path written again keeps its numbers bit for bit. */
  if (loaded) {
    CHECK_STATUS(dp_path_write_json(loaded, file2), DP_OK);
    CHECK_STATUS(dp_path_load_json(file2, &again), DP_OK);
    if (again) same_path(planned, again, 0);
  }
  remove(file);
  remove(file2);
done:
  dp_path_destroy(again);
  dp_path_destroy(loaded);
  dp_path_destroy(planned);
  dp_demo_destroy(demo);
  dp_scene_destroy(scene);
}

/* A file with only the keys the accessors need; `poses`, `raw`, `segments`, `replaced`
 * and the header fields substituted into it. */
static void minimal(char *out, size_t size, const char *format, const char *version,
                    const char *status, const char *poses, const char *raw, const char *segments,
                    const char *replaced) {
  snprintf(out, size,
           "{\"format\": %s, \"version\": %s, \"status\": %s,\n"
           " \"message\": \"made by hand\", \"planner\": \"RRTConnect\", \"seed\": "
           "18446744073709551615,\n"
           " \"poses\": %s,\n \"raw_poses\": %s,\n"
           " \"used_key_poses\": [7], \"candidates\": [7, 3],\n"
           " \"segments\": %s,\n \"replaced\": %s,\n"
           " \"validity_checks\": 12, \"total_time_s\": 0.125, \"future_key\": {\"x\": 1}}\n",
           format, version, status, poses, raw, segments, replaced);
}

#define FMT "\"demoplan.path\""
#define POSES "[[0.1, 0.2, 0.3, 1, 0, 0, 0], [0.4, 0.5, 0.6, 0, 1, 0, 0]]"
#define SEGS                                                                                   \
  "[{\"from\": \"start\", \"to\": \"key 7\", \"planner\": \"straight edge\", \"time_s\": 0.5," \
  " \"attempts\": 1, \"solved\": true}, {\"from\": \"key 7\", \"to\": \"goal\","               \
  " \"planner\": \"RRTConnect\", \"time_s\": 0.25, \"attempts\": 3, \"solved\": true}]"
#define REPL                                                                                       \
  "[{\"index\": 7, \"original\": [1, 2, 3, 1, 0, 0, 0], \"replacement\": [1, 2, 3.5, 0, 0, 0, 1]," \
  " \"distance\": 0.5, \"translation_m\": 0.5, \"rotation_rad\": 0}]"

static void hand_made_file_loads(void) {
  char text[4096];
  dp_path *p = NULL;
  double poses[14];
  dp_path_segment s[4];
  dp_replaced_keypose r[2];
  uint64_t idx[4];
  size_t n = 0;
  const char *file = "capi_path_load_minimal.json";
  minimal(text, sizeof text, FMT, "1", "\"solved\"", POSES, "[]", SEGS, REPL);
  write_text(file, text);
  CHECK_STATUS(dp_path_load_json(file, &p), DP_OK);
  if (!p) return;
  CHECK(dp_path_status(p) == DP_PLAN_SOLVED);
  CHECK(strcmp(dp_path_message(p), "made by hand") == 0);
  CHECK(strcmp(dp_path_planner(p), "RRTConnect") == 0);
  CHECK(dp_path_seed(p) == UINT64_MAX);
  CHECK(dp_path_validity_checks(p) == 12);
  CHECK(dp_path_total_time(p) == 0.125);
  CHECK_STATUS(dp_path_poses(p, poses, 2, &n), DP_OK);
  CHECK(n == 2 && poses[2] == 0.3 && poses[7] == 0.4 && poses[11] == 1.0);
  CHECK_STATUS(dp_path_raw_poses(p, NULL, 0, &n), DP_OK);
  CHECK(n == 0);
  CHECK_STATUS(dp_path_candidates(p, idx, 4, &n), DP_OK);
  CHECK(n == 2 && idx[0] == 7 && idx[1] == 3);
  CHECK_STATUS(dp_path_used_keyposes(p, idx, 4, &n), DP_OK);
  CHECK(n == 1 && idx[0] == 7);
  CHECK_STATUS(dp_path_segments(p, s, 4, &n), DP_OK);
  CHECK(n == 2);
  CHECK(s[0].from == DP_WAYPOINT_START && s[0].to == 7 && s[1].from == 7 &&
        s[1].to == DP_WAYPOINT_GOAL);
  CHECK(strcmp(s[0].planner, "straight edge") == 0 && strcmp(s[1].planner, "RRTConnect") == 0);
  CHECK(s[1].attempts == 3 && s[1].time_s == 0.25 && s[1].solved == 1);
  CHECK_STATUS(dp_path_replaced(p, r, 2, &n), DP_OK);
  CHECK(n == 1 && r[0].index == 7 && r[0].replacement[2] == 3.5 && r[0].replacement[6] == 1.0);
  CHECK(r[0].distance == 0.5 && r[0].rotation_rad == 0.0);
  dp_path_destroy(p);
  remove(file);
}

/* Writes `text`, loads it: the status must be `expected`, *out NULL, and the message
 * must name the file and `needle` (and `needle2` if not NULL). */
static void bad_file(const char *text, dp_status expected, const char *needle,
                     const char *needle2) {
  static char not_a_path;
  const char *file = "capi_path_load_bad.json";
  dp_path *p = (dp_path *)(void *)&not_a_path; /* not NULL: the call must clear it */
  write_text(file, text);
  CHECK_STATUS(dp_path_load_json(file, &p), expected);
  CHECK(p == NULL);
  CHECK_MESSAGE("dp_path_load_json");
  CHECK_MESSAGE(file);
  CHECK_MESSAGE(needle);
  if (needle2) CHECK_MESSAGE(needle2);
  remove(file);
}

static void bad_files_are_rejected(void) {
  char t[4096];
  dp_path *p = NULL;

  CHECK_STATUS(dp_path_load_json("no_such_dir/missing_path.json", &p), DP_ERR_IO);
  CHECK_MESSAGE("no_such_dir/missing_path.json");
  CHECK(p == NULL);
  CHECK_STATUS(dp_path_load_json(".", &p), DP_ERR_IO);
  CHECK_MESSAGE("directory");
  CHECK_STATUS(dp_path_load_json(NULL, &p), DP_ERR_NULL_POINTER);
  CHECK_MESSAGE("file");
  CHECK_STATUS(dp_path_load_json("x.json", NULL), DP_ERR_NULL_POINTER);
  CHECK_MESSAGE("out");

  bad_file("{\"format\": \"demoplan.path\",\n \"version\": }", DP_ERR_PARSE, "line 2", "column");
  bad_file("", DP_ERR_PARSE, "not JSON", NULL);
  bad_file("[1, 2]", DP_ERR_PARSE, "JSON object", NULL);
  /* Python's json.dump writes NaN as a bare word, which is not JSON. */
  minimal(t, sizeof t, FMT, "1", "\"solved\"", "[[NaN, 0, 0, 1, 0, 0, 0]]", "[]", SEGS, REPL);
  bad_file(t, DP_ERR_PARSE, "line 3", NULL);

  minimal(t, sizeof t, "\"demoplan.trajectory\"", "1", "\"solved\"", POSES, "[]", SEGS, REPL);
  bad_file(t, DP_ERR_PARSE, "\"demoplan.trajectory\"", "expected \"demoplan.path\"");
  minimal(t, sizeof t, FMT, "2", "\"solved\"", POSES, "[]", SEGS, REPL);
  bad_file(t, DP_ERR_UNSUPPORTED, "version: 2", "version 1");
  minimal(t, sizeof t, FMT, "\"1\"", "\"solved\"", POSES, "[]", SEGS, REPL);
  bad_file(t, DP_ERR_PARSE, "version", "integer");
  minimal(t, sizeof t, FMT, "1", "\"done\"", POSES, "[]", SEGS, REPL);
  bad_file(t, DP_ERR_UNKNOWN_NAME, "\"done\"", "infeasible");

  minimal(t, sizeof t, FMT, "1", "\"solved\"", "[[0, 0, 0, 1, 0, 0, 0], [0, 0, 1, 0, 0, 0]]", "[]",
          SEGS, REPL);
  bad_file(t, DP_ERR_PARSE, "poses[1]", "7 numbers");
  minimal(t, sizeof t, FMT, "1", "\"solved\"", "[[0, 0, 0, 1, 0, 0, 0], [0, 0, null, 1, 0, 0, 0]]",
          "[]", SEGS, REPL);
  bad_file(t, DP_ERR_NOT_FINITE, "poses[1][2]", NULL);
  minimal(t, sizeof t, FMT, "1", "\"solved\"", "[[0, 0, 0, 1, 0, 0, 0], [0, 0, \"1\", 1, 0, 0, 0]]",
          "[]", SEGS, REPL);
  bad_file(t, DP_ERR_PARSE, "poses[1][2]", "a string");
  minimal(t, sizeof t, FMT, "1", "\"solved\"", POSES, "[[0, 0, 0, 0.9, 0, 0, 0]]", SEGS, REPL);
  bad_file(t, DP_ERR_BAD_QUATERNION, "raw_poses[0]", "norm");
  minimal(
      t, sizeof t, FMT, "1", "\"solved\"", POSES, "[]", SEGS,
      "[{\"index\": 7, \"original\": [1, 2, 3, 0, 0, 0, 0], \"replacement\": [1, 2, 3, 1, 0, 0, 0],"
      " \"distance\": 0, \"translation_m\": 0, \"rotation_rad\": 0}]");
  bad_file(t, DP_ERR_BAD_QUATERNION, "replaced[0].original", NULL);
  minimal(t, sizeof t, FMT, "1", "\"solved\"", "[[0, 0, 0, 1, 0, 0, 0]]", "[]", SEGS, REPL);
  bad_file(t, DP_ERR_PARSE, "poses", "at least the start and the goal");
  minimal(t, sizeof t, FMT, "1", "\"solved\"", "{}", "[]", SEGS, REPL);
  bad_file(t, DP_ERR_PARSE, "poses", "expected an array");

  minimal(
      t, sizeof t, FMT, "1", "\"solved\"", POSES, "[]",
      "[{\"from\": \"key x\", \"to\": \"goal\", \"planner\": \"p\", \"time_s\": 0, \"attempts\": 1,"
      " \"solved\": true}]",
      REPL);
  bad_file(t, DP_ERR_PARSE, "segments[0].from", "\"key x\"");
  minimal(t, sizeof t, FMT, "1", "\"solved\"", POSES, "[]",
          "[{\"from\": \"start\", \"to\": \"goal\", \"planner\": \"p\", \"time_s\": -1, "
          "\"attempts\": 1,"
          " \"solved\": true}]",
          REPL);
  bad_file(t, DP_ERR_OUT_OF_RANGE, "segments[0].time_s", NULL);
  minimal(t, sizeof t, FMT, "1", "\"solved\"", POSES, "[]",
          "[{\"from\": \"start\", \"to\": \"goal\", \"planner\": \"p\", \"time_s\": 0, "
          "\"attempts\": 1.5,"
          " \"solved\": true}]",
          REPL);
  bad_file(t, DP_ERR_PARSE, "segments[0].attempts", "integer");
  minimal(t, sizeof t, FMT, "1", "\"solved\"", POSES, "[]",
          "[{\"from\": \"start\", \"to\": \"goal\", \"planner\": \"p\", \"time_s\": 0, "
          "\"attempts\": 1}]",
          REPL);
  bad_file(t, DP_ERR_PARSE, "segments[0].solved: missing", NULL);

  /* A required key missing: "segments" (the whole of it) is named. */
  bad_file(
      "{\"format\": \"demoplan.path\", \"version\": 1, \"status\": \"timeout\", \"message\": \"\","
      " \"planner\": \"DDRRTConnect\", \"seed\": 1, \"poses\": [], \"raw_poses\": [],"
      " \"used_key_poses\": [], \"candidates\": [], \"replaced\": [], \"validity_checks\": 0,"
      " \"total_time_s\": 1}",
      DP_ERR_PARSE, "segments: missing", NULL);
  bad_file("{\"format\": \"demoplan.path\", \"version\": 1, \"units\": \"mm\"}", DP_ERR_UNSUPPORTED,
           "units", "\"m\"");
}

/* fuzz_path_json's first finding: a path file whose pose numbers are not what the
 * isometries they make convert back to (this one, from an older writer). Writing the
 * loaded path rebuilt the numbers from the isometries, so the file written did not load
 * as the same path; now the loaded numbers are written as they are. */
static void loaded_file_rewrites_bit_for_bit(void) {
  const char *file = "capi_path_load_rewritten.json";
  dp_path *loaded = NULL, *again = NULL;
  CHECK_STATUS(dp_path_load_json(DEMOPLAN_SOURCE_DIR
                                 "/tests/fuzz/regressions/path_json_loaded_poses_rewritten.json",
                                 &loaded),
               DP_OK);
  if (!loaded) return;
  CHECK_STATUS(dp_path_write_json(loaded, file), DP_OK);
  CHECK_STATUS(dp_path_load_json(file, &again), DP_OK);
  if (again) same_path(loaded, again, 0);
  remove(file);
  dp_path_destroy(again);
  dp_path_destroy(loaded);
}

int main(void) {
  planned_path_round_trips();
  loaded_file_rewrites_bit_for_bit();
  hand_made_file_loads();
  bad_files_are_rejected();
  return dp_test_finish("capi_path_load");
}
