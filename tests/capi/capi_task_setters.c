/* C API: a task built in code (dp_task_create and the setters) instead of a task file:
 * a pose array, the caller's scene and robot with placement and limits, ranking and
 * planning options; it runs the same stages to the same kind of result, borrowing the
 * scene and robot and keeping its own copy of everything else. Also: what a task
 * without a scene or a demonstration returns, setters on a loaded task file, and bad
 * arguments. */
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>

#include "check.h"

#define EXAMPLES DEMOPLAN_SOURCE_DIR "/examples"
#define CSV_TASK EXAMPLES "/tasks/l_insertion_csv.json"

static const char *stage_name(const dp_task_result *r, size_t i) {
  dp_task_stage s;
  if (dp_task_result_stage(r, i, &s) != DP_OK) return "";
  return s.name;
}

static const char *stage_message(const dp_task_result *r, size_t i) {
  dp_task_stage s;
  if (dp_task_result_stage(r, i, &s) != DP_OK) return "";
  return s.message;
}

/* The L insertion's demonstration as a pose array (what another tracker would hand over). */
static dp_demo *demo_as_array(void) {
  dp_demo *csv = NULL, *out = NULL;
  size_t n = 0;
  double *poses, *times;
  CHECK_STATUS(dp_demo_load_csv(EXAMPLES "/scenes/l_insertion/demo.csv", &csv), DP_OK);
  n = dp_demo_count(csv);
  poses = malloc(7 * n * sizeof *poses);
  times = malloc(n * sizeof *times);
  CHECK_STATUS(dp_demo_poses(csv, poses, n, &n), DP_OK);
  CHECK_STATUS(dp_demo_times(csv, times, n, &n), DP_OK);
  CHECK_STATUS(dp_demo_from_poses(poses, times, n, &out), DP_OK);
  free(poses);
  free(times);
  dp_demo_destroy(csv);
  return out;
}

static dp_robot *nextage(const char *tip) {
  static const char *const rest_names[] = {"LARM_JOINT1", "LARM_JOINT2"};
  static const double rest_values[] = {-0.01, -1.57};
  dp_robot_def def;
  dp_robot *robot = NULL;
  dp_robot_def_init(&def);
  def.base_link = "WAIST";
  def.tip_link = tip;
  def.rest_joint_names = rest_names;
  def.rest_joint_values = rest_values;
  def.rest_joint_count = 2;
  CHECK_STATUS(dp_robot_load_urdf(EXAMPLES "/robots/nextage_like.urdf", &def, &robot), DP_OK);
  return robot;
}

