/*
 * demoplan.h - the only public header of demoplan.
 *
 * demoplan turns a human assembly demonstration into robot motion: pose arrays (or
 * marker images) in, ranked key poses, a collision-free object path and a timed joint
 * trajectory out. This header is C99, self-contained and ABI-stable within a major
 * version.
 *
 * Conventions (see docs/c-api.md for the long form):
 *  - Every fallible function returns dp_status: DP_OK (0) or a negative error code.
 *    On error, dp_last_error() returns a message for the calling thread that names the
 *    argument, index, row, column or field at fault, and every output handle is set to
 *    NULL. Objects passed in are never left changed by a failing call.
 *  - Poses are double[7] = x, y, z, qw, qx, qy, qz (metres, unit quaternion). Arrays of
 *    poses are n*7 doubles, row-major. Matrices are row-major. SI units everywhere.
 *  - Quaternions given as input must have a norm within 1e-6 of 1 (they are then
 *    renormalised); anything else is DP_ERR_BAD_QUATERNION.
 *  - Buffers: (out, capacity, count). *count always receives the number of items
 *    available; out == NULL asks only for that number; capacity < count fills nothing
 *    and returns DP_ERR_BUFFER_TOO_SMALL. The library never returns memory that the
 *    caller must free; strings returned are owned by the object they come from.
 *  - Definition structs start with struct_size and are filled by their *_def_init();
 *    fields are only ever appended. A NULL def means the defaults.
 *  - Threads: dp_demo, dp_ranking, dp_mesh and a committed dp_scene are immutable and
 *    may be shared across threads. An uncommitted dp_scene belongs to one thread.
 *    The only global state is the log callback.
 */
#ifndef DEMOPLAN_H
#define DEMOPLAN_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* ------------------------------------------------------------------------------ */
/* Export and version                                                             */
/* ------------------------------------------------------------------------------ */

#if defined(DEMOPLAN_STATIC)
#define DP_API
#elif defined(_WIN32)
#if defined(DEMOPLAN_BUILDING)
#define DP_API __declspec(dllexport)
#else
#define DP_API __declspec(dllimport)
#endif
#elif defined(__GNUC__)
#define DP_API __attribute__((visibility("default")))
#else
#define DP_API
#endif

#define DP_VERSION_MAJOR 0
#define DP_VERSION_MINOR 1
#define DP_VERSION_PATCH 0
/** MAJOR*10000 + MINOR*100 + PATCH, as dp_version_number() returns. */
#define DP_VERSION_NUMBER (DP_VERSION_MAJOR * 10000 + DP_VERSION_MINOR * 100 + DP_VERSION_PATCH)

/** Version of the library actually loaded, as DP_VERSION_NUMBER. Thread-safe. */
DP_API uint32_t dp_version_number(void);
/** Version of the loaded library as "MAJOR.MINOR.PATCH"; static storage. Thread-safe. */
DP_API const char *dp_version_string(void);

/* ------------------------------------------------------------------------------ */
/* Status codes and errors                                                        */
/* ------------------------------------------------------------------------------ */

typedef int32_t dp_status;

