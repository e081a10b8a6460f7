/* C API: meshes and scenes built by hand, collision queries, and every bad input. */
#include <stdint.h>
#include <stdlib.h>

#include "check.h"

/* A cube of side 1 centred on the origin: 8 corners (bit k of i gives axis k), 12 triangles. */
static double cube_v[24];
static const uint32_t cube_t[36] = {0, 4, 6, 0, 6, 2, 1, 3, 7, 1, 7, 5, 0, 1, 5, 0, 5, 4,
                                    2, 6, 7, 2, 7, 3, 0, 2, 3, 0, 3, 1, 4, 5, 7, 4, 7, 6};

static void make_cube(void) {
  int i, k;
  for (i = 0; i < 8; ++i)
    for (k = 0; k < 3; ++k) cube_v[3 * i + k] = ((i >> k) & 1) - 0.5;
}

static void pose_at(double p[7], double x, double y, double z) {
  p[0] = x;
  p[1] = y;
  p[2] = z;
  p[3] = 1;
  p[4] = p[5] = p[6] = 0;
}

static void write_file(const char *path, const char *text) {
  FILE *f = fopen(path, "w");
  if (!f) {
    perror(path);
    exit(2);
  }
  fputs(text, f);
  fclose(f);
}

static void test_meshes(void) {
  dp_mesh *m = NULL, *other = (dp_mesh *)1;
  dp_mesh_load_def def;
  double lo[3], hi[3], v[24], bad_v[24];
  uint32_t t[36], bad_t[36];
  size_t count = 0;

  /* From arrays. */
  CHECK_STATUS(dp_mesh_from_arrays(NULL, 8, cube_t, 12, &other), DP_ERR_NULL_POINTER);
  CHECK(other == NULL);
  CHECK_STATUS(dp_mesh_from_arrays(cube_v, 8, NULL, 12, &m), DP_ERR_NULL_POINTER);
  CHECK_STATUS(dp_mesh_from_arrays(cube_v, 8, cube_t, 12, NULL), DP_ERR_NULL_POINTER);
  CHECK_STATUS(dp_mesh_from_arrays(cube_v, 8, cube_t, 0, &m), DP_ERR_BAD_MESH);
  memcpy(bad_t, cube_t, sizeof cube_t);
  bad_t[20] = 8;
  CHECK_STATUS(dp_mesh_from_arrays(cube_v, 8, bad_t, 12, &m), DP_ERR_BAD_MESH);
  CHECK_MESSAGE("indices[20]");
  memcpy(bad_v, cube_v, sizeof cube_v);
  bad_v[13] = NAN;
  CHECK_STATUS(dp_mesh_from_arrays(bad_v, 8, cube_t, 12, &m), DP_ERR_BAD_MESH);
  CHECK_MESSAGE("vertices[4]");
  CHECK(m == NULL);

  CHECK_STATUS(dp_mesh_from_arrays(cube_v, 8, cube_t, 12, &m), DP_OK);
  CHECK(dp_mesh_triangle_count(m) == 12);
  CHECK(dp_mesh_vertex_count(m) == 8);
  CHECK(dp_mesh_dropped_primitives(m) == 0);
  CHECK_STATUS(dp_mesh_bounds(m, lo, hi), DP_OK);
  CHECK(lo[0] == -0.5 && lo[2] == -0.5 && hi[1] == 0.5);
  CHECK_STATUS(dp_mesh_bounds(NULL, lo, hi), DP_ERR_NULL_POINTER);
  CHECK_STATUS(dp_mesh_bounds(m, NULL, hi), DP_ERR_NULL_POINTER);
  CHECK(dp_mesh_triangle_count(NULL) == 0 && dp_mesh_vertex_count(NULL) == 0);

  /* Buffers: size query, too small, exact. */
  CHECK_STATUS(dp_mesh_vertices(m, NULL, 0, &count), DP_OK);
  CHECK(count == 8);
  CHECK_STATUS(dp_mesh_vertices(m, v, 7, &count), DP_ERR_BUFFER_TOO_SMALL);
  CHECK(count == 8);
  CHECK_MESSAGE("capacity 7 < 8");
  CHECK_STATUS(dp_mesh_vertices(m, v, 8, &count), DP_OK);
  CHECK(memcmp(v, cube_v, sizeof v) == 0);
  CHECK_STATUS(dp_mesh_vertices(m, v, 8, NULL), DP_ERR_NULL_POINTER);
  CHECK_STATUS(dp_mesh_triangles(m, t, 11, &count), DP_ERR_BUFFER_TOO_SMALL);
  CHECK_STATUS(dp_mesh_triangles(m, t, 12, &count), DP_OK);
  CHECK(count == 12 && memcmp(t, cube_t, sizeof t) == 0);
  CHECK_STATUS(dp_mesh_triangles(NULL, t, 12, &count), DP_ERR_NULL_POINTER);
  dp_mesh_destroy(m);
  dp_mesh_destroy(NULL);
  m = NULL;

  /* From a file. */
  write_file("capi_tri.stl",
             "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 2 0 0\n"
             "vertex 0 4 0\nendloop\nendfacet\nendsolid t\n");
  dp_mesh_load_def_init(&def);
  CHECK(def.scale == 1.0 && def.up_axis == DP_UP_AXIS_KEEP);
  def.scale = 0.5;
  CHECK_STATUS(dp_mesh_load("capi_tri.stl", &def, &m), DP_OK);
  CHECK(dp_mesh_triangle_count(m) == 1);
  CHECK_STATUS(dp_mesh_bounds(m, lo, hi), DP_OK);
  CHECK(hi[0] == 1.0 && hi[1] == 2.0 && hi[2] == 0.0);
  dp_mesh_destroy(m);
  m = NULL;
  CHECK_STATUS(dp_mesh_load("capi_tri.stl", NULL, &m), DP_OK);
  dp_mesh_destroy(m);
  m = (dp_mesh *)1;
  CHECK_STATUS(dp_mesh_load("no_such_file.stl", NULL, &m), DP_ERR_IO);
  CHECK(m == NULL);
  CHECK_MESSAGE("no_such_file.stl");
  CHECK_STATUS(dp_mesh_load(NULL, NULL, &m), DP_ERR_NULL_POINTER);
  CHECK_STATUS(dp_mesh_load("capi_tri.stl", NULL, NULL), DP_ERR_NULL_POINTER);
  write_file("capi_tri.xyz", "1 2 3\n");
  CHECK_STATUS(dp_mesh_load("capi_tri.xyz", NULL, &m), DP_ERR_UNSUPPORTED);
  write_file("capi_empty.stl", "");
  CHECK_STATUS(dp_mesh_load("capi_empty.stl", NULL, &m), DP_ERR_PARSE);
  def.scale = 0.0;
  CHECK_STATUS(dp_mesh_load("capi_tri.stl", &def, &m), DP_ERR_OUT_OF_RANGE);
  def.scale = NAN;
  CHECK_STATUS(dp_mesh_load("capi_tri.stl", &def, &m), DP_ERR_OUT_OF_RANGE);
  def.scale = 1.0;
  def.up_axis = 7;
  CHECK_STATUS(dp_mesh_load("capi_tri.stl", &def, &m), DP_ERR_UNKNOWN_NAME);
  def.up_axis = DP_UP_AXIS_KEEP;
  def.struct_size = 3;
  CHECK_STATUS(dp_mesh_load("capi_tri.stl", &def, &m), DP_ERR_BAD_STRUCT_SIZE);
  def.struct_size = 4096;
  CHECK_STATUS(dp_mesh_load("capi_tri.stl", &def, &m), DP_ERR_BAD_STRUCT_SIZE);
  CHECK(m == NULL);
}

