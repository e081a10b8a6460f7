/* C API: the trajectory files (dp_trajectory_write_json / _csv), the velocity and
 * acceleration scaling of the timing, and MoveIt's joint_limits.yaml
 * (dp_robot_def.joint_limits_path): good files, and bad ones naming file, line and key. */
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>

#include "check.h"

#define UR5E DEMOPLAN_SOURCE_DIR "/examples/robots/ur5e_like.urdf"
#define NEXTAGE DEMOPLAN_SOURCE_DIR "/examples/robots/nextage_like.urdf"
#define PI 3.141592653589793

static const double path[18] = {0,    -1,  1,   -1,  1,    0,   0.5,  -1.2, 1.3,
                                -0.8, 1.1, 0.2, 1.0, -0.9, 1.0, -1.0, 0.9,  0.4};
static const double acc[6] = {2, 2, 2, 4, 4, 4};

static char *read_text(const char *file) {
  FILE *f = fopen(file, "rb");
  char *text;
  long n;
  if (!f) return NULL;
  fseek(f, 0, SEEK_END);
  n = ftell(f);
  fseek(f, 0, SEEK_SET);
  text = malloc((size_t)n + 1);
  if (fread(text, 1, (size_t)n, f) != (size_t)n) n = 0;
  text[n] = 0;
  fclose(f);
  return text;
}

static size_t occurrences(const char *text, const char *needle) {
  size_t n = 0;
  const char *p = text;
  while ((p = strstr(p, needle)) != NULL) {
    ++n;
    p += strlen(needle);
  }
  return n;
}

static dp_robot *load_ur5e(const char *joint_limits) {
  dp_robot *r = NULL;
  dp_robot_def def;
  dp_robot_def_init(&def);
  def.base_link = "base";
  def.tip_link = "tool0";
  def.joint_limits_path = joint_limits;
  CHECK_STATUS(dp_robot_load_urdf(UR5E, &def, &r), DP_OK);
  return r;
}

static double max_abs(const double *v, size_t n) {
  double m = 0;
  size_t i;
  for (i = 0; i < n; ++i)
    if (fabs(v[i]) > m) m = fabs(v[i]);
  return m;
}