/* Values are fixed forever: never renumbered, never reused. */
#define DP_OK 0
#define DP_ERR_INVALID_ARGUMENT (-1)  /* an argument is wrong in a way no code below names  */
#define DP_ERR_NULL_POINTER (-2)      /* a required pointer argument is NULL                */
#define DP_ERR_OUT_OF_RANGE (-3)      /* a number or size is outside its allowed range      */
#define DP_ERR_NOT_FINITE (-4)        /* a NaN or infinite number                           */
#define DP_ERR_BAD_QUATERNION (-5)    /* zero or non-unit quaternion / not a rotation matrix */
#define DP_ERR_IO (-6)                /* a file is missing, unreadable or unwritable        */
#define DP_ERR_PARSE (-7)             /* a file or string is malformed                      */
#define DP_ERR_BUFFER_TOO_SMALL (-8)  /* capacity < count; *count tells what is needed      */
#define DP_ERR_OUT_OF_MEMORY (-9)
#define DP_ERR_INTERNAL (-10)         /* a bug in demoplan: please report the message       */
#define DP_ERR_UNKNOWN_NAME (-11)     /* an unknown coordinate, planner, column, obstacle.. */
#define DP_ERR_BAD_TIMESTAMPS (-12)   /* timestamps that go backwards or repeat             */
#define DP_ERR_TOO_FEW_POSES (-13)    /* not enough data for what was asked                 */
#define DP_ERR_BAD_STRUCT_SIZE (-14)  /* def->struct_size unknown: header/library mismatch  */
#define DP_ERR_BAD_MESH (-15)         /* empty mesh, NaN vertex, out-of-range index...      */
#define DP_ERR_UNSUPPORTED (-16)      /* a file format or feature this build cannot handle  */
#define DP_ERR_IN_COLLISION (-17)     /* a pose that must be free is in collision           */
#define DP_ERR_OUT_OF_BOUNDS (-18)    /* a position outside the scene bounds                */
#define DP_ERR_INVALID_STATE (-19)    /* e.g. editing a committed scene                     */
#define DP_ERR_CANCELLED (-20)        /* a should_stop callback asked to stop               */
#define DP_ERR_TIMEOUT (-21)          /* a time limit ran out                               */

/** Static English name of a status ("DP_ERR_PARSE: malformed input"); never NULL.
 *  Unknown values give "unknown status". Thread-safe. */
DP_API const char *dp_status_string(dp_status status);

/** Message of the last failure on the calling thread; "" if none. Never NULL. The
 *  pointer stays valid until the next demoplan call on this thread. */
DP_API const char *dp_last_error(void);

/** Clears the calling thread's last error message. */
DP_API void dp_clear_error(void);

/* ------------------------------------------------------------------------------ */
/* Logging                                                                        */
/* ------------------------------------------------------------------------------ */

#define DP_LOG_DEBUG 0
#define DP_LOG_INFO 1
#define DP_LOG_WARNING 2
#define DP_LOG_ERROR 3

/** A log sink. level is DP_LOG_*; message is valid during the call only. It may be
 *  called from any thread that calls into demoplan, so it must be thread-safe. */
typedef void (*dp_log_fn)(int32_t level, const char *message, void *user);

/** Installs the process-wide log sink (NULL restores the default, which discards
 *  everything) and the least level passed to it. Messages below min_level are dropped.
 *  Thread-safe; messages being delivered while it is swapped may still reach the old
 *  sink. Returns DP_ERR_OUT_OF_RANGE for a min_level outside DP_LOG_DEBUG..DP_LOG_ERROR. */
DP_API dp_status dp_set_log_callback(dp_log_fn fn, void *user, int32_t min_level);

/** Polled by long calls; returning non-zero asks the call to stop soon. */
typedef int (*dp_should_stop_fn)(void *user);

/* ------------------------------------------------------------------------------ */
/* Pose helpers (pure functions, thread-safe)                                     */
/* ------------------------------------------------------------------------------ */

/** RPY (rad; R = Rz(yaw) Ry(pitch) Rx(roll), fixed axes X, Y, Z as in URDF) to a unit
 *  quaternion wxyz. Errors: DP_ERR_NULL_POINTER, DP_ERR_NOT_FINITE. */
DP_API dp_status dp_rpy_to_quat(const double rpy[3], double quat_wxyz[4]);

/** Unit quaternion wxyz to RPY (rad): roll, yaw in [-pi, pi], pitch in [-pi/2, pi/2].
 *  At pitch = +-pi/2 (gimbal lock) roll is set to 0 and yaw carries the rotation.
 *  Errors: DP_ERR_NULL_POINTER, DP_ERR_NOT_FINITE, DP_ERR_BAD_QUATERNION. */
DP_API dp_status dp_quat_to_rpy(const double quat_wxyz[4], double rpy[3]);

/** Pose (double[7]) to a row-major 4x4 homogeneous matrix.
 *  Errors: DP_ERR_NULL_POINTER, DP_ERR_NOT_FINITE, DP_ERR_BAD_QUATERNION. */
