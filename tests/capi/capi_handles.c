/* Handle checks (issue 14): a destroyed handle, a handle of another type or a pointer the
 * library never made is DP_ERR_INVALID_ARGUMENT naming what it is, for status calls;
 * getters give their NULL answer and say why in dp_last_error; a second destroy is
 * ignored. Also for the vision module's handles, which live in the core's record. Under
 * ASan this also proves that no check reads the freed handle. */
#include <stdint.h>

#include "check.h"

#define SRC DEMOPLAN_SOURCE_DIR "/"
#define CAMERA SRC "examples/recordings/l_insertion/camera0.yml"
#define OBJECTS SRC "examples/recordings/l_insertion/objects.json"

static dp_demo *make_demo(void) {
  double poses[4 * 7] = {0};
  dp_demo *demo = NULL;
  size_t i;
  for (i = 0; i < 4; ++i) {
    poses[7 * i] = 0.01 * (double)i;
    poses[7 * i + 3] = 1.0; /* qw */
  }
  CHECK_STATUS(dp_demo_from_poses(poses, NULL, 4, &demo), DP_OK);
  return demo;
}

static dp_mesh *make_mesh(void) {
  const double v[] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  const uint32_t t[] = {0, 1, 2};
  dp_mesh *mesh = NULL;
  CHECK_STATUS(dp_mesh_from_arrays(v, 3, t, 1, &mesh), DP_OK);
  return mesh;
}

static void destroyed_handles(void) {
  double out[7];
  size_t count = 0;
  dp_ranking *ranking = NULL;
  dp_demo *demo = make_demo();
  CHECK(dp_demo_count(demo) == 4);
  dp_demo_destroy(demo);

  /* Status calls: INVALID_ARGUMENT, naming the parameter and the type. */
  CHECK_STATUS(dp_demo_poses(demo, out, 1, &count), DP_ERR_INVALID_ARGUMENT);
  CHECK_MESSAGE("dp_demo_poses: demo is not a live dp_demo (already destroyed");
  CHECK_STATUS(dp_demo_rank(demo, NULL, &ranking), DP_ERR_INVALID_ARGUMENT);
  CHECK(ranking == NULL);
  /* Getters: the NULL answer, and the reason in dp_last_error. */
  dp_clear_error();
  CHECK(dp_demo_count(demo) == 0);
  CHECK_MESSAGE("dp_demo_count: the handle is not a live dp_demo");
  CHECK(dp_demo_has_times(demo) == 0);
  dp_clear_error();
  CHECK(dp_demo_count(NULL) == 0);
  CHECK_MESSAGE("dp_demo_count: the handle is NULL");
  /* A second destroy frees nothing (it would be a double free). */
  dp_demo_destroy(demo);
  dp_demo_destroy(NULL);
}

static void wrong_type_and_foreign_pointers(void) {
  double out[7];
  size_t count = 0;
  dp_mesh *mesh = make_mesh();
  dp_demo *demo = make_demo();
  double not_a_handle[16] = {0};

  CHECK_STATUS(dp_demo_poses((const dp_demo *)mesh, out, 1, &count), DP_ERR_INVALID_ARGUMENT);
  CHECK_MESSAGE("demo is a dp_mesh, not a dp_demo");
  CHECK(dp_mesh_triangle_count((const dp_mesh *)demo) == 0);
  CHECK_MESSAGE("the handle is a dp_demo, not a dp_mesh");
  CHECK_STATUS(dp_demo_poses((const dp_demo *)not_a_handle, out, 1, &count),
               DP_ERR_INVALID_ARGUMENT);
  CHECK_MESSAGE("not a live dp_demo");
  /* Destroying through the wrong function frees nothing; the handle stays usable. */
  dp_demo_destroy((dp_demo *)mesh);
  CHECK(dp_mesh_triangle_count(mesh) == 1);
  dp_mesh_destroy((dp_mesh *)not_a_handle);

  /* NULL stays NULL_POINTER. */
  CHECK_STATUS(dp_demo_poses(NULL, out, 1, &count), DP_ERR_NULL_POINTER);
  CHECK_MESSAGE("demo is NULL");
  dp_mesh_destroy(mesh);
  dp_demo_destroy(demo);
}

/* Handles passed between objects: a scene keeps its own reference to a mesh, so the
 * mesh handle may be destroyed; a scene given a destroyed mesh refuses it. */
static void handles_inside_calls(void) {
  const double identity[7] = {0, 0, 0, 1, 0, 0, 0};
  dp_scene *scene = NULL;
  dp_mesh *mesh = make_mesh();
  dp_mesh *dead = make_mesh();
  CHECK_STATUS(dp_scene_create(NULL, &scene), DP_OK);
  /* Destroyed after the scene is made: a handle made later may reuse its memory, and
   * is then that handle (the limit of any check that keeps no state in the caller). */
  dp_mesh_destroy(dead);
  CHECK_STATUS(dp_scene_add_obstacle(scene, "wall", mesh, identity), DP_OK);
  CHECK_STATUS(dp_scene_add_obstacle(scene, "ghost", dead, identity), DP_ERR_INVALID_ARGUMENT);
  CHECK_MESSAGE("mesh is not a live dp_mesh");
  dp_mesh_destroy(mesh);
  CHECK(dp_scene_obstacle_count(scene) == 1);
  dp_scene_destroy(scene);
  CHECK(dp_scene_obstacle_count(scene) == 0);
  CHECK_MESSAGE("not a live dp_scene");
}

/* The tracker is made inside the vision module and checked by it against the core's
 * record: the core knows it (a dp_tracker passed as a dp_demo is named), and after
 * destruction the module refuses it. */
static void vision_module_handles(void) {
  const char *cams[1] = {CAMERA};
  double out[7];
  size_t count = 0;
  dp_tracker *tracker = NULL;
  CHECK_STATUS(dp_tracker_create(cams, NULL, 1, OBJECTS, NULL, &tracker), DP_OK);
  if (!tracker) return;
  CHECK(dp_tracker_camera_count(tracker) == 1);
  CHECK_STATUS(dp_demo_poses((const dp_demo *)tracker, out, 1, &count), DP_ERR_INVALID_ARGUMENT);
  CHECK_MESSAGE("demo is a dp_tracker, not a dp_demo");
  dp_tracker_destroy(tracker);
  CHECK_STATUS(dp_tracker_flush(tracker), DP_ERR_INVALID_ARGUMENT);
  CHECK_MESSAGE("tracker is not a live dp_tracker");
  CHECK(dp_tracker_frame_count(tracker) == 0);
  dp_tracker_destroy(tracker); /* ignored */
}

int main(void) {
  destroyed_handles();
  wrong_type_and_foreign_pointers();
  handles_inside_calls();
  vision_module_handles();
  return dp_test_finish("capi_handles");
}