/* Two unit cubes at x = 0 and x = 4, a unit cube as the object. */
static dp_scene *make_scene(void) {
  dp_scene *s = NULL;
  dp_mesh *cube = NULL;
  double p[7], lo[3] = {-5, -5, -5}, hi[3] = {5, 5, 5};
  CHECK_STATUS(dp_scene_create(NULL, &s), DP_OK);
  CHECK_STATUS(dp_mesh_from_arrays(cube_v, 8, cube_t, 12, &cube), DP_OK);
  pose_at(p, 0, 0, 0);
  CHECK_STATUS(dp_scene_add_obstacle(s, "left", cube, p), DP_OK);
  pose_at(p, 4, 0, 0);
  CHECK_STATUS(dp_scene_add_obstacle(s, "right", cube, p), DP_OK);
  CHECK_STATUS(dp_scene_set_object(s, "peg", cube, NULL), DP_OK);
  dp_mesh_destroy(cube); /* the scene keeps its own reference */
  pose_at(p, 2, 0, 0);
  CHECK_STATUS(dp_scene_set_start(s, p), DP_OK);
  pose_at(p, 0, 0, 2);
  CHECK_STATUS(dp_scene_set_goal(s, p), DP_OK);
  CHECK_STATUS(dp_scene_set_bounds(s, lo, hi), DP_OK);
  return s;
}