DP_API dp_status dp_pose_to_matrix(const double pose[7], double matrix[16]);

/** Row-major 4x4 matrix to a pose. The 3x3 block must be a rotation (orthonormal to
 *  1e-6, determinant +1) and the last row 0 0 0 1; the quaternion returned has qw >= 0.
 *  Errors: DP_ERR_NULL_POINTER, DP_ERR_NOT_FINITE, DP_ERR_BAD_QUATERNION (not a
 *  rotation), DP_ERR_INVALID_ARGUMENT (bad last row). */
DP_API dp_status dp_matrix_to_pose(const double matrix[16], double pose[7]);

/** out = a * b (apply b in a's frame). out may alias a or b.
 *  Errors: DP_ERR_NULL_POINTER, DP_ERR_NOT_FINITE, DP_ERR_BAD_QUATERNION. */
DP_API dp_status dp_pose_compose(const double a[7], const double b[7], double out[7]);

/** out = a^-1. out may alias a. Errors as dp_pose_compose. */
DP_API dp_status dp_pose_inverse(const double a[7], double out[7]);

/** out = a^-1 * b: b expressed in a's frame (e.g. fixed_T_moving from world_T_fixed
 *  and world_T_moving). out may alias. Errors as dp_pose_compose. */
DP_API dp_status dp_pose_relative(const double a[7], const double b[7], double out[7]);

/* ------------------------------------------------------------------------------ */
/* Demonstrations                                                                 */
/* ------------------------------------------------------------------------------ */

/** A demonstration: n >= 2 poses of the moving part (in the fixed part's frame) with
 *  strictly increasing times. Immutable once made; share it freely across threads. */
typedef struct dp_demo dp_demo;

/** Spacing used when a demonstration has no timestamps: t_i = i / 30 s (the 30 Hz of
 *  the paper's cameras). Uniform spacing never changes a ranking, only the units of the
 *  derivatives. */
#define DP_DEMO_DEFAULT_RATE_HZ 30.0

/** Makes a demonstration from n poses (n*7 doubles, copied). times (n doubles,
 *  seconds, copied) may be NULL: then t_i = i / DP_DEMO_DEFAULT_RATE_HZ.
 *  Errors: DP_ERR_NULL_POINTER (poses7 or out), DP_ERR_TOO_FEW_POSES (n < 2),
 *  DP_ERR_NOT_FINITE and DP_ERR_BAD_QUATERNION (naming the pose index),
 *  DP_ERR_BAD_TIMESTAMPS (a time not greater than the previous one, naming the index).
 *  On success *out owns a new object: free it with dp_demo_destroy. */
DP_API dp_status dp_demo_from_poses(const double *poses7, const double *times, size_t n,
                                    dp_demo **out);

/** Loads a demonstration from a pose CSV file. The first row is a header naming the
 *  columns (case-sensitive, surrounding spaces ignored):
 *    t                                  seconds (optional; else 1/30 s spacing)
 *    x,y,z  or  x_mm,y_mm,z_mm          position
 *    qw,qx,qy,qz  or  roll,pitch,yaw  or  roll_deg,pitch_deg,yaw_deg  or  r11..r33
 *  Columns with other names are ignored. Blank lines and lines starting with '#' are
 *  skipped. Exactly one position form and one orientation form must be present.
 *  Errors: DP_ERR_NULL_POINTER, DP_ERR_IO (missing/unreadable file),
 *  DP_ERR_PARSE (empty file, ragged row, non-number; message names row and column),
 *  DP_ERR_UNKNOWN_NAME (no known position or orientation columns, or two forms of one),
 *  plus every error of dp_demo_from_poses (with the CSV row number). */
DP_API dp_status dp_demo_load_csv(const char *path, dp_demo **out);

/** Frees a demonstration; NULL is accepted. */
DP_API void dp_demo_destroy(dp_demo *demo);

/** Number of poses; 0 for NULL. */
DP_API size_t dp_demo_count(const dp_demo *demo);

/** 1 if the times came from the caller or a `t` column, 0 if they are the default
 *  spacing (or demo is NULL). */
