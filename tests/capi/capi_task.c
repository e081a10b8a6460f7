/* C API: task files (dp_task_load_json) and their runs (dp_task_run): bad files naming
 * the file and field, a pose-CSV task run to a trajectory whose result handles agree with
 * each other and with the report, and runs that stop early (cancel, time limit, a bad
 * scene) still reporting which stage failed and what was done before. */
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>

#include "check.h"

#define EXAMPLES DEMOPLAN_SOURCE_DIR "/examples"
#define CSV_TASK EXAMPLES "/tasks/l_insertion_csv.json"

/* A task on the L insertion's pose CSV with `extra` spliced into its top object. */
static void write_task(const char *file, const char *extra) {
  char text[4096];
  snprintf(text, sizeof text,
           "{\"format\": \"demoplan.task\", \"version\": 1,\n"
           " \"demonstration\": \"%s/scenes/l_insertion/demo.csv\",\n"
           " \"scene\": \"%s/scenes/l_insertion/scene.json\"%s}\n",
           EXAMPLES, EXAMPLES, extra);
  write_text(file, text);
}

/* Loading must fail with `status` and a message holding the file and `needle`. */
static void check_load_fails(const char *extra, dp_status status, const char *needle) {
  dp_task *t = (dp_task *)1;
  write_task("bad_task.json", extra);
  CHECK_STATUS(dp_task_load_json("bad_task.json", &t), status);
  CHECK(t == NULL);
  CHECK_MESSAGE("bad_task.json");
  CHECK_MESSAGE(needle);
}

static void test_load_errors(void) {
  dp_task *t = (dp_task *)1;
  CHECK_STATUS(dp_task_load_json(NULL, &t), DP_ERR_NULL_POINTER);
  CHECK(t == NULL);
  CHECK_MESSAGE("file");
  CHECK_STATUS(dp_task_load_json(CSV_TASK, NULL), DP_ERR_NULL_POINTER);
  CHECK_MESSAGE("out");
  CHECK_STATUS(dp_task_load_json("/nonexistent/task.json", &t), DP_ERR_IO);
  CHECK_MESSAGE("/nonexistent/task.json");

  write_text("bad_task.json", "{\"scene\": ");
  CHECK_STATUS(dp_task_load_json("bad_task.json", &t), DP_ERR_PARSE);
  CHECK_MESSAGE("bad_task.json");

  check_load_fails(", \"planning\": {\"segmnt_time\": 2}", DP_ERR_PARSE,
                   "planning.segmnt_time: unknown key");
  check_load_fails(", \"robott\": {}", DP_ERR_PARSE, "robott: unknown key");
  check_load_fails(", \"ranking\": {\"fit\": \"cubic\"}", DP_ERR_UNKNOWN_NAME, "ranking.fit");
  check_load_fails(", \"ranking\": {\"coordinate\": \"w\"}", DP_ERR_UNKNOWN_NAME,
                   "ranking.coordinate");
  check_load_fails(", \"ranking\": {\"min_confidence\": -0.5}", DP_ERR_OUT_OF_RANGE,
                   "ranking.min_confidence");
  check_load_fails(", \"ranking\": {\"weight_by_confidence\": 1}", DP_ERR_PARSE,
                   "ranking.weight_by_confidence: expected true or false");
  check_load_fails(", \"planning\": {\"seed\": \"one\"}", DP_ERR_PARSE, "planning.seed");
  check_load_fails(", \"planning\": {\"seed\": -1}", DP_ERR_OUT_OF_RANGE, "planning.seed");
  check_load_fails(", \"planning\": {\"time_limit\": 0}", DP_ERR_OUT_OF_RANGE,
                   "planning.time_limit");
  check_load_fails(", \"planning\": {\"postprocess\": 1}", DP_ERR_PARSE,
                   "planning.postprocess: expected true or false");
  check_load_fails(", \"trajectory\": {\"rate_hz\": 50}", DP_ERR_PARSE,
                   "trajectory: given without \"robot\"");
  check_load_fails(", \"version\": 2", DP_ERR_UNSUPPORTED, "version");
  check_load_fails(", \"recording\": {\"rig\": \"r.json\"}", DP_ERR_IO, "recording.rig");
  check_load_fails(", \"robot\": {\"urdf\": \"" EXAMPLES "/robots/nextage_like.urdf\"}",
                   DP_ERR_PARSE, "robot.tip_link: missing");
  check_load_fails(", \"robot\": {\"urdf\": \"" EXAMPLES
                   "/robots/nextage_like.urdf\", \"tip_link\": \"T\", "
                   "\"grasp\": {\"xyz\": [0, 0, 0], \"quat_wxyz\": [2, 0, 0, 0]}}",
                   DP_ERR_BAD_QUATERNION, "robot.grasp");

  /* A file the task names that does not exist: the field and the resolved path. */
  write_text("bad_task.json", "{\"scene\": \"no_scene.json\", \"demonstration\": \"d.csv\"}");
  CHECK_STATUS(dp_task_load_json("bad_task.json", &t), DP_ERR_IO);
  CHECK_MESSAGE("scene: 'no_scene.json' does not exist");
  write_text("bad_task.json", "{\"scene\": \"" EXAMPLES "/scenes/l_insertion/scene.json\"}");
  CHECK_STATUS(dp_task_load_json("bad_task.json", &t), DP_ERR_PARSE);
  CHECK_MESSAGE("give \"recording\"");
}