/* Writers: JSON and CSV of a timed UR5e path, then bad inputs. */
static void test_writers(void) {
  dp_robot *r = load_ur5e(NULL);
  dp_timing_def def;
  dp_trajectory *t = NULL;
  char *text, *line;
  size_t n;
  dp_timing_def_init(&def);
  CHECK(def.velocity_scaling == 1.0 && def.acceleration_scaling == 1.0);
  def.max_acceleration = acc;
  def.velocity_scaling = 0.5;
  CHECK_STATUS(dp_robot_time_parameterize(r, path, 3, &def, &t), DP_OK);
  n = dp_trajectory_count(t);
  CHECK(n > 10);

  CHECK_STATUS(dp_trajectory_write_json(t, "trajectory_file_test.json"), DP_OK);
  text = read_text("trajectory_file_test.json");
  CHECK(text != NULL);
  if (text) {
    CHECK(strstr(text, "\"format\": \"demoplan.trajectory\"") != NULL);
    CHECK(strstr(text, "\"version\": 2") != NULL);
    CHECK(strstr(text, "\"robot\": \"ur5e_like\"") != NULL ||
          strstr(text, "\"robot\": \"") != NULL);
    CHECK(strstr(text, "\"base_link\": \"base\"") != NULL);
    CHECK(strstr(text, "\"tip_link\": \"tool0\"") != NULL);
    CHECK(strstr(text, "\"world_T_base\": null") != NULL); /* no scene placement here */
    CHECK(strstr(text, "\"grasp\": null") != NULL);
    CHECK(strstr(text, "\"velocity\": 0.5") != NULL);
    CHECK(strstr(text, "\"acceleration\": 1.0") != NULL);
    CHECK(strstr(text, "\"velocity_from\": \"urdf\"") != NULL);
    CHECK(strstr(text, "\"acceleration_from\": \"def\"") != NULL);
    CHECK(strstr(text, "\"elbow_joint\"") != NULL);
    CHECK(occurrences(text, "\"time_from_start\": {") == n);
    CHECK(occurrences(text, "\"nanosec\":") == n + 1); /* + header.stamp */
    CHECK(occurrences(text, "\"seconds\":") == n);
    /* The second point at 100 Hz: 0.01 s = 0 s + 10^7 ns. */
    CHECK(strstr(text, "\"sec\": 0,\n    \"nanosec\": 10000000") != NULL);
    free(text);
  }

  CHECK_STATUS(dp_trajectory_write_csv(t, "trajectory_file_test.csv"), DP_OK);
  text = read_text("trajectory_file_test.csv");
  CHECK(text != NULL);
  if (text) {
    CHECK(strncmp(text, "time_from_start,position.shoulder_pan_joint,", 44) == 0);
    CHECK(strstr(text, ",velocity.shoulder_pan_joint,") != NULL);
    CHECK(strstr(text, ",acceleration.wrist_3_joint\n") != NULL);
    CHECK(occurrences(text, "\n") == n + 1);
    line = strchr(text, '\n') + 1;
    CHECK(occurrences(line, ",") == n * 18);
    { /* first point: time 0 at the first waypoint, at rest */
      char *p = line;
      size_t k;
      CHECK(strtod(p, &p) == 0.0);
      for (k = 0; k < 18; ++k) {
        CHECK(*p == ',');
        CHECK_NEAR(strtod(p + 1, &p), k < 6 ? path[k] : 0.0, k < 12 ? 1e-12 : 10.0);
      }
      CHECK(*p == '\n');
    }
    free(text);
  }

  /* Bad input: NULL, a folder that does not exist, a folder as the file. */
  CHECK_STATUS(dp_trajectory_write_json(NULL, "x.json"), DP_ERR_NULL_POINTER);
  CHECK_MESSAGE("trajectory");
  CHECK_STATUS(dp_trajectory_write_json(t, NULL), DP_ERR_NULL_POINTER);
  CHECK_MESSAGE("file");
  CHECK_STATUS(dp_trajectory_write_csv(NULL, "x.csv"), DP_ERR_NULL_POINTER);
  CHECK_STATUS(dp_trajectory_write_csv(t, NULL), DP_ERR_NULL_POINTER);
  CHECK_STATUS(dp_trajectory_write_json(t, "/nonexistent_dir/t.json"), DP_ERR_IO);
  CHECK_MESSAGE("/nonexistent_dir/t.json");
  CHECK_STATUS(dp_trajectory_write_csv(t, "/nonexistent_dir/t.csv"), DP_ERR_IO);
  CHECK_MESSAGE("/nonexistent_dir/t.csv");
  CHECK_STATUS(dp_trajectory_write_json(t, "."), DP_ERR_IO);
  CHECK(dp_trajectory_count(t) == n); /* unchanged */
  remove("trajectory_file_test.json");
  remove("trajectory_file_test.csv");
  dp_trajectory_destroy(t);
  dp_robot_destroy(r);
}

/* An unsolved dp_plan_robot result has no points: nothing to write. */
static int stop_now(void *user) {
  (void)user;
  return 1;
}