static void test_editing(void) {
  dp_scene *s = NULL, *other = (dp_scene *)1;
  dp_scene_def def;
  dp_mesh *cube = NULL;
  dp_contact c;
  double p[7], q[7], lo[3] = {0, 0, 0}, hi[3] = {1, 1, 1};
  char long_name[80];

  dp_scene_def_init(&def);
  def.struct_size = 2;
  CHECK_STATUS(dp_scene_create(&def, &other), DP_ERR_BAD_STRUCT_SIZE);
  CHECK(other == NULL);
  CHECK_STATUS(dp_scene_create(NULL, NULL), DP_ERR_NULL_POINTER);
  dp_scene_def_init(&def);
  CHECK_STATUS(dp_scene_create(&def, &s), DP_OK);
  CHECK_STATUS(dp_mesh_from_arrays(cube_v, 8, cube_t, 12, &cube), DP_OK);
  pose_at(p, 0, 0, 0);

  /* NULLs, NaN, bad quaternions, bad names. */
  CHECK_STATUS(dp_scene_add_obstacle(NULL, "a", cube, p), DP_ERR_NULL_POINTER);
  CHECK_STATUS(dp_scene_add_obstacle(s, NULL, cube, p), DP_ERR_NULL_POINTER);
  CHECK_STATUS(dp_scene_add_obstacle(s, "a", NULL, p), DP_ERR_NULL_POINTER);
  CHECK_STATUS(dp_scene_add_obstacle(s, "a", cube, NULL), DP_ERR_NULL_POINTER);
  p[1] = NAN;
  CHECK_STATUS(dp_scene_add_obstacle(s, "a", cube, p), DP_ERR_NOT_FINITE);
  CHECK_MESSAGE("pose");
  p[1] = 0;
  p[3] = 0.5;
  CHECK_STATUS(dp_scene_add_obstacle(s, "a", cube, p), DP_ERR_BAD_QUATERNION);
  CHECK_MESSAGE("pose");
  p[3] = 0;
  CHECK_STATUS(dp_scene_set_start(s, p), DP_ERR_BAD_QUATERNION); /* zero quaternion */
  p[3] = 1;
  CHECK_STATUS(dp_scene_add_obstacle(s, "", cube, p), DP_ERR_INVALID_ARGUMENT);
  memset(long_name, 'n', sizeof long_name - 1);
  long_name[sizeof long_name - 1] = 0;
  CHECK_STATUS(dp_scene_add_obstacle(s, long_name, cube, p), DP_ERR_INVALID_ARGUMENT);
  CHECK_MESSAGE("1..63");
  CHECK_STATUS(dp_scene_add_obstacle(s, "a", cube, p), DP_OK);
  CHECK_STATUS(dp_scene_add_obstacle(s, "a", cube, p), DP_ERR_INVALID_ARGUMENT);
  CHECK_MESSAGE("'a' already exists");
  CHECK(dp_scene_obstacle_count(s) == 1);
  q[0] = INFINITY;
  CHECK_STATUS(dp_scene_set_object(s, "peg", cube, q), DP_ERR_NOT_FINITE);
  CHECK_MESSAGE("mesh_pose");
  CHECK(dp_scene_object_name(s) == NULL && dp_scene_object_triangles(s) == 0);
  lo[1] = NAN;
  CHECK_STATUS(dp_scene_set_bounds(s, lo, hi), DP_ERR_NOT_FINITE);
  CHECK_MESSAGE("min_xyz");
  lo[1] = 1;
  CHECK_STATUS(dp_scene_set_bounds(s, lo, hi), DP_ERR_OUT_OF_RANGE);
  CHECK_MESSAGE("bounds on y");
  CHECK_STATUS(dp_scene_set_bounds(s, NULL, hi), DP_ERR_NULL_POINTER);

  /* Wrong state: nothing to read yet, queries need a commit, commit needs everything. */
  CHECK_STATUS(dp_scene_start(s, q), DP_ERR_INVALID_STATE);
  CHECK_STATUS(dp_scene_goal(s, q), DP_ERR_INVALID_STATE);
  CHECK_STATUS(dp_scene_bounds(s, lo, hi), DP_ERR_INVALID_STATE);
  CHECK_STATUS(dp_scene_check_pose(s, p, &c), DP_ERR_INVALID_STATE);
  CHECK_MESSAGE("not committed");
  CHECK_STATUS(dp_scene_distance(s, p, &c), DP_ERR_INVALID_STATE);
  CHECK_STATUS(dp_scene_validate(s), DP_ERR_INVALID_STATE);
  CHECK_STATUS(dp_scene_commit(s), DP_ERR_INVALID_STATE);
  CHECK_MESSAGE("object, start, goal, bounds");
  CHECK_STATUS(dp_scene_set_object(s, "peg", cube, NULL), DP_OK);
  CHECK_STATUS(dp_scene_set_start(s, p), DP_OK);
  CHECK_STATUS(dp_scene_commit(s), DP_ERR_INVALID_STATE);
  CHECK_MESSAGE("no goal, bounds");
  CHECK(dp_scene_is_committed(s) == 0);
  CHECK_STATUS(dp_scene_set_goal(s, p), DP_OK);
  lo[1] = 0;
  CHECK_STATUS(dp_scene_set_bounds(s, lo, hi), DP_OK);
  CHECK_STATUS(dp_scene_commit(NULL), DP_ERR_NULL_POINTER);
  CHECK_STATUS(dp_scene_commit(s), DP_OK);
  CHECK(dp_scene_is_committed(s) == 1 && dp_scene_is_committed(NULL) == 0);

  /* A committed scene is frozen. */
  CHECK_STATUS(dp_scene_commit(s), DP_ERR_INVALID_STATE);
  CHECK_STATUS(dp_scene_add_obstacle(s, "b", cube, p), DP_ERR_INVALID_STATE);
  CHECK_MESSAGE("committed");
  CHECK_STATUS(dp_scene_add_obstacle(s, "b", cube, NULL), DP_ERR_INVALID_STATE);
  CHECK_STATUS(dp_scene_set_object(s, "x", cube, NULL), DP_ERR_INVALID_STATE);
  CHECK_STATUS(dp_scene_set_start(s, p), DP_ERR_INVALID_STATE);
  CHECK_STATUS(dp_scene_set_goal(s, p), DP_ERR_INVALID_STATE);
  CHECK_STATUS(dp_scene_set_bounds(s, lo, hi), DP_ERR_INVALID_STATE);
  CHECK(dp_scene_obstacle_count(s) == 1);
  /* Start sits on the obstacle: validation names it. */
  CHECK_STATUS(dp_scene_validate(s), DP_ERR_IN_COLLISION);
  CHECK_MESSAGE("start pose");
  CHECK_MESSAGE("'a'");
  CHECK_STATUS(dp_scene_validate(NULL), DP_ERR_NULL_POINTER);
  dp_mesh_destroy(cube);
  dp_scene_destroy(s);
  dp_scene_destroy(NULL);
}

