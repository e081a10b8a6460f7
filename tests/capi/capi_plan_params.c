/* Named tuning parameters of dp_plan_def (issue 14): every parameter listed has a name,
 * a range and the default dp_plan_def_init sets; set/get by name reach the def's own
 * field; out-of-range, NaN, unknown names and old struct sizes are refused with the def
 * unchanged; and dp_plan_object refuses the same values (one range). */
#include <float.h>
#include <stdint.h>
#include <string.h>

#include "check.h"

static void every_parameter_round_trips(void) {
  dp_plan_def def;
  dp_param_info info;
  size_t i, n = dp_plan_param_count();
  double v = 0;
  dp_plan_def_init(&def);
  CHECK(n == 11);
  for (i = 0; i < n; ++i) {
    CHECK_STATUS(dp_plan_param_info(i, &info), DP_OK);
    CHECK(info.name != NULL && info.description != NULL && strlen(info.description) > 10);
    CHECK(info.min_value <= info.default_value && info.default_value <= info.max_value);
    /* The default is what dp_plan_def_init put in the field. */
    CHECK_STATUS(dp_plan_def_get_param(&def, info.name, &v), DP_OK);
    CHECK(v == info.default_value);
    /* The default is itself accepted, and a value just outside the range is not. */
    CHECK_STATUS(dp_plan_def_set_param(&def, info.name, info.default_value), DP_OK);
    if (info.min_exclusive) {
      CHECK_STATUS(dp_plan_def_set_param(&def, info.name, info.min_value), DP_ERR_OUT_OF_RANGE);
    } else {
      CHECK_STATUS(dp_plan_def_set_param(&def, info.name, info.min_value - 1), DP_ERR_OUT_OF_RANGE);
      CHECK_MESSAGE(info.name);
    }
    CHECK_STATUS(dp_plan_def_set_param(&def, info.name, NAN), DP_ERR_NOT_FINITE);
    CHECK_STATUS(dp_plan_def_set_param(&def, info.name, INFINITY), DP_ERR_NOT_FINITE);
    CHECK_STATUS(dp_plan_def_get_param(&def, info.name, &v), DP_OK);
    CHECK(v == info.default_value); /* refused values left the field alone */
  }
  CHECK_STATUS(dp_plan_param_info(n, &info), DP_ERR_OUT_OF_RANGE);
  CHECK_STATUS(dp_plan_param_info(0, NULL), DP_ERR_NULL_POINTER);
}

static void set_by_name_is_the_field(void) {
  dp_plan_def def;
  double v = 0;
  dp_plan_def_init(&def);
  CHECK_STATUS(dp_plan_def_set_param(&def, "budget_growth", 3.5), DP_OK);
  CHECK(def.budget_growth == 3.5);
  CHECK_STATUS(dp_plan_def_set_param(&def, "max_candidates", 25), DP_OK);
  CHECK(def.max_candidates == 25);
  CHECK_STATUS(dp_plan_def_set_param(&def, "max_candidates", 2.5), DP_ERR_OUT_OF_RANGE);
  CHECK_MESSAGE("a whole number");
  def.split_try_time = 0.25;
  CHECK_STATUS(dp_plan_def_get_param(&def, "split_try_time", &v), DP_OK);
  CHECK(v == 0.25);
  CHECK_STATUS(dp_plan_def_set_param(&def, "budget_growth", 1001), DP_ERR_OUT_OF_RANGE);
  CHECK_MESSAGE("budget_growth = 1001 must be in [1, 1000]");
  CHECK(def.budget_growth == 3.5);
}

static void bad_calls(void) {
  dp_plan_def def;
  double v = 0;
  dp_plan_def_init(&def);
  CHECK_STATUS(dp_plan_def_set_param(&def, "segment_time", 1), DP_ERR_UNKNOWN_NAME);
  CHECK_MESSAGE("unknown tuning parameter 'segment_time' (known: first_try_time, budget_growth");
  CHECK_STATUS(dp_plan_def_set_param(&def, "Budget_Growth", 2), DP_ERR_UNKNOWN_NAME);
  CHECK_STATUS(dp_plan_def_set_param(NULL, "budget_growth", 2), DP_ERR_NULL_POINTER);
  CHECK_STATUS(dp_plan_def_set_param(&def, NULL, 2), DP_ERR_NULL_POINTER);
  CHECK_STATUS(dp_plan_def_get_param(&def, "budget_growth", NULL), DP_ERR_NULL_POINTER);
  /* A def from an older header: split_try_time was appended after `user`. */
  def.struct_size = (uint32_t)offsetof(dp_plan_def, split_try_time);
  CHECK_STATUS(dp_plan_def_set_param(&def, "split_try_time", 1), DP_ERR_BAD_STRUCT_SIZE);
  CHECK_MESSAGE("too small to hold split_try_time");
  CHECK_STATUS(dp_plan_def_set_param(&def, "budget_growth", 2), DP_OK); /* it has that one */
  def.struct_size = 3;
  CHECK_STATUS(dp_plan_def_get_param(&def, "budget_growth", &v), DP_ERR_BAD_STRUCT_SIZE);
}

/* dp_plan_object checks the same ranges: a value the named call refuses, put into the
 * field directly, is refused by planning with the same message. */
static void planning_checks_the_same_range(void) {
  dp_scene *scene = NULL;
  dp_path *path = NULL;
  dp_plan_def def;
  CHECK_STATUS(dp_scene_load(DEMOPLAN_SOURCE_DIR "/examples/scenes/l_insertion/scene.json", &scene),
               DP_OK);
  if (!scene) return;
  dp_plan_def_init(&def);
  def.free_pose_radius = 0;
  CHECK_STATUS(dp_plan_object(scene, NULL, &def, &path), DP_ERR_OUT_OF_RANGE);
  CHECK_MESSAGE("free_pose_radius = 0 must be > 0");
  CHECK(path == NULL);
  dp_plan_def_init(&def);
  def.budget_growth = 0.5;
  CHECK_STATUS(dp_plan_object(scene, NULL, &def, &path), DP_ERR_OUT_OF_RANGE);
  CHECK_MESSAGE("budget_growth = 0.5 must be in [1, 1000]");
  dp_scene_destroy(scene);
}

int main(void) {
  every_parameter_round_trips();
  set_by_name_is_the_field();
  bad_calls();
  planning_checks_the_same_range();
  return dp_test_finish("capi_plan_params");
}