static void test_empty_trajectory(void) {
  dp_robot_def rdef;
  dp_robot *r = NULL;
  dp_scene *scene = NULL;
  dp_trajectory *t = NULL;
  dp_robot_plan_def def;
  dp_robot_plan_report rep;
  const double pose[7] = {0, 0, 0.1, 1, 0, 0, 0};
  dp_robot_def_init(&rdef);
  rdef.base_link = "WAIST";
  rdef.tip_link = "RARM_JOINT5_Link";
  CHECK_STATUS(dp_robot_load_urdf(NEXTAGE, &rdef, &r), DP_OK);
  CHECK_STATUS(dp_scene_load(DEMOPLAN_SOURCE_DIR "/examples/scenes/l_insertion/scene.json", &scene),
               DP_OK);
  dp_robot_plan_def_init(&def);
  CHECK(def.velocity_scaling == 1.0 && def.acceleration_scaling == 1.0);
  def.should_stop = stop_now;
  CHECK_STATUS(dp_plan_robot(r, scene, pose, 1, &def, &t), DP_OK);
  CHECK_STATUS(dp_trajectory_plan_report(t, &rep), DP_OK);
  CHECK(rep.outcome != DP_ROBOT_PLAN_SOLVED);
  CHECK(dp_trajectory_count(t) == 0);
  CHECK_STATUS(dp_trajectory_write_json(t, "empty_test.json"), DP_ERR_INVALID_STATE);
  CHECK_MESSAGE("no points");
  CHECK_STATUS(dp_trajectory_write_csv(t, "empty_test.csv"), DP_ERR_INVALID_STATE);
  CHECK(fopen("empty_test.json", "rb") == NULL);
  dp_trajectory_destroy(t);

  /* Scaling factors outside (0, 1] and the empty path, by name. */
  def.should_stop = NULL;
  def.velocity_scaling = 0;
  CHECK_STATUS(dp_plan_robot(r, scene, pose, 1, &def, &t), DP_ERR_OUT_OF_RANGE);
  CHECK_MESSAGE("def->velocity_scaling");
  def.velocity_scaling = 1;
  def.acceleration_scaling = 1.5;
  CHECK_STATUS(dp_plan_robot(r, scene, pose, 1, &def, &t), DP_ERR_OUT_OF_RANGE);
  CHECK_MESSAGE("def->acceleration_scaling");
  def.acceleration_scaling = 1;
  CHECK_STATUS(dp_plan_robot(r, scene, pose, 0, &def, &t), DP_ERR_TOO_FEW_POSES);
  CHECK_MESSAGE("the object path is empty");
  CHECK(t == NULL);
  dp_scene_destroy(scene);
  dp_robot_destroy(r);
}

/* Scaling: velocity by k and acceleration by k^2 stretches the time-optimal timing by
 * 1 / k; every sample stays within the scaled limits. An older, shorter def (without
 * the scaling fields) keeps the default scaling 1. */
static void test_scaling(void) {
  dp_robot *r = load_ur5e(NULL);
  dp_timing_def def;
  dp_trajectory *full = NULL, *slow = NULL, *old = NULL;
  double *vel, *accel;
  size_t n, i, j;
  dp_timing_def_init(&def);
  def.max_acceleration = acc;
  CHECK_STATUS(dp_robot_time_parameterize(r, path, 3, &def, &full), DP_OK);
  def.velocity_scaling = 0.5;
  def.acceleration_scaling = 0.25;
  CHECK_STATUS(dp_robot_time_parameterize(r, path, 3, &def, &slow), DP_OK);
  CHECK_NEAR(dp_trajectory_duration(slow), 2 * dp_trajectory_duration(full),
             0.01 * dp_trajectory_duration(full));
  n = dp_trajectory_count(slow);
  vel = malloc(6 * n * sizeof *vel);
  accel = malloc(6 * n * sizeof *accel);
  CHECK_STATUS(dp_trajectory_velocities(slow, vel, n, &n), DP_OK);
  CHECK_STATUS(dp_trajectory_accelerations(slow, accel, n, &n), DP_OK);
  for (i = 0; i < n; ++i)
    for (j = 0; j < 6; ++j) {
      CHECK(fabs(vel[6 * i + j]) <= 0.5 * PI * (1 + 1e-9));
      CHECK(fabs(accel[6 * i + j]) <= 0.25 * acc[j] * (1 + 1e-9));
    }
  CHECK(max_abs(vel, 6 * n) > 0);
  free(vel);
  free(accel);
  def.struct_size = (uint32_t)offsetof(dp_timing_def, velocity_scaling);
  CHECK_STATUS(dp_robot_time_parameterize(r, path, 3, &def, &old), DP_OK);
  CHECK_NEAR(dp_trajectory_duration(old), dp_trajectory_duration(full), 1e-12);
  dp_trajectory_destroy(old); /* the failing calls below set old to NULL */
  old = NULL;
  def.struct_size = sizeof def;
  def.velocity_scaling = -0.5;
  CHECK_STATUS(dp_robot_time_parameterize(r, path, 3, &def, &old), DP_ERR_OUT_OF_RANGE);
  CHECK_MESSAGE("def->velocity_scaling");
  CHECK(old == NULL);
  def.velocity_scaling = 1.0;
  def.acceleration_scaling = 0;
  CHECK_STATUS(dp_robot_time_parameterize(r, path, 3, &def, &old), DP_ERR_OUT_OF_RANGE);
  CHECK_MESSAGE("def->acceleration_scaling");
  dp_trajectory_destroy(full);
  dp_trajectory_destroy(slow);
  dp_robot_destroy(r);
}