/* Records the stages in the order the progress callback saw them start. */
typedef struct Watch {
  char started[8][16];
  int starts;
  const char *stop_at; /* should_stop returns 1 once this stage has started */
  int stop;
} Watch;

static void on_progress(const char *stage, int64_t done, int64_t total, double elapsed_s,
                        void *user) {
  Watch *w = (Watch *)user;
  CHECK(elapsed_s >= 0);
  if (done != 0 || total != -1) return;
  if (w->starts < 8) snprintf(w->started[w->starts], sizeof w->started[0], "%s", stage);
  ++w->starts;
  if (w->stop_at && strcmp(stage, w->stop_at) == 0) w->stop = 1;
}

static int on_should_stop(void *user) { return ((Watch *)user)->stop; }

static double counter(const dp_task_result *r, size_t stage, const char *name) {
  dp_task_stage s;
  size_t k;
  CHECK_STATUS(dp_task_result_stage(r, stage, &s), DP_OK);
  for (k = 0; k < s.counter_count; ++k) {
    const char *n = NULL;
    double v = 0;
    CHECK_STATUS(dp_task_result_stage_counter(r, stage, k, &n, &v), DP_OK);
    if (strcmp(n, name) == 0) return v;
  }
  fprintf(stderr, "stage %s has no counter %s\n", s.name, name);
  ++dp_test_failures;
  return -1;
}