DP_API int32_t dp_demo_has_times(const dp_demo *demo);

/** Copies all poses (count*7 doubles) into out. Buffer rule: see the top of the file.
 *  Errors: DP_ERR_NULL_POINTER (demo or count), DP_ERR_BUFFER_TOO_SMALL. */
DP_API dp_status dp_demo_poses(const dp_demo *demo, double *out7, size_t capacity,
                               size_t *count);

/** Copies all times (count doubles, seconds). Errors as dp_demo_poses. */
DP_API dp_status dp_demo_times(const dp_demo *demo, double *out, size_t capacity,
                               size_t *count);

/** Copies pose `index` and its time (t may be NULL).
 *  Errors: DP_ERR_NULL_POINTER, DP_ERR_OUT_OF_RANGE (index >= count). */
DP_API dp_status dp_demo_pose(const dp_demo *demo, size_t index, double pose[7], double *t);

/* ------------------------------------------------------------------------------ */
/* Key-pose ranking                                                               */
/* ------------------------------------------------------------------------------ */

/** The pose coordinate to fit. Angles are RPY (see dp_quat_to_rpy), unwrapped along
 *  the demonstration so that no 2*pi jump fakes a large derivative. */
#define DP_COORD_AUTO 0
#define DP_COORD_X 1
#define DP_COORD_Y 2
#define DP_COORD_Z 3
#define DP_COORD_ROLL 4
#define DP_COORD_PITCH 5
#define DP_COORD_YAW 6
/** Rotation angle (rad) of each pose relative to the first one: free of Euler-angle
 *  singularities and of the choice of axis; an extension over the paper. */
#define DP_COORD_ANGLE 7

#define DP_FIT_POLYNOMIAL 1 /* least squares, Legendre basis on scaled time, QR      */
#define DP_FIT_SPLINE 2     /* cubic smoothing spline, banded system, CHOLMOD         */

typedef struct dp_rank_def {
  uint32_t struct_size;
  /** DP_COORD_*. Default DP_COORD_AUTO: among x, y, z, roll, pitch, yaw whose fitted
   *  curve spans at least min_range_m (positions) or min_range_rad (angles), the one
   *  with the largest peak of |fitted first derivative| / span of the fitted curve,
   *  i.e. the coordinate whose change is most concentrated in time (ties: the earlier
   *  in x..yaw order). If none qualifies, the one with the largest span after
   *  dividing positions by 0.1 m per rad. */
  int32_t coordinate;
  /** DP_FIT_*. Default DP_FIT_POLYNOMIAL (the paper's). Prefer DP_FIT_SPLINE for long
   *  demonstrations: a global polynomial bends most at its ends and may then rank the
   *  first or last poses first (the CLI defaults to the spline for this reason). */
  int32_t fit;
  /** Polynomial degree, 1..30 and < number of poses. Default 7. */
  int32_t degree;
  /** Spline smoothing: lambda in  sum (y_i - f(t_i))^2 + lambda * integral f''(t)^2 dt,
   *  in the units of the coordinate and seconds; >= 0 (0 interpolates). The spline
   *  then averages over about h = (lambda / rate)^(1/4) seconds, rate = poses per
   *  second. Default 1e-2 (h = 0.13 s at 30 Hz: removes hand tremor, keeps a turn
   *  that takes a quarter of a second). */
  double smoothing;
  /** Derivative order used for ranking: 1 or 2. Default 1. */
  int32_t derivative;
  /** Thresholds for DP_COORD_AUTO; defaults 0.005 m and 0.05 rad. */
  double min_range_m;
  double min_range_rad;
} dp_rank_def;

/** Fills def with the defaults above. NULL is ignored. */
DP_API void dp_rank_def_init(dp_rank_def *def);

/** One ranked demonstration pose. Layout fixed for this major version. */
typedef struct dp_keypose {
  uint64_t index;     /* index of the pose in the demonstration                     */
  double t;           /* its time, seconds                                          */
  double value;       /* the coordinate's value in the demonstration (m or rad)     */
  double fitted;      /* the fitted curve at t                                      */
  double derivative;  /* D_n: fitted curve's derivative of the chosen order at t    */
  double pose[7];     /* the demonstration pose                                     */
} dp_keypose;