/* joint_limits.yaml: velocity overrides, acceleration limits the timing then needs no
 * def for, the default scaling factors; errors naming file, line and key. */
static void test_joint_limits(void) {
  const char *good =
      "# MoveIt Setup Assistant style\n"
      "---\n"
      "default_velocity_scaling_factor: 0.5\n"
      "default_acceleration_scaling_factor: 0.25   # comment after a value\n"
      "joint_limits:\n"
      "  shoulder_pan_joint:\n"
      "    has_velocity_limits: true\n"
      "    max_velocity: 1.5\n"
      "    has_acceleration_limits: true\n"
      "    max_acceleration: 3\n"
      "  shoulder_lift_joint:\n"
      "    has_velocity_limits: false\n"
      "    max_velocity: 0\n"
      "    has_acceleration_limits: true\n"
      "    max_acceleration: 2.5\n"
      "    has_position_limits: false\n"
      "  elbow_joint: {}\n";
  char text[2048];
  const char *names[6] = {"shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint",
                          "wrist_1_joint",      "wrist_2_joint",       "wrist_3_joint"};
  dp_robot *r = NULL;
  dp_robot_def rdef;
  double v[6], a[6], vs = 0, as = 0;
  dp_timing_def def;
  dp_trajectory *t = NULL;
  size_t j;

  /* Flow maps are outside the subset: the line and key are named. */
  write_text("joint_limits_test.yaml", good);
  dp_robot_def_init(&rdef);
  CHECK(rdef.joint_limits_path == NULL);
  rdef.base_link = "base";
  rdef.tip_link = "tool0";
  rdef.joint_limits_path = "joint_limits_test.yaml";
  CHECK_STATUS(dp_robot_load_urdf(UR5E, &rdef, &r), DP_ERR_PARSE);
  CHECK_MESSAGE("joint_limits_test.yaml:17: 'elbow_joint'");
  CHECK(r == NULL);

  /* Without the flow map: loads. */
  strcpy(text, good);
  *strstr(text, "  elbow_joint: {}\n") = 0;
  strcat(text, "  wrist_3_joint:\n    has_acceleration_limits: true\n    max_acceleration: 4\n");
  write_text("joint_limits_test.yaml", text);
  CHECK_STATUS(dp_robot_load_urdf(UR5E, &rdef, &r), DP_OK);
  CHECK_STATUS(dp_robot_chain_limits(r, v, a, 6), DP_OK);
  CHECK_NEAR(v[0], 1.5, 0);    /* from the file */
  CHECK_NEAR(v[1], PI, 1e-12); /* has_velocity_limits false: the URDF's */
  CHECK_NEAR(a[0], 3, 0);
  CHECK_NEAR(a[1], 2.5, 0);
  CHECK_NEAR(a[2], 0, 0); /* not in the file: none */
  CHECK_NEAR(a[5], 4, 0);
  CHECK_STATUS(dp_robot_chain_limits(r, v, NULL, 5), DP_ERR_INVALID_ARGUMENT);
  CHECK_STATUS(dp_robot_default_scaling(r, &vs, &as), DP_OK);
  CHECK_NEAR(vs, 0.5, 0);
  CHECK_NEAR(as, 0.25, 0);
  CHECK_STATUS(dp_robot_default_scaling(NULL, &vs, &as), DP_ERR_NULL_POINTER);
  /* Timing without def->max_acceleration: elbow_joint has none, named. */
  dp_timing_def_init(&def);
  CHECK_STATUS(dp_robot_time_parameterize(r, path, 3, &def, &t), DP_ERR_NULL_POINTER);
  CHECK_MESSAGE("elbow_joint");
  dp_robot_destroy(r);

  /* Every joint given: the timing takes the file's limits. */
  strcpy(text, "joint_limits:\n");
  for (j = 0; j < 6; ++j) {
    char entry[200];
    sprintf(entry,
            "  %s:\n    has_velocity_limits: true\n    max_velocity: %g\n"
            "    has_acceleration_limits: true\n    max_acceleration: %g\n",
            names[j], 1.0 + 0.1 * (double)j, 2.0 + (double)j);
    strcat(text, entry);
  }
  write_text("joint_limits_test.yaml", text);
  CHECK_STATUS(dp_robot_load_urdf(UR5E, &rdef, &r), DP_OK);
  CHECK_STATUS(dp_robot_default_scaling(r, &vs, &as), DP_OK);
  CHECK(vs == 1.0 && as == 1.0);
  CHECK_STATUS(dp_robot_time_parameterize(r, path, 3, &def, &t), DP_OK);
  {
    size_t n = dp_trajectory_count(t), i;
    double *vel = malloc(6 * n * sizeof *vel), *accel = malloc(6 * n * sizeof *accel);
    char *json;
    CHECK_STATUS(dp_trajectory_velocities(t, vel, n, &n), DP_OK);
    CHECK_STATUS(dp_trajectory_accelerations(t, accel, n, &n), DP_OK);
    for (i = 0; i < n; ++i)
      for (j = 0; j < 6; ++j) {
        CHECK(fabs(vel[6 * i + j]) <= (1.0 + 0.1 * (double)j) * (1 + 1e-9));
        CHECK(fabs(accel[6 * i + j]) <= (2.0 + (double)j) * (1 + 1e-9));
      }
    free(vel);
    free(accel);
    CHECK_STATUS(dp_trajectory_write_json(t, "joint_limits_test.json"), DP_OK);
    json = read_text("joint_limits_test.json");
    CHECK(json && occurrences(json, "\"velocity_from\": \"joint_limits\"") == 6);
    CHECK(json && occurrences(json, "\"acceleration_from\": \"joint_limits\"") == 6);
    free(json);
    remove("joint_limits_test.json");
  }
  dp_trajectory_destroy(t);
  dp_robot_destroy(r);

  /* Bad files: status and the line and key named. */
  {
    struct {
      const char *text;
      dp_status status;
      const char *message;
    } bad[] = {
        {"joint_limits:\n  elbow_joint:\n    max_velocty: 1\n", DP_ERR_PARSE,
         ":3: unknown key 'max_velocty'"},
        {"joint_limit:\n  elbow_joint:\n    max_velocity: 1\n", DP_ERR_PARSE,
         ":1: unknown key 'joint_limit'"},
        {"joint_limits:\n  elbow_joint:\n    has_velocity_limits: yes please\n", DP_ERR_PARSE,
         ":3: 'joint_limits.elbow_joint.has_velocity_limits' must be true or false"},
        {"joint_limits:\n  elbow_joint:\n    has_acceleration_limits: true\n    max_acceleration: "
         "fast\n",
         DP_ERR_PARSE, ":4: 'joint_limits.elbow_joint.max_acceleration' must be a number"},
        {"joint_limits:\n  elbow_joint:\n    has_acceleration_limits: true\n", DP_ERR_PARSE,
         ":3: joint 'elbow_joint': has_acceleration_limits is true but max_acceleration is "
         "missing"},
        {"joint_limits:\n  elbow_joint:\n    has_acceleration_limits: true\n    max_acceleration: "
         "-1\n",
         DP_ERR_OUT_OF_RANGE,
         ":4: 'joint_limits.elbow_joint.max_acceleration' is -1: it must be > 0"},
        {"joint_limits:\n  elbow_joint:\n    has_acceleration_limits: true\n    max_acceleration: "
         ".inf\n",
         DP_ERR_NOT_FINITE, ":4: 'joint_limits.elbow_joint.max_acceleration'"},
        {"joint_limits:\n  no_such_joint:\n    has_acceleration_limits: true\n    "
         "max_acceleration: 1\n",
         DP_ERR_UNKNOWN_NAME, ":2: 'no_such_joint' is not a joint of robot"},
        {"joint_limits:\n  elbow_joint:\n    max_velocity: 1\n    max_velocity: 2\n", DP_ERR_PARSE,
         ":4: duplicate key 'max_velocity' (first on line 3)"},
        {"joint_limits:\n  elbow_joint:\n\thas_velocity_limits: true\n", DP_ERR_PARSE, ":3: a tab"},
        {"joint_limits:\n  - elbow_joint\n", DP_ERR_PARSE, ":2: lists"},
        {"joint_limits:\n  elbow_joint:\n    has_velocity_limits: true\n   max_velocity: 1\n",
         DP_ERR_PARSE, ":4: the indentation of 'max_velocity' matches no enclosing map"},
        {"joint_limits:\n", DP_ERR_PARSE, ":1: 'joint_limits' has no value"},
        {"joint_limits: 3\n", DP_ERR_PARSE, ":1: 'joint_limits' must be a map"},
        {"default_velocity_scaling_factor: 1.5\n", DP_ERR_OUT_OF_RANGE,
         ":1: 'default_velocity_scaling_factor' is 1.5: it must be in (0, 1]"},
        {"# only a comment\n", DP_ERR_PARSE, "empty"},
        {"joint_limits:\n  elbow_joint:\n    max_velocity 1\n", DP_ERR_PARSE,
         ":3: expected 'key: value'"},
    };
    size_t i;
    for (i = 0; i < sizeof bad / sizeof bad[0]; ++i) {
      write_text("joint_limits_test.yaml", bad[i].text);
      r = (dp_robot *)1;
      CHECK_STATUS(dp_robot_load_urdf(UR5E, &rdef, &r), bad[i].status);
      CHECK_MESSAGE("joint_limits_test.yaml");
      CHECK_MESSAGE(bad[i].message);
      CHECK(r == NULL);
    }
  }
  rdef.joint_limits_path = "/nonexistent/joint_limits.yaml";
  CHECK_STATUS(dp_robot_load_urdf(UR5E, &rdef, &r), DP_ERR_IO);
  CHECK_MESSAGE("/nonexistent/joint_limits.yaml");
  rdef.joint_limits_path = ".";
  CHECK_STATUS(dp_robot_load_urdf(UR5E, &rdef, &r), DP_ERR_IO);
  /* An older, shorter robot def (without joint_limits_path) still loads. */
  rdef.struct_size = (uint32_t)offsetof(dp_robot_def, joint_limits_path);
  CHECK_STATUS(dp_robot_load_urdf(UR5E, &rdef, &r), DP_OK);
  CHECK_STATUS(dp_robot_chain_limits(r, NULL, a, 6), DP_OK);
  CHECK(a[0] == 0);
  dp_robot_destroy(r);
  remove("joint_limits_test.yaml");
}

int main(void) {
  test_writers();
  test_empty_trajectory();
  test_scaling();
  test_joint_limits();
  return dp_test_finish("capi_trajectory_file");
}