static void test_csv_task_runs_to_a_trajectory(void) {
  static const char *const names[] = {"scene",   "robot", "demonstration",
                                      "ranking", "plan",  "trajectory"};
  dp_task *t = NULL;
  dp_task_result *r = NULL;
  dp_task_run_def def;
  Watch w;
  size_t i, n = 0;
  double start[7], goal[7], first[7], last[7];
  dp_robot_plan_report rep;
  dp_task_stage s;
  memset(&w, 0, sizeof w);
  CHECK_STATUS(dp_task_load_json(CSV_TASK, &t), DP_OK);
  CHECK(strcmp(dp_task_file(t), CSV_TASK) == 0);
  dp_task_run_def_init(&def);
  def.progress = on_progress;
  def.should_stop = on_should_stop;
  def.user = &w;
  CHECK_STATUS(dp_task_run(t, &def, &r), DP_OK);
  CHECK(r != NULL);
  if (!r) {
    dp_task_destroy(t);
    return;
  }
  CHECK(dp_task_result_status(r) == DP_OK);
  CHECK(dp_task_result_stage_count(r) == 6);
  CHECK(w.starts == 6);
  for (i = 0; i < 6 && i < dp_task_result_stage_count(r); ++i) {
    CHECK_STATUS(dp_task_result_stage(r, i, &s), DP_OK);
    CHECK(strcmp(s.name, names[i]) == 0);
    CHECK(strcmp(w.started[i], names[i]) == 0);
    CHECK(s.state == DP_STAGE_DONE);
    CHECK(s.status == DP_OK);
    CHECK(s.seconds >= 0);
  }
  /* The objects agree with each other and with the report. */
  CHECK(dp_demo_count(dp_task_result_demo(r)) == 262);
  CHECK(dp_ranking_count(dp_task_result_ranking(r)) == 262);
  CHECK(counter(r, 2, "poses") == 262);
  CHECK(dp_path_status(dp_task_result_path(r)) == DP_PLAN_SOLVED);
  CHECK_STATUS(dp_path_poses(dp_task_result_path(r), NULL, 0, &n), DP_OK);
  CHECK(n >= 2 && counter(r, 4, "poses") == (double)n);
  CHECK(counter(r, 4, "seed") == 1);
  {
    double *poses = malloc(7 * n * sizeof *poses);
    CHECK_STATUS(dp_path_poses(dp_task_result_path(r), poses, n, &n), DP_OK);
    memcpy(first, poses, sizeof first);
    memcpy(last, poses + 7 * (n - 1), sizeof last);
    free(poses);
  }
  CHECK_STATUS(dp_scene_start(dp_task_result_scene(r), start), DP_OK);
  CHECK_STATUS(dp_scene_goal(dp_task_result_scene(r), goal), DP_OK);
  for (i = 0; i < 7; ++i) {
    CHECK_NEAR(first[i], start[i], 1e-9);
    CHECK_NEAR(last[i], goal[i], 1e-9);
  }
  CHECK(dp_robot_dof(dp_task_result_robot(r)) == 7);
  CHECK(dp_trajectory_dof(dp_task_result_trajectory(r)) == 7);
  CHECK_STATUS(dp_trajectory_plan_report(dp_task_result_trajectory(r), &rep), DP_OK);
  CHECK(rep.outcome == DP_ROBOT_PLAN_SOLVED);
  CHECK(dp_trajectory_count(dp_task_result_trajectory(r)) > 10);
  CHECK(counter(r, 5, "points") == (double)dp_trajectory_count(dp_task_result_trajectory(r)));
  CHECK_NEAR(counter(r, 5, "duration_s"), dp_trajectory_duration(dp_task_result_trajectory(r)),
             1e-12);
  CHECK(counter(r, 5, "velocity_scaling") == 0.5); /* the task file's robot.velocity_scaling */
  CHECK(strstr(dp_task_result_report_json(r), "\"ok\": true") != NULL);
  CHECK(strstr(dp_task_result_report_json(r), "\"failed_stage\": null") != NULL);
  CHECK(strstr(dp_task_result_report_json(r), "\"name\": \"trajectory\"") != NULL);

  /* The report page: written, self-contained, with the four plots. */
  CHECK_STATUS(dp_task_result_write_report(r, "capi_task_report.html"), DP_OK);
  {
    FILE *f = fopen("capi_task_report.html", "rb");
    static char page[1 << 20];
    size_t len = 0;
    CHECK(f != NULL);
    if (f) {
      len = fread(page, 1, sizeof page - 1, f);
      fclose(f);
    }
    page[len] = 0;
    CHECK(strncmp(page, "<!DOCTYPE html>", 15) == 0);
    CHECK(
        strstr(page, "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" id=\"ranking\"") !=
        NULL);
    CHECK(strstr(page, "id=\"path\"") != NULL && strstr(page, "id=\"clearance\"") != NULL);
    CHECK(strstr(page, "id=\"joints\"") != NULL);
    CHECK(strstr(page, "<script") == NULL);
    remove("capi_task_report.html");
  }
  CHECK_STATUS(dp_task_result_write_report(NULL, "x.html"), DP_ERR_NULL_POINTER);
  CHECK_MESSAGE("result");
  CHECK_STATUS(dp_task_result_write_report(r, NULL), DP_ERR_NULL_POINTER);
  CHECK_MESSAGE("file");
  CHECK_STATUS(dp_task_result_write_report(r, "/nonexistent_dir/report.html"), DP_ERR_IO);
  CHECK_MESSAGE("/nonexistent_dir/report.html");

  /* Accessors out of range. */
  CHECK_STATUS(dp_task_result_stage(r, 6, &s), DP_ERR_OUT_OF_RANGE);
  CHECK_MESSAGE("stage 6");
  CHECK_STATUS(dp_task_result_stage(r, 0, NULL), DP_ERR_NULL_POINTER);
  CHECK_STATUS(dp_task_result_stage_counter(r, 0, 99, NULL, NULL), DP_ERR_OUT_OF_RANGE);
  CHECK(dp_task_result_stage_warning(r, 0, 99) == NULL);
  CHECK(dp_task_result_stage_warning(r, 99, 0) == NULL);
  dp_task_result_destroy(r);

  /* The run's seed replaces the task file's. */
  def.override_seed = 1;
  def.seed = 7;
  CHECK_STATUS(dp_task_run(t, &def, &r), DP_OK);
  CHECK(dp_path_seed(dp_task_result_path(r)) == 7);
  dp_task_result_destroy(r);
  dp_task_destroy(t);
}