static void test_queries(void) {
  dp_scene *s = make_scene();
  dp_contact c;
  double p[7], lo[3], hi[3], got[7];
  size_t tri = 0;
  CHECK_STATUS(dp_scene_commit(s), DP_OK);
  CHECK_STATUS(dp_scene_validate(s), DP_OK);

  /* Getters. */
  CHECK(dp_scene_obstacle_count(s) == 2 && dp_scene_obstacle_count(NULL) == 0);
  CHECK(strcmp(dp_scene_obstacle_name(s, 1), "right") == 0);
  CHECK(dp_scene_obstacle_name(s, 2) == NULL && dp_scene_obstacle_name(NULL, 0) == NULL);
  CHECK_STATUS(dp_scene_obstacle_info(s, 1, got, &tri), DP_OK);
  CHECK(got[0] == 4 && got[3] == 1 && tri == 12);
  CHECK_STATUS(dp_scene_obstacle_info(s, 0, NULL, NULL), DP_OK);
  CHECK_STATUS(dp_scene_obstacle_info(s, 2, got, &tri), DP_ERR_OUT_OF_RANGE);
  CHECK_MESSAGE("obstacle index 2");
  CHECK_STATUS(dp_scene_obstacle_info(NULL, 0, got, &tri), DP_ERR_NULL_POINTER);
  {
    /* The obstacle's mesh, shared: it outlives the scene's handle and reads as built. */
    dp_mesh *m = (dp_mesh *)1;
    double v[24];
    size_t n = 0;
    CHECK_STATUS(dp_scene_obstacle_mesh(s, 1, &m), DP_OK);
    CHECK(m != NULL && dp_mesh_triangle_count(m) == 12 && dp_mesh_vertex_count(m) == 8);
    CHECK_STATUS(dp_mesh_vertices(m, v, 8, &n), DP_OK);
    CHECK(n == 8 && v[0] == cube_v[0] && v[23] == cube_v[23]);
    dp_mesh_destroy(m);
    m = (dp_mesh *)1;
    CHECK_STATUS(dp_scene_obstacle_mesh(s, 2, &m), DP_ERR_OUT_OF_RANGE);
    CHECK(m == NULL);
    CHECK_MESSAGE("obstacle index 2");
    CHECK_STATUS(dp_scene_obstacle_mesh(NULL, 0, &m), DP_ERR_NULL_POINTER);
    CHECK_STATUS(dp_scene_obstacle_mesh(s, 0, NULL), DP_ERR_NULL_POINTER);
  }
  CHECK(strcmp(dp_scene_object_name(s), "peg") == 0 && dp_scene_object_triangles(s) == 12);
  CHECK_STATUS(dp_scene_start(s, got), DP_OK);
  CHECK(got[0] == 2 && got[3] == 1);
  CHECK_STATUS(dp_scene_goal(s, got), DP_OK);
  CHECK(got[2] == 2);
  CHECK_STATUS(dp_scene_goal(s, NULL), DP_OK);
  CHECK_STATUS(dp_scene_start(NULL, got), DP_ERR_NULL_POINTER);
  CHECK_STATUS(dp_scene_bounds(s, lo, hi), DP_OK);
  CHECK(lo[0] == -5 && hi[2] == 5);
  CHECK_STATUS(dp_scene_bounds(s, NULL, hi), DP_OK);

  /* Collision: free between the cubes, hitting the right one, exact distance. */
  pose_at(p, 2, 0, 0);
  CHECK_STATUS(dp_scene_check_pose(s, p, &c), DP_OK);
  CHECK(c.colliding == 0 && c.obstacle_index == -1 && isnan(c.distance) &&
        isnan(c.point_object[0]));
  CHECK_STATUS(dp_scene_distance(s, p, &c), DP_OK);
  CHECK(c.colliding == 0);
  CHECK_NEAR(c.distance, 1.0, 1e-9);
  pose_at(p, 2.6, 0, 0);
  CHECK_STATUS(dp_scene_distance(s, p, &c), DP_OK);
  CHECK(c.obstacle_index == 1);
  CHECK_NEAR(c.distance, 0.4, 1e-9);
  CHECK_NEAR(c.point_object[0], 3.1, 1e-9);
  CHECK_NEAR(c.point_obstacle[0], 3.5, 1e-9);
  pose_at(p, 3.2, 0, 0);
  CHECK_STATUS(dp_scene_check_pose(s, p, &c), DP_OK);
  CHECK(c.colliding == 1 && c.obstacle_index == 1);
  CHECK_STATUS(dp_scene_distance(s, p, &c), DP_OK);
  CHECK(c.colliding == 1 && c.obstacle_index == 1 && c.distance == 0.0);
  CHECK(isnan(c.point_object[0]) && isnan(c.point_obstacle[2]));

  /* Bad query arguments leave the output untouched. */
  c.obstacle_index = 77;
  CHECK_STATUS(dp_scene_check_pose(NULL, p, &c), DP_ERR_NULL_POINTER);
  CHECK_STATUS(dp_scene_check_pose(s, NULL, &c), DP_ERR_NULL_POINTER);
  CHECK_STATUS(dp_scene_check_pose(s, p, NULL), DP_ERR_NULL_POINTER);
  p[0] = NAN;
  CHECK_STATUS(dp_scene_check_pose(s, p, &c), DP_ERR_NOT_FINITE);
  CHECK_MESSAGE("pose");
  p[0] = 0;
  p[4] = 1; /* qw = 1, qx = 1: norm sqrt(2) */
  CHECK_STATUS(dp_scene_check_pose(s, p, &c), DP_ERR_BAD_QUATERNION);
  CHECK_STATUS(dp_scene_distance(s, p, &c), DP_ERR_BAD_QUATERNION);
  CHECK(c.obstacle_index == 77);
  dp_scene_destroy(s);
}