/** A ranking: every pose of a demonstration ordered by descending |D_n| (ties broken
 *  by the earlier index), plus the fitted curve. Immutable. */
typedef struct dp_ranking dp_ranking;

/** Fits the curve and ranks every pose of demo. def may be NULL (defaults).
 *  Errors: DP_ERR_NULL_POINTER, DP_ERR_BAD_STRUCT_SIZE, DP_ERR_UNKNOWN_NAME (coordinate
 *  or fit not one of the macros), DP_ERR_OUT_OF_RANGE (degree, derivative order,
 *  smoothing, thresholds; names the field), DP_ERR_TOO_FEW_POSES (degree >= count, or a
 *  spline with fewer than 3 poses), DP_ERR_NOT_FINITE (a field is NaN/Inf).
 *  On success *out owns a new object: free with dp_ranking_destroy. Thread-safe for
 *  concurrent calls on the same demo. */
DP_API dp_status dp_demo_rank(const dp_demo *demo, const dp_rank_def *def,
                              dp_ranking **out);

/** Frees a ranking; NULL is accepted. */
DP_API void dp_ranking_destroy(dp_ranking *ranking);

/** Number of ranked poses (the demonstration's size); 0 for NULL. */
DP_API size_t dp_ranking_count(const dp_ranking *ranking);

/** The coordinate that was fitted (DP_COORD_X..DP_COORD_ANGLE; AUTO is resolved). */
DP_API int32_t dp_ranking_coordinate(const dp_ranking *ranking);

/** Name of a coordinate macro ("auto", "x", ..., "angle"), or NULL if unknown. */
DP_API const char *dp_coordinate_name(int32_t coordinate);

/** Parses a coordinate name as dp_coordinate_name gives it.
 *  Errors: DP_ERR_NULL_POINTER, DP_ERR_UNKNOWN_NAME. */
DP_API dp_status dp_coordinate_from_name(const char *name, int32_t *coordinate);

/** Root-mean-square residual of the fit at the demonstration poses (m or rad). */
DP_API double dp_ranking_fit_rms(const dp_ranking *ranking);

/** Copies the key poses best first. Buffer rule: see the top of the file.
 *  Errors: DP_ERR_NULL_POINTER (ranking or count), DP_ERR_BUFFER_TOO_SMALL. */
DP_API dp_status dp_ranking_keyposes(const dp_ranking *ranking, dp_keypose *out,
                                     size_t capacity, size_t *count);

/** Samples the fitted curve at `samples` (>= 2) times spaced evenly from the first to
 *  the last demonstration time, for plotting. Each output array holds `samples`
 *  doubles; any of them may be NULL. derivative gets the ranking's derivative order.
 *  Errors: DP_ERR_NULL_POINTER (ranking), DP_ERR_OUT_OF_RANGE (samples < 2 or
 *  > 10,000,000). */
DP_API dp_status dp_ranking_curve(const dp_ranking *ranking, size_t samples, double *t,
                                  double *value, double *derivative);

/* ------------------------------------------------------------------------------ */
/* Meshes                                                                         */
/* ------------------------------------------------------------------------------ */

/** A triangle mesh. Immutable; share it across threads. */
typedef struct dp_mesh dp_mesh;

/** COLLADA up-axis handling. Some exporters tag files Y_UP whose coordinates are
 *  already z-up (the Nextage meshes are such), so the default keeps the coordinates as
 *  stored and ignores the tag. Other formats are always read as stored (glTF's y-up
 *  convention is not applied either). */
#define DP_UP_AXIS_KEEP 0
#define DP_UP_AXIS_CONVERT 1 /* rotate the file's up axis onto +Z as its tag says
                                (Y_UP, the default of untagged files: (x,y,z) -> (x,-z,y)) */

typedef struct dp_mesh_load_def {
  uint32_t struct_size;
  /** Factor applied to every vertex after node transforms (e.g. 0.001 for files in
   *  millimetres); > 0 and finite. Default 1. */
  double scale;
  /** DP_UP_AXIS_*. Default DP_UP_AXIS_KEEP. */
  int32_t up_axis;
} dp_mesh_load_def;