static void test_run_arguments(void) {
  dp_task *t = NULL;
  dp_task_result *r = (dp_task_result *)1;
  dp_task_run_def def;
  CHECK_STATUS(dp_task_run(NULL, NULL, &r), DP_ERR_NULL_POINTER);
  CHECK(r == NULL);
  CHECK_MESSAGE("task");
  CHECK_STATUS(dp_task_load_json(CSV_TASK, &t), DP_OK);
  CHECK_STATUS(dp_task_run(t, NULL, NULL), DP_ERR_NULL_POINTER);
  dp_task_run_def_init(&def);
  def.time_limit_s = 0;
  CHECK_STATUS(dp_task_run(t, &def, &r), DP_ERR_OUT_OF_RANGE);
  CHECK(r == NULL);
  CHECK_MESSAGE("def->time_limit_s");
  def.time_limit_s = NAN;
  CHECK_STATUS(dp_task_run(t, &def, &r), DP_ERR_NOT_FINITE);
  dp_task_run_def_init(&def);
  def.override_seed = 2;
  CHECK_STATUS(dp_task_run(t, &def, &r), DP_ERR_OUT_OF_RANGE);
  CHECK_MESSAGE("def->override_seed");
  def.struct_size = 3;
  CHECK_STATUS(dp_task_run(t, &def, &r), DP_ERR_BAD_STRUCT_SIZE);
  CHECK(r == NULL);
  dp_task_destroy(t);
  dp_task_destroy(NULL);
  dp_task_result_destroy(NULL);
  CHECK(dp_task_file(NULL) == NULL);
  CHECK(dp_task_result_status(NULL) == DP_ERR_NULL_POINTER);
  CHECK(dp_task_result_stage_count(NULL) == 0);
  CHECK(dp_task_result_demo(NULL) == NULL && dp_task_result_trajectory(NULL) == NULL);
  CHECK(dp_task_result_report_json(NULL) == NULL);
}

/* A run that stopped: `status` from dp_task_run and the result, stage `failed` failed
 * with it, the stages before done, the ones after not run. */
static void check_stopped(dp_task_result *r, dp_status status, size_t failed, const char *outcome) {
  size_t i;
  dp_task_stage s;
  CHECK(r != NULL);
  if (!r) return;
  CHECK(dp_task_result_status(r) == status);
  for (i = 0; i < dp_task_result_stage_count(r); ++i) {
    CHECK_STATUS(dp_task_result_stage(r, i, &s), DP_OK);
    CHECK(s.state == (i < failed    ? DP_STAGE_DONE
                      : i == failed ? DP_STAGE_FAILED
                                    : DP_STAGE_NOT_RUN));
    if (i == failed) {
      CHECK(s.status == status);
      CHECK(strcmp(s.outcome, outcome) == 0);
      CHECK(strlen(s.message) > 0);
    }
  }
  CHECK(strstr(dp_task_result_report_json(r), "\"ok\": false") != NULL);
}

static void test_stopped_runs(void) {
  dp_task *t = NULL;
  dp_task_result *r = NULL;
  dp_task_run_def def;
  Watch w;
  memset(&w, 0, sizeof w);
  CHECK_STATUS(dp_task_load_json(CSV_TASK, &t), DP_OK);

  /* Cancelled when planning begins: the report names the plan stage. */
  w.stop_at = "plan";
  dp_task_run_def_init(&def);
  def.progress = on_progress;
  def.should_stop = on_should_stop;
  def.user = &w;
  CHECK_STATUS(dp_task_run(t, &def, &r), DP_ERR_CANCELLED);
  CHECK_MESSAGE("plan: cancelled");
  check_stopped(r, DP_ERR_CANCELLED, 4, "cancelled");
  CHECK(dp_demo_count(dp_task_result_demo(r)) == 262); /* what was done is kept */
  CHECK(dp_task_result_ranking(r) != NULL);
  CHECK(dp_task_result_trajectory(r) == NULL);
  CHECK(strstr(dp_task_result_report_json(r), "\"failed_stage\": \"plan\"") != NULL);
  dp_task_result_destroy(r);

  /* No time left: the first stage times out. */
  dp_task_run_def_init(&def);
  def.time_limit_s = 1e-12;
  CHECK_STATUS(dp_task_run(t, &def, &r), DP_ERR_TIMEOUT);
  CHECK_MESSAGE("scene: timeout");
  check_stopped(r, DP_ERR_TIMEOUT, 0, "timeout");
  CHECK(dp_task_result_scene(r) == NULL);
  dp_task_result_destroy(r);
  dp_task_destroy(t);

  /* A scene file that is not JSON: the scene stage fails with the scene's own error. */
  write_text("bad_scene.json", "not a scene");
  write_text("bad_task.json", "{\"scene\": \"bad_scene.json\", \"demonstration\": \"" EXAMPLES
                              "/scenes/l_insertion/demo.csv\"}");
  CHECK_STATUS(dp_task_load_json("bad_task.json", &t), DP_OK);
  CHECK_STATUS(dp_task_run(t, NULL, &r), DP_ERR_PARSE);
  CHECK_MESSAGE("scene: error");
  CHECK_MESSAGE("bad_scene.json");
  check_stopped(r, DP_ERR_PARSE, 0, "error");
  dp_task_result_destroy(r);
  dp_task_destroy(t);
}

int main(void) {
  test_load_errors();
  test_run_arguments();
  test_csv_task_runs_to_a_trajectory();
  test_stopped_runs();
  return dp_test_finish("capi_task");
}