static void test_load(void) {
  dp_scene *s = (dp_scene *)1;
  char path[1024];
  write_file("capi_bad_scene.json", "{\"units\": \"furlong\"}");
  CHECK_STATUS(dp_scene_load("capi_bad_scene.json", &s), DP_ERR_UNKNOWN_NAME);
  CHECK(s == NULL);
  CHECK_MESSAGE("units");
  CHECK_STATUS(dp_scene_load("no_such_scene.json", &s), DP_ERR_IO);
  CHECK_STATUS(dp_scene_load(NULL, &s), DP_ERR_NULL_POINTER);
  CHECK_STATUS(dp_scene_load("capi_bad_scene.json", NULL), DP_ERR_NULL_POINTER);
  write_file("capi_tri.stl",
             "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 2 0 0\n"
             "vertex 0 4 0\nendloop\nendfacet\nendsolid t\n");
  write_file("capi_scene.json",
             "{\"units\": \"mm\", \"obstacles\": [{\"name\": \"floor\", \"mesh\": \"capi_tri.stl\","
             " \"pose\": {\"xyz\": [0, 0, 0]}}],"
             " \"object\": {\"name\": \"chip\", \"mesh\": \"capi_tri.stl\"},"
             " \"start\": {\"xyz\": [0, 0, 10], \"rpy_deg\": [0, 0, 0]},"
             " \"goal\": {\"xyz\": [0, 0, 5], \"quat_wxyz\": [1, 0, 0, 0]},"
             " \"bounds\": {\"min\": [-100, -100, -100], \"max\": [100, 100, 100]}}");
  CHECK_STATUS(dp_scene_load("capi_scene.json", &s), DP_OK);
  CHECK(dp_scene_is_committed(s) == 1);
  CHECK_STATUS(dp_scene_validate(s), DP_OK);
  dp_scene_destroy(s);
  s = NULL;
  /* The project's own L insertion scene, when present. */
  snprintf(path, sizeof path, "%s/examples/scenes/l_insertion/scene.json", DEMOPLAN_SOURCE_DIR);
  {
    FILE *f = fopen(path, "r");
    if (f) {
      fclose(f);
      CHECK_STATUS(dp_scene_load(path, &s), DP_OK);
      CHECK(dp_scene_obstacle_count(s) >= 1);
      dp_scene_destroy(s);
    }
  }
}