/** Fills def with the defaults above. NULL is ignored. */
DP_API void dp_mesh_load_def_init(dp_mesh_load_def *def);

/** Loads a mesh file with assimp: STL (binary, ASCII), OBJ, PLY, COLLADA (.dae),
 *  glTF 2 (.gltf, .glb), chosen by the extension (case-insensitive). All meshes of the
 *  file are merged with their node transforms applied (and COLLADA's <unit>), then
 *  multiplied by def->scale. Polygons are triangulated; line and point primitives are
 *  dropped and counted (dp_mesh_dropped_primitives, plus a DP_LOG_WARNING), and only
 *  the vertices of triangles are kept. Vertices are joined by position.
 *  Errors: DP_ERR_NULL_POINTER, DP_ERR_BAD_STRUCT_SIZE, DP_ERR_OUT_OF_RANGE (scale),
 *  DP_ERR_UNKNOWN_NAME (up_axis), DP_ERR_IO (missing, a directory, unreadable),
 *  DP_ERR_UNSUPPORTED (unknown extension), DP_ERR_PARSE (empty, truncated, garbage,
 *  binary bytes in a text format; the message gives the reason, assimp's or ours),
 *  DP_ERR_BAD_MESH (no triangles, NaN/Inf vertex, face index out of range).
 *  On success *out owns a new mesh: free it with dp_mesh_destroy. Thread-safe. */
DP_API dp_status dp_mesh_load(const char *path, const dp_mesh_load_def *def,
                              dp_mesh **out);

/** Makes a mesh from arrays (copied): vertices n_vertices*3 doubles (m), indices
 *  n_triangles*3 zero-based vertex indices. Every vertex counts in the bounds, used or
 *  not; degenerate (zero-area) triangles are kept.
 *  Errors: DP_ERR_NULL_POINTER, DP_ERR_BAD_MESH (zero triangles, index >= n_vertices,
 *  NaN/Inf vertex, n_vertices >= 2^32; names the index).
 *  On success *out owns a new mesh: free it with dp_mesh_destroy. */
DP_API dp_status dp_mesh_from_arrays(const double *vertices, size_t n_vertices,
                                     const uint32_t *indices, size_t n_triangles,
                                     dp_mesh **out);

/** Frees a mesh; NULL is accepted. Scenes keep their own reference. */
DP_API void dp_mesh_destroy(dp_mesh *mesh);

/** Triangle and vertex counts; 0 for NULL. */
DP_API size_t dp_mesh_triangle_count(const dp_mesh *mesh);
DP_API size_t dp_mesh_vertex_count(const dp_mesh *mesh);

/** Number of line and point primitives dropped at load; 0 for NULL. */
DP_API size_t dp_mesh_dropped_primitives(const dp_mesh *mesh);

/** Axis-aligned bounding box of the vertices (m). Errors: DP_ERR_NULL_POINTER. */
DP_API dp_status dp_mesh_bounds(const dp_mesh *mesh, double min_xyz[3], double max_xyz[3]);

/** Copies the vertices, count*3 doubles (m). Buffer rule: see the top of the file;
 *  capacity and *count are in vertices.
 *  Errors: DP_ERR_NULL_POINTER (mesh or count), DP_ERR_BUFFER_TOO_SMALL. */
DP_API dp_status dp_mesh_vertices(const dp_mesh *mesh, double *out3, size_t capacity,
                                  size_t *count);

/** Copies the triangles, count*3 zero-based vertex indices. Buffer rule: see the top of
 *  the file; capacity and *count are in triangles. Errors as dp_mesh_vertices. */
DP_API dp_status dp_mesh_triangles(const dp_mesh *mesh, uint32_t *out3, size_t capacity,
                                   size_t *count);

/* ------------------------------------------------------------------------------ */
/* Scenes and collision                                                           */
/* ------------------------------------------------------------------------------ */