static void test_built_task_runs_to_a_trajectory(void) {
  static const char *const names[] = {"scene",   "robot", "demonstration",
                                      "ranking", "plan",  "trajectory"};
  dp_task *t = NULL;
  dp_task_result *r = NULL;
  dp_scene *scene = NULL;
  dp_robot *robot = nextage("RARM_JOINT5_Link");
  dp_demo *demo = NULL;
  dp_robot_plan_def traj;
  dp_plan_def plan;
  dp_rank_def rank;
  double vmax[7];
  size_t i;
  dp_robot_plan_report rep;

  CHECK_STATUS(dp_task_create(&t), DP_OK);
  CHECK(t != NULL && strcmp(dp_task_file(t), "") == 0);
  CHECK_STATUS(dp_task_run(t, NULL, &r), DP_ERR_INVALID_STATE);
  CHECK_MESSAGE("no scene");
  CHECK(r == NULL);

  CHECK_STATUS(dp_scene_load(EXAMPLES "/scenes/l_insertion/scene.json", &scene), DP_OK);
  CHECK_STATUS(dp_task_set_scene(t, scene), DP_OK);
  CHECK_STATUS(dp_task_run(t, NULL, &r), DP_ERR_INVALID_STATE);
  CHECK_MESSAGE("no demonstration");

  /* The task keeps its own reference to the poses: the caller's handle can go now. */
  demo = demo_as_array();
  CHECK_STATUS(dp_task_set_demo(t, demo), DP_OK);
  dp_demo_destroy(demo);

  dp_robot_plan_def_init(&traj);
  traj.world_T_base[0] = -0.45;
  traj.world_T_base[1] = 0.2;
  traj.object_T_tool[0] = -0.046;
  traj.object_T_tool[2] = 0.15;
  traj.velocity_scaling = 0.5;
  for (i = 0; i < 7; ++i) vmax[i] = 0.4;
  traj.max_velocity = vmax;
  CHECK_STATUS(dp_task_set_robot(t, robot, &traj), DP_OK);
  for (i = 0; i < 7; ++i) vmax[i] = 1e-9; /* copied: this must not reach the run */

  dp_rank_def_init(&rank);
  CHECK_STATUS(dp_task_set_rank_def(t, &rank), DP_OK);
  dp_plan_def_init(&plan);
  plan.seed = 3;
  plan.planner = NULL; /* the default planner */
  CHECK_STATUS(dp_task_set_plan_def(t, &plan), DP_OK);

  CHECK_STATUS(dp_task_run(t, NULL, &r), DP_OK);
  CHECK(r != NULL);
  if (r) {
    CHECK(dp_task_result_stage_count(r) == 6);
    for (i = 0; i < 6; ++i) CHECK(strcmp(stage_name(r, i), names[i]) == 0);
    CHECK(strstr(stage_message(r, 0), "the caller's scene") != NULL);
    CHECK(strstr(stage_message(r, 1), "the caller's robot") != NULL);
    CHECK(strstr(stage_message(r, 2), "262 poses given by the caller") != NULL);
    /* Borrowed handles are handed back as they are. */
    CHECK(dp_task_result_scene(r) == scene);
    CHECK(dp_task_result_robot(r) == robot);
    CHECK(dp_demo_count(dp_task_result_demo(r)) == 262);
    CHECK(dp_path_status(dp_task_result_path(r)) == DP_PLAN_SOLVED);
    CHECK(dp_path_seed(dp_task_result_path(r)) == 3);
    CHECK_STATUS(dp_trajectory_plan_report(dp_task_result_trajectory(r), &rep), DP_OK);
    CHECK(rep.outcome == DP_ROBOT_PLAN_SOLVED);
    {
      /* The copied limit, scaled: 0.4 * 0.5 rad/s. */
      const dp_trajectory *tr = dp_task_result_trajectory(r);
      size_t n = dp_trajectory_count(tr), k;
      const size_t dof = dp_trajectory_dof(tr);
      double *v = malloc(n * dof * sizeof *v), peak = 0;
      CHECK_STATUS(dp_trajectory_velocities(tr, v, n, &n), DP_OK);
      for (k = 0; k < n * dof; ++k) peak = fabs(v[k]) > peak ? fabs(v[k]) : peak;
      CHECK(peak > 0.1 && peak <= 0.2 * (1 + 1e-6));
      free(v);
    }
    dp_task_result_destroy(r);
  }

  /* Without the robot the run ends with the object path. */
  CHECK_STATUS(dp_task_set_robot(t, NULL, NULL), DP_OK);
  CHECK_STATUS(dp_task_run(t, NULL, &r), DP_OK);
  if (r) {
    CHECK(dp_task_result_stage_count(r) == 4);
    CHECK(dp_task_result_trajectory(r) == NULL);
    dp_task_result_destroy(r);
  }
  dp_task_destroy(t);
  dp_robot_destroy(robot);
  dp_scene_destroy(scene);
}