static void test_constraints(void) {
  dp_scene *s = NULL;
  dp_scene_constraints c, got;
  const double DEG = 3.14159265358979323846 / 180.0;
  write_file("capi_tri2.stl",
             "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 2 0 0\n"
             "vertex 0 4 0\nendloop\nendfacet\nendsolid t\n");
  /* In the file: y locked, roll and yaw within 2 degrees, pitch within [-30, 10]. */
  write_file("capi_constrained.json",
             "{\"units\": \"mm\", \"obstacles\": [],"
             " \"object\": {\"name\": \"chip\", \"mesh\": \"capi_tri2.stl\"},"
             " \"start\": {\"xyz\": [0, 3, 10], \"rpy_deg\": [0, 0, 0]},"
             " \"goal\": {\"xyz\": [0, 3, 5], \"rpy_deg\": [1, -20, 0]},"
             " \"bounds\": {\"min\": [-100, -100, -100], \"max\": [100, 100, 100]},"
             " \"constraints\": {\"roll_deg\": [-2, 2], \"pitch_deg\": [-30, 10],"
             " \"yaw_deg\": [-2, 2], \"locked\": [\"y\"]}}");
  CHECK_STATUS(dp_scene_load("capi_constrained.json", &s), DP_OK);
  CHECK_STATUS(dp_scene_validate(s), DP_OK);
  memset(&got, 0, sizeof got);
  got.struct_size = sizeof got;
  CHECK_STATUS(dp_scene_get_constraints(s, &got), DP_OK);
  CHECK(got.frame == DP_FRAME_START);
  CHECK(got.locked == DP_AXIS_Y);
  CHECK(got.bounded == (DP_AXIS_ROLL | DP_AXIS_PITCH | DP_AXIS_YAW));
  CHECK(fabs(got.rpy_min[1] + 30 * DEG) < 1e-12 && fabs(got.rpy_max[1] - 10 * DEG) < 1e-12);
  dp_scene_destroy(s);
  s = NULL;
  /* A goal outside them: reported by validate, naming goal and the axis. */
  write_file("capi_constrained_bad.json",
             "{\"units\": \"mm\", \"obstacles\": [],"
             " \"object\": {\"name\": \"chip\", \"mesh\": \"capi_tri2.stl\"},"
             " \"start\": {\"xyz\": [0, 3, 10]}, \"goal\": {\"xyz\": [0, 4, 5]},"
             " \"bounds\": {\"min\": [-100, -100, -100], \"max\": [100, 100, 100]},"
             " \"constraints\": {\"locked\": [\"y\"]}}");
  CHECK_STATUS(dp_scene_load("capi_constrained_bad.json", &s), DP_OK);
  CHECK_STATUS(dp_scene_validate(s), DP_ERR_OUT_OF_BOUNDS);
  CHECK_MESSAGE("goal");
  CHECK_MESSAGE("y is locked");
  dp_scene_destroy(s);
  s = NULL;
  /* A misspelt key or axis is an error, not a silently free axis. */
  write_file("capi_constrained_typo.json",
             "{\"obstacles\": [], \"object\": {\"name\": \"c\", \"mesh\": \"capi_tri2.stl\"},"
             " \"start\": {\"xyz\": [0, 0, 0]}, \"goal\": {\"xyz\": [0, 0, 0]},"
             " \"bounds\": {\"min\": [-1, -1, -1], \"max\": [1, 1, 1]},"
             " \"constraints\": {\"yaw_degrees\": [-2, 2]}}");
  CHECK_STATUS(dp_scene_load("capi_constrained_typo.json", &s), DP_ERR_PARSE);
  CHECK_MESSAGE("yaw_degrees");
  write_file("capi_constrained_axis.json",
             "{\"obstacles\": [], \"object\": {\"name\": \"c\", \"mesh\": \"capi_tri2.stl\"},"
             " \"start\": {\"xyz\": [0, 0, 0]}, \"goal\": {\"xyz\": [0, 0, 0]},"
             " \"bounds\": {\"min\": [-1, -1, -1], \"max\": [1, 1, 1]},"
             " \"constraints\": {\"locked\": [\"w\"]}}");
  CHECK_STATUS(dp_scene_load("capi_constrained_axis.json", &s), DP_ERR_UNKNOWN_NAME);
  CHECK_MESSAGE("locked[0]");
  /* Setters: bad bits, bad ranges, a committed scene. */
  CHECK_STATUS(dp_scene_create(NULL, &s), DP_OK);
  dp_scene_constraints_init(&c);
  c.locked = 64;
  CHECK_STATUS(dp_scene_set_constraints(s, &c), DP_ERR_OUT_OF_RANGE);
  dp_scene_constraints_init(&c);
  c.bounded = DP_AXIS_YAW;
  c.rpy_min[2] = 0.2;
  c.rpy_max[2] = 0.1;
  CHECK_STATUS(dp_scene_set_constraints(s, &c), DP_ERR_OUT_OF_RANGE);
  CHECK_MESSAGE("yaw");
  c.rpy_max[2] = NAN;
  CHECK_STATUS(dp_scene_set_constraints(s, &c), DP_ERR_NOT_FINITE);
  c.rpy_min[2] = -0.1;
  c.rpy_max[2] = 0.1;
  CHECK_STATUS(dp_scene_set_constraints(s, &c), DP_OK);
  CHECK_STATUS(dp_scene_set_constraints(NULL, &c), DP_ERR_NULL_POINTER);
  got.struct_size = 3;
  CHECK_STATUS(dp_scene_get_constraints(s, &got), DP_ERR_BAD_STRUCT_SIZE);
  CHECK_STATUS(dp_scene_set_constraints(s, NULL), DP_OK); /* clears them */
  got.struct_size = sizeof got;
  CHECK_STATUS(dp_scene_get_constraints(s, &got), DP_OK);
  CHECK(got.bounded == 0 && got.locked == 0);
  dp_scene_destroy(s);
}

int main(void) {
  make_cube();
  test_constraints();
  test_meshes();
  test_editing();
  test_queries();
  test_load();
  return dp_test_finish("capi_scene");
}