/** A scene: fixed obstacles with poses, one moving object, start and goal poses of
 *  the object, and bounds on its position. Built by hand (create, add, commit) or
 *  loaded from JSON (already committed). Once committed it is immutable and may be
 *  queried from many threads at once. */
typedef struct dp_scene dp_scene;

typedef struct dp_scene_def {
  uint32_t struct_size;
  /** Reserved for options; no field yet beyond struct_size. */
  uint32_t reserved;
} dp_scene_def;

/** Fills def with the defaults. NULL is ignored. */
DP_API void dp_scene_def_init(dp_scene_def *def);

/** Makes an empty, editable scene. Errors: DP_ERR_NULL_POINTER, DP_ERR_BAD_STRUCT_SIZE. */
DP_API dp_status dp_scene_create(const dp_scene_def *def, dp_scene **out);

/** Loads and commits a scene from a JSON file (format: docs/file-formats.md). Mesh paths
 *  are relative to the file; "units" ("m", "cm" or "mm"; default "m") applies to every
 *  position and mesh vertex. Unknown keys outside poses are ignored with a
 *  DP_LOG_WARNING; inside a pose they are errors.
 *  Errors: DP_ERR_NULL_POINTER, DP_ERR_IO (scene file missing or unreadable),
 *  DP_ERR_PARSE (bad JSON; a missing or mistyped field, named as e.g.
 *  "obstacles[1].pose.xyz"), DP_ERR_UNKNOWN_NAME (units, up_axis), every error of
 *  dp_mesh_load (naming the field), DP_ERR_NOT_FINITE, DP_ERR_BAD_QUATERNION (also a
 *  matrix that is not a rotation), DP_ERR_INVALID_ARGUMENT (bad or duplicate names),
 *  DP_ERR_OUT_OF_RANGE (scale <= 0, bounds min >= max).
 *  A start or goal in collision or out of bounds does not fail the load: ask
 *  dp_scene_validate. On success *out owns a new scene: free it with dp_scene_destroy. */
DP_API dp_status dp_scene_load(const char *json_path, dp_scene **out);

/** Frees a scene; NULL is accepted. */
DP_API void dp_scene_destroy(dp_scene *scene);

/** Adds a fixed obstacle at `pose` (world_T_obstacle; the mesh is shared, not copied;
 *  the caller may destroy its handle afterwards). Names must be unique among the
 *  obstacles, 1..63 bytes, without control characters. Obstacle indices in dp_contact
 *  follow the order of these calls.
 *  Errors: DP_ERR_NULL_POINTER, DP_ERR_INVALID_STATE (committed), DP_ERR_INVALID_ARGUMENT
 *  (duplicate or bad name), DP_ERR_NOT_FINITE, DP_ERR_BAD_QUATERNION. */
DP_API dp_status dp_scene_add_obstacle(dp_scene *scene, const char *name,
                                       const dp_mesh *mesh, const double pose[7]);

/** Sets (or replaces) the moving object; mesh_pose (object frame -> mesh frame, i.e. the
 *  mesh's pose in the object frame) may be NULL for identity. Errors as
 *  dp_scene_add_obstacle. */
DP_API dp_status dp_scene_set_object(dp_scene *scene, const char *name, const dp_mesh *mesh,
                                     const double mesh_pose[7]);

/** Sets the object's start or goal pose. Errors: DP_ERR_NULL_POINTER,
 *  DP_ERR_INVALID_STATE, DP_ERR_NOT_FINITE, DP_ERR_BAD_QUATERNION. */
DP_API dp_status dp_scene_set_start(dp_scene *scene, const double pose[7]);
DP_API dp_status dp_scene_set_goal(dp_scene *scene, const double pose[7]);

/** Sets the bounds of the object's position (m); min < max on every axis.
 *  Errors: DP_ERR_NULL_POINTER, DP_ERR_INVALID_STATE, DP_ERR_NOT_FINITE,
 *  DP_ERR_OUT_OF_RANGE (min >= max, naming the axis). */
DP_API dp_status dp_scene_set_bounds(dp_scene *scene, const double min_xyz[3],
                                     const double max_xyz[3]);