/* A loaded task file with its demonstration replaced in code. */
static void test_setter_on_a_task_file(void) {
  dp_task *t = NULL;
  dp_task_result *r = NULL;
  dp_demo *demo = demo_as_array();
  dp_task_run_def def;
  CHECK_STATUS(dp_task_load_json(CSV_TASK, &t), DP_OK);
  CHECK_STATUS(dp_task_set_demo(t, demo), DP_OK);
  dp_demo_destroy(demo);
  dp_task_run_def_init(&def);
  def.override_seed = 1;
  def.seed = 2;
  CHECK_STATUS(dp_task_run(t, &def, &r), DP_OK);
  if (r) {
    CHECK(dp_task_result_stage_count(r) == 6);
    CHECK(strstr(stage_message(r, 2), "given by the caller") != NULL);
    CHECK(strstr(stage_message(r, 0), "the caller's") == NULL); /* the file's scene */
    CHECK(dp_trajectory_count(dp_task_result_trajectory(r)) > 10);
    dp_task_result_destroy(r);
  }
  dp_task_destroy(t);
}

static void test_setter_errors(void) {
  dp_task *t = NULL;
  dp_scene *open_scene = NULL;
  dp_robot *no_chain = NULL;
  dp_demo *demo = NULL;
  dp_robot_def rdef;
  dp_plan_def plan;
  CHECK_STATUS(dp_task_create(NULL), DP_ERR_NULL_POINTER);
  CHECK_STATUS(dp_task_create(&t), DP_OK);
  CHECK_STATUS(dp_task_set_demo(NULL, NULL), DP_ERR_NULL_POINTER);
  CHECK_STATUS(dp_task_set_demo(t, NULL), DP_ERR_NULL_POINTER);
  CHECK_MESSAGE("demo");
  CHECK_STATUS(dp_task_set_scene(t, NULL), DP_ERR_NULL_POINTER);
  CHECK_STATUS(dp_scene_create(NULL, &open_scene), DP_OK);
  CHECK_STATUS(dp_task_set_scene(t, open_scene), DP_ERR_INVALID_STATE);
  CHECK_MESSAGE("not committed");
  dp_robot_def_init(&rdef);
  CHECK_STATUS(dp_robot_load_urdf(EXAMPLES "/robots/nextage_like.urdf", &rdef, &no_chain), DP_OK);
  CHECK_STATUS(dp_task_set_robot(t, no_chain, NULL), DP_ERR_INVALID_STATE);
  CHECK_MESSAGE("no chain");
  CHECK_STATUS(dp_task_set_robot(NULL, no_chain, NULL), DP_ERR_NULL_POINTER);
  dp_plan_def_init(&plan);
  plan.struct_size = 8;
  CHECK_STATUS(dp_task_set_plan_def(t, &plan), DP_ERR_BAD_STRUCT_SIZE);
  CHECK_STATUS(dp_task_set_rank_def(NULL, NULL), DP_ERR_NULL_POINTER);
  /* A demo and a bad planner name: the plan stage's own call rejects the name. */
  demo = demo_as_array();
  CHECK_STATUS(dp_task_set_demo(t, demo), DP_OK);
  dp_demo_destroy(demo);
  {
    dp_scene *scene = NULL;
    dp_task_result *r = NULL;
    CHECK_STATUS(dp_scene_load(EXAMPLES "/scenes/l_insertion/scene.json", &scene), DP_OK);
    CHECK_STATUS(dp_task_set_scene(t, scene), DP_OK);
    dp_plan_def_init(&plan);
    plan.planner = "NoSuchPlanner";
    CHECK_STATUS(dp_task_set_plan_def(t, &plan), DP_OK);
    CHECK_STATUS(dp_task_run(t, NULL, &r), DP_ERR_UNKNOWN_NAME);
    CHECK_MESSAGE("NoSuchPlanner");
    CHECK(r != NULL);
    if (r) {
      CHECK(dp_task_result_status(r) == DP_ERR_UNKNOWN_NAME);
      dp_task_result_destroy(r);
    }
    dp_task_destroy(t);
    dp_scene_destroy(scene);
  }
  dp_robot_destroy(no_chain);
  dp_scene_destroy(open_scene);
}

int main(void) {
  test_setter_errors();
  test_built_task_runs_to_a_trajectory();
  test_setter_on_a_task_file();
  return dp_test_finish("capi_task_setters");
}