/** Builds the collision structures and freezes the scene. Zero obstacles is allowed.
 *  Errors: DP_ERR_NULL_POINTER, DP_ERR_INVALID_STATE (already committed, or no object,
 *  start, goal or bounds; names what is missing), DP_ERR_OUT_OF_MEMORY. A failed commit
 *  leaves the scene editable and unchanged. */
DP_API dp_status dp_scene_commit(dp_scene *scene);

/** 1 if committed, 0 otherwise (or NULL). */
DP_API int32_t dp_scene_is_committed(const dp_scene *scene);

/** Checks that start and goal lie inside the bounds (inclusive) and are collision-free,
 *  start first. Returns DP_OK, DP_ERR_OUT_OF_BOUNDS (the message names start or goal
 *  and the axis), DP_ERR_IN_COLLISION (the message names start or goal and the first
 *  colliding obstacle), DP_ERR_NULL_POINTER, DP_ERR_INVALID_STATE (not committed).
 *  Thread-safe on a committed scene. */
DP_API dp_status dp_scene_validate(const dp_scene *scene);

/** Number of obstacles; 0 for NULL. */
DP_API size_t dp_scene_obstacle_count(const dp_scene *scene);

/** Name of obstacle i (owned by the scene), or NULL if out of range. */
DP_API const char *dp_scene_obstacle_name(const dp_scene *scene, size_t i);

/** Pose and triangle count of obstacle i (either output may be NULL).
 *  Errors: DP_ERR_NULL_POINTER (scene), DP_ERR_OUT_OF_RANGE. */
DP_API dp_status dp_scene_obstacle_info(const dp_scene *scene, size_t i, double pose[7],
                                        size_t *triangles);

/** Name of the moving object (owned by the scene), or NULL if none is set. */
DP_API const char *dp_scene_object_name(const dp_scene *scene);

/** Triangle count of the moving object; 0 if none. */
DP_API size_t dp_scene_object_triangles(const dp_scene *scene);

/** Copies start, goal and bounds (any output may be NULL).
 *  Errors: DP_ERR_NULL_POINTER (scene), DP_ERR_INVALID_STATE (not set). */
DP_API dp_status dp_scene_start(const dp_scene *scene, double pose[7]);
DP_API dp_status dp_scene_goal(const dp_scene *scene, double pose[7]);
DP_API dp_status dp_scene_bounds(const dp_scene *scene, double min_xyz[3], double max_xyz[3]);

/** Result of a pose query. Layout fixed for this major version. */
typedef struct dp_contact {
  int32_t colliding;      /* 1 if the object at the pose touches an obstacle           */
  int32_t obstacle_index; /* the first colliding obstacle in the order they were added
                             (or, for a free pose in a distance query, the nearest
                             one); -1 if none                                          */
  double distance;        /* minimum distance (m); 0 when colliding; +infinity with no
                             obstacles; NaN when not asked                             */
  double point_object[3]; /* scene frame: the nearest points, for a free pose in a     */
  double point_obstacle[3]; /* distance query with obstacles; NaN otherwise             */
} dp_contact;

/** Places the object at `pose` and tests it against every obstacle (boolean
 *  collision, exact on the mesh surfaces: touching counts as colliding; a part wholly
 *  inside another without touching its surface does not). Bounds are not checked here.
 *  Errors: DP_ERR_NULL_POINTER, DP_ERR_INVALID_STATE (not committed),
 *  DP_ERR_NOT_FINITE, DP_ERR_BAD_QUATERNION. Thread-safe on a committed scene. */
DP_API dp_status dp_scene_check_pose(const dp_scene *scene, const double pose[7],
                                     dp_contact *out);

/** As dp_scene_check_pose, and also computes the minimum distance to the obstacles and
 *  the nearest points (exact on the meshes). Slower than dp_scene_check_pose: use that
 *  for yes/no questions. */
DP_API dp_status dp_scene_distance(const dp_scene *scene, const double pose[7],
                                   dp_contact *out);

#ifdef __cplusplus
}
#endif

#endif /* DEMOPLAN_H */
