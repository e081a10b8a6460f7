/*
 * demoplan.h - the only public header of demoplan.
 * demoplan turns a human assembly demonstration into robot motion: pose arrays (or marker
 * images) in, ranked key poses, a collision-free object path and a timed joint trajectory
 * out. This header is C99, self-contained and ABI-stable within a major version.
 *
 * Conventions (see docs/c-api.md for the long form):
 *  - Every fallible function returns dp_status: DP_OK (0) or a negative error code.
 *    On error, dp_last_error() returns a message for the calling thread that names the
 *    argument, index, row, column or field at fault, and every output handle is set to
 *    NULL. Objects passed in are never left changed by a failing call.
 *  - Poses are double[7] = x, y, z, qw, qx, qy, qz (metres, unit quaternion: an input's
 *    norm within 1e-6 of 1, then renormalised, else DP_ERR_BAD_QUATERNION). Arrays of
 *    poses are n*7 doubles, row-major. Matrices are row-major. SI units everywhere.
 *  - Buffers: (out, capacity, count). *count always receives the number of items
 *    available; out == NULL asks only for that number; capacity < count fills nothing
 *    and returns DP_ERR_BUFFER_TOO_SMALL. The library never returns memory that the
 *    caller must free; strings returned are owned by the object they come from.
 *  - Definition structs start with struct_size and are filled by their *_def_init();
 *    fields are only ever appended. A NULL def means the defaults.
 *  - Handles: every call checks a handle argument against the library's record of the
 *    handles it made and has not destroyed: NULL is DP_ERR_NULL_POINTER; a destroyed
 *    handle, one of another type or a pointer it never made is DP_ERR_INVALID_ARGUMENT
 *    (as far as memory reuse allows: a new handle of the same type at a freed address is
 *    that handle). Getters that return a value give the answer they document for NULL
 *    and say why in dp_last_error(); dp_*_destroy ignores NULL and such pointers (a
 *    second destroy frees nothing).
 *  - Threads: dp_demo, dp_ranking, dp_mesh and a committed dp_scene are immutable and may
 *    be shared across threads; an uncommitted dp_scene belongs to one thread. The only
 *    global state is the log callback.
 *  - Vision (dp_detect_*, dp_tracker_*, dp_capture, dp_calibrate_rig) is the module
 *    libdemoplan-vision.so.MAJOR, which the shared library loads from its own folder at
 *    the first such call (no call, no OpenCV); if it cannot, DP_ERR_UNSUPPORTED says why.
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
#define DP_ERR_INCONSISTENT (-22)     /* inputs that contradict each other: a camera whose
                                         view disagrees with the others', marker sides
                                         implausible for their image size               */
#define DP_ERR_NO_SOLUTION (-23)      /* a pipeline's planning ran and found no solution
                                         (infeasible path; no IK or no collision-free
                                         robot motion): dp_task_run                      */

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
 *  Output of third-party libraries that cannot be routed here (libpng and libjpeg
 *  warnings on odd images, FCL's rare warnings) still goes to stderr: docs/c-api.md,
 *  "Third-party output". Thread-safe; messages being delivered while it is swapped may still reach the old
 *  sink. Returns DP_ERR_OUT_OF_RANGE for a min_level outside DP_LOG_DEBUG..DP_LOG_ERROR. */
DP_API dp_status dp_set_log_callback(dp_log_fn fn, void *user, int32_t min_level);

/** Polled by long calls; returning non-zero asks the call to stop soon. */
typedef int (*dp_should_stop_fn)(void *user);

/** Time limits (seconds) at or above this, +INFINITY and DBL_MAX included, mean "no
 *  limit" (about 31.7 years); they never overflow the clock. */
#define DP_NO_TIME_LIMIT 1e9

/* ------------------------------------------------------------------------------ */
/* Input files                                                                    */
/* ------------------------------------------------------------------------------ */

/* Every file the library reads must be a regular file (symbolic links are followed):
 * a directory, FIFO, socket or device is DP_ERR_IO naming the file, found before the
 * file is opened for reading, so a FIFO without a writer never blocks a call. A file
 * larger than the limit of its kind is DP_ERR_IO too, found before it is read. The
 * limits are the DP_MAX_* defaults below until dp_set_input_limit changes them. */
#define DP_MAX_CSV_BYTES (256ull << 20)         /* pose CSV, timestamps                  */
#define DP_MAX_JSON_BYTES (256ull << 20)        /* scene, path, task, marker-object, rig */
#define DP_MAX_XML_BYTES (64ull << 20)          /* URDF, SRDF                            */
#define DP_MAX_MESH_BYTES (1024ull << 20)       /* STL, OBJ, PLY, COLLADA, glTF (and the
                                                   .bin files glTF names)                */
#define DP_MAX_CALIBRATION_BYTES (16ull << 20)  /* camera calibration, dictionary files  */
#define DP_MAX_IMAGE_BYTES (1024ull << 20)      /* one image file                        */

/* Input kinds of dp_set_input_limit, one per DP_MAX_* above. */
#define DP_INPUT_CSV 1
#define DP_INPUT_JSON 2
#define DP_INPUT_XML 3
#define DP_INPUT_MESH 4
#define DP_INPUT_CALIBRATION 5
#define DP_INPUT_IMAGE 6

/** Sets the size limit of one input kind (DP_INPUT_*) in bytes, for every later load in
 *  the process, files named inside other files included (a scene's meshes, a task's
 *  CSV, scene and URDF, a rig's calibration files) and the isolated loader's helpers;
 *  0 restores the DP_MAX_* default. Process-wide (like the log callback, and unlike the
 *  rest of the API) because those files reach the library through calls without a def
 *  struct and nested in other files; set it once at start-up. Thread-safe; a load
 *  already running keeps the limit it started with or sees the new one.
 *  Errors: DP_ERR_UNKNOWN_NAME (kind not one of DP_INPUT_*). */
DP_API dp_status dp_set_input_limit(int32_t kind, uint64_t max_bytes);

/** The size limit of an input kind in bytes (its DP_MAX_* default until set); 0 for a
 *  kind that is not one of DP_INPUT_*. Thread-safe. */
DP_API uint64_t dp_input_limit(int32_t kind);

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
 *  DP_ERR_BAD_TIMESTAMPS (a time not greater than the previous one, naming the index),
 *  DP_ERR_OUT_OF_RANGE (n so large that n * 8 doubles overflow size_t),
 *  DP_ERR_OUT_OF_MEMORY.
 *  On success *out owns a new object: free it with dp_demo_destroy. */
DP_API dp_status dp_demo_from_poses(const double *poses7, const double *times, size_t n,
                                    dp_demo **out);

/** As dp_demo_from_poses, with a per-pose confidence in [0, 1] (n doubles, copied; NULL:
 *  none, as dp_demo_from_poses). A confidence says how far a pose can be trusted (a
 *  tracker's dp_object_pose.confidence); dp_demo_rank uses it through
 *  dp_rank_def.min_confidence and .weight_by_confidence, and so does dp_plan_object.
 *  Errors: those of dp_demo_from_poses, and DP_ERR_NOT_FINITE / DP_ERR_OUT_OF_RANGE for
 *  a confidence that is not a number in [0, 1] (naming its index). */
DP_API dp_status dp_demo_from_poses_ex(const double *poses7, const double *times,
                                       const double *confidence, size_t n, dp_demo **out);

/** Loads a demonstration from a pose CSV file. The first row is a header naming the
 *  columns (case-sensitive, surrounding spaces ignored):
 *    t                                  seconds (optional; else 1/30 s spacing)
 *    x,y,z  or  x_mm,y_mm,z_mm          position
 *    qw,qx,qy,qz  or  roll,pitch,yaw  or  roll_deg,pitch_deg,yaw_deg  or  r11..r33
 *    confidence                         per-pose confidence in [0, 1] (optional; what
 *                                       `demoplan capture` writes; see
 *                                       dp_demo_from_poses_ex)
 *  Columns with other names are ignored. Blank lines and lines starting with '#' are
 *  skipped. Exactly one position form and one orientation form must be present.
 *  A UTF-8 byte-order mark at the start is skipped. Numbers are read whole (a NUL byte in
 *  a cell is not a number); denormals such as 5e-324 are numbers, 1e400 is not. Messages
 *  quote at most 80 bytes of a cell.
 *  Errors: DP_ERR_NULL_POINTER, DP_ERR_IO (missing, unreadable, not a regular file --
 *  a directory, FIFO or device -- or larger than DP_MAX_CSV_BYTES),
 *  DP_ERR_PARSE (empty file, ragged row, non-number, a number beyond the range of a
 *  double; message names row and column),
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

/** 1 if the demonstration carries per-pose confidences (dp_demo_from_poses_ex with a
 *  non-NULL array, a CSV `confidence` column, dp_tracker_demo); 0 otherwise or for NULL. */
DP_API int32_t dp_demo_has_confidence(const dp_demo *demo);

/** Copies all confidences (count doubles in [0, 1]; 1 for every pose of a demonstration
 *  without them). Errors as dp_demo_poses. */
DP_API dp_status dp_demo_confidences(const dp_demo *demo, double *out, size_t capacity,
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
#define DP_FIT_SPLINE 2     /* cubic smoothing spline, banded Cholesky                */

typedef struct dp_rank_def {
  uint32_t struct_size;
  /** DP_COORD_*. Default DP_COORD_AUTO: among x, y, z, roll, pitch, yaw whose fitted
   *  curve spans at least min_range_m (positions) or min_range_rad (angles), the one
   *  with the largest peak of |fitted first derivative| / span of the fitted curve,
   *  i.e. the coordinate whose change is most concentrated in time (ties: the earlier
   *  in x..yaw order). If none qualifies, the one with the largest span after
   *  dividing positions by 0.1 m per rad, with a DP_LOG_WARNING: the key poses of a
   *  demonstration that still (a frozen tracker) reflect its noise. */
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
  /** Wall-clock limit of dp_demo_rank (s, > 0); DP_NO_TIME_LIMIT or more, +INFINITY
   *  included, is no limit. Default DP_NO_TIME_LIMIT. dp_plan_object ignores this and
   *  the two fields below: its own time_limit and should_stop cover its ranking.
   *  (Appended: callers built against the smaller struct get the default.) */
  double time_limit_s;
  /** Polled every few thousand poses, inside both fits too; non-zero cancels.
   *  Default NULL. */
  dp_should_stop_fn should_stop;
  /** Passed to should_stop. */
  void *user;
  /** Poses whose confidence (dp_demo_confidences) is below this are left out of the
   *  fit and never ranked: dp_ranking_count then counts the others only, and
   *  dp_plan_object never takes them as key poses. In [0, 1]; default 0 (none left out).
   *  DP_ERR_TOO_FEW_POSES names how many poses were left when too few remain for the
   *  fit. No effect on a demonstration without confidences. (Appended.) */
  double min_confidence;
  /** Non-zero: the fit is weighted least squares with each pose's confidence as its
   *  weight (a pose of confidence 0.5 counts half; below 1e-3 counts as 1e-3), so a
   *  poorly tracked frame bends the curve, and so the ranking, less. Default 1; no
   *  effect on a demonstration without confidences. (Appended.) */
  int32_t weight_by_confidence;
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
 *  spline with fewer than 3 poses), DP_ERR_NOT_FINITE (a field is NaN/Inf), DP_ERR_TIMEOUT
 *  (def->time_limit_s ran out), DP_ERR_CANCELLED (def->should_stop).
 *  On success *out owns a new object: free with dp_ranking_destroy. Thread-safe for
 *  concurrent calls on the same demo. */
DP_API dp_status dp_demo_rank(const dp_demo *demo, const dp_rank_def *def,
                              dp_ranking **out);

/** Frees a ranking; NULL is accepted. */
DP_API void dp_ranking_destroy(dp_ranking *ranking);

/** Number of ranked poses (the demonstration's size, less the poses below
 *  dp_rank_def.min_confidence); 0 for NULL. */
DP_API size_t dp_ranking_count(const dp_ranking *ranking);

/** The coordinate that was fitted (DP_COORD_X..DP_COORD_ANGLE; AUTO is resolved). */
DP_API int32_t dp_ranking_coordinate(const dp_ranking *ranking);

/** Name of a coordinate macro ("auto", "x", ..., "angle"), or NULL if unknown. */
DP_API const char *dp_coordinate_name(int32_t coordinate);

/** Parses a coordinate name as dp_coordinate_name gives it.
 *  Errors: DP_ERR_NULL_POINTER, DP_ERR_UNKNOWN_NAME. */
DP_API dp_status dp_coordinate_from_name(const char *name, int32_t *coordinate);

/** The derivative order D_n ranked by (1 or 2, dp_rank_def.derivative); 0 for NULL. */
DP_API int32_t dp_ranking_derivative_order(const dp_ranking *ranking);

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
  /** Wall-clock limit of dp_mesh_load (s, > 0); DP_NO_TIME_LIMIT or more, +INFINITY
   *  included, is no limit. Default DP_NO_TIME_LIMIT. STL, OBJ and PLY readers poll it
   *  every 1024 items; for COLLADA and glTF every millisecond while the isolated loader
   *  parses the file, which is killed on a stop. With DEMOPLAN_ISOLATION=off assimp runs
   *  in the calling process, uninterrupted: the limit is then checked before it starts.
   *  (Appended in 0.1, issue 16: callers built against the smaller struct get the
   *  default.) */
  double time_limit_s;
  /** Polled with time_limit_s; non-zero cancels. Default NULL. */
  dp_should_stop_fn should_stop;
  /** Passed to should_stop. */
  void *user;
} dp_mesh_load_def;

/** Fills def with the defaults above. NULL is ignored. */
DP_API void dp_mesh_load_def_init(dp_mesh_load_def *def);

/** Loads a mesh file: STL (binary, ASCII), OBJ, PLY (own strict readers, in-process),
 *  COLLADA, glTF 2 (assimp, isolated), by the extension (case-insensitive). All meshes of the
 *  file are merged with their node transforms applied (and COLLADA's <unit>), then
 *  multiplied by def->scale. Polygons are triangulated; line and point primitives are
 *  dropped and counted (dp_mesh_dropped_primitives, plus a DP_LOG_WARNING), and only
 *  the vertices of triangles are kept. Vertices are joined by position.
 *  Errors: DP_ERR_NULL_POINTER, DP_ERR_BAD_STRUCT_SIZE, DP_ERR_OUT_OF_RANGE (scale),
 *  DP_ERR_UNKNOWN_NAME (up_axis), DP_ERR_IO (missing, a directory, unreadable),
 *  DP_ERR_UNSUPPORTED (unknown extension; loader helper missing), DP_ERR_PARSE (empty, truncated,
 *  garbage, binary bytes in a text format; a crash, hang or limit of the isolated loader: "Isolated
 *  loading" at the end of this header), DP_ERR_BAD_MESH (no triangles, NaN/Inf vertex, bad index),
 *  DP_ERR_TIMEOUT (def->time_limit_s ran out; DP_ERR_OUT_OF_RANGE / DP_ERR_NOT_FINITE for a
 *  limit <= 0 or NaN), DP_ERR_CANCELLED (def->should_stop).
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

/** Options of dp_scene_load_v2. */
typedef struct dp_scene_load_def {
  uint32_t struct_size;
  /** Wall-clock limit of the load (s, > 0); DP_NO_TIME_LIMIT or more, +INFINITY
   *  included, is no limit. Default DP_NO_TIME_LIMIT. Polled after the JSON is parsed,
   *  before every mesh, inside the STL/OBJ/PLY readers and every millisecond while the
   *  isolated loader parses one (killed on a stop). Not interrupted: reading a file,
   *  assimp in the calling process (DEMOPLAN_ISOLATION=off), and the commit that builds
   *  the collision structures (about 1 ms per 10^4 triangles). */
  double time_limit_s;
  /** Polled with time_limit_s; non-zero cancels. Default NULL. */
  dp_should_stop_fn should_stop;
  /** Passed to should_stop. */
  void *user;
} dp_scene_load_def;

/** Fills def with the defaults above. NULL is ignored. */
DP_API void dp_scene_load_def_init(dp_scene_load_def *def);

/** dp_scene_load under a time limit and should_stop (def may be NULL: dp_scene_load).
 *  Errors: those of dp_scene_load, DP_ERR_BAD_STRUCT_SIZE, DP_ERR_OUT_OF_RANGE /
 *  DP_ERR_NOT_FINITE (def->time_limit_s <= 0 or NaN), DP_ERR_TIMEOUT (def->time_limit_s
 *  ran out), DP_ERR_CANCELLED (def->should_stop); *out is then NULL and every helper
 *  process it started has been killed and reaped. */
DP_API dp_status dp_scene_load_v2(const char *json_path, const dp_scene_load_def *def,
                                  dp_scene **out);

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

/** Task constraints: what the task allows the object beyond the position bounds
 *  (docs/file-formats.md, "constraints"). Rotation ranges apply to R_rel = R_ref^T R,
 *  R_ref the start's rotation (DP_FRAME_START: about the start pose's own axes) or the
 *  identity (DP_FRAME_SCENE), as roll, pitch, yaw with R_rel = Rz(yaw) Ry(pitch) Rx(roll);
 *  a locked translation axis keeps the start's value, a locked rotation axis stays at 0.
 *  The planner samples inside them and rejects states outside them; start and goal
 *  must satisfy them (dp_scene_validate); key poses outside them are projected. */
#define DP_AXIS_X 1u
#define DP_AXIS_Y 2u
#define DP_AXIS_Z 4u
#define DP_AXIS_ROLL 8u
#define DP_AXIS_PITCH 16u
#define DP_AXIS_YAW 32u
#define DP_FRAME_START 0
#define DP_FRAME_SCENE 1

typedef struct dp_scene_constraints {
  uint32_t struct_size;
  /** DP_FRAME_START (default) or DP_FRAME_SCENE. */
  int32_t frame;
  /** Which of rpy_min/rpy_max apply: DP_AXIS_ROLL | DP_AXIS_PITCH | DP_AXIS_YAW; 0
   *  (default): no rotation range. */
  uint32_t bounded;
  /** Locked axes, any DP_AXIS_*; 0 (default): none. */
  uint32_t locked;
  /** Roll, pitch, yaw ranges (rad), min <= max, roll and yaw within [-pi, pi], pitch
   *  within [-pi/2, pi/2]. */
  double rpy_min[3];
  double rpy_max[3];
} dp_scene_constraints;

/** Fills c with "no constraints". NULL is ignored. */
DP_API void dp_scene_constraints_init(dp_scene_constraints *c);

/** Sets (replaces) the scene's task constraints; NULL clears them. Errors:
 *  DP_ERR_NULL_POINTER (scene), DP_ERR_INVALID_STATE (committed), DP_ERR_BAD_STRUCT_SIZE,
 *  DP_ERR_NOT_FINITE, DP_ERR_OUT_OF_RANGE (min > max, a range outside the coordinate's,
 *  unknown bits in bounded or locked, an unknown frame; the axis is named). */
DP_API dp_status dp_scene_set_constraints(dp_scene *scene, const dp_scene_constraints *c);

/** Copies the scene's task constraints (all zero without any). out->struct_size must be
 *  set. Errors: DP_ERR_NULL_POINTER, DP_ERR_BAD_STRUCT_SIZE. */
DP_API dp_status dp_scene_get_constraints(const dp_scene *scene, dp_scene_constraints *out);

/** Builds the collision structures and freezes the scene. Zero obstacles is allowed.
 *  Errors: DP_ERR_NULL_POINTER, DP_ERR_INVALID_STATE (already committed, or no object,
 *  start, goal or bounds; names what is missing), DP_ERR_OUT_OF_MEMORY. A failed commit
 *  leaves the scene editable and unchanged. */
DP_API dp_status dp_scene_commit(dp_scene *scene);

/** 1 if committed, 0 otherwise (or NULL). */
DP_API int32_t dp_scene_is_committed(const dp_scene *scene);

/** Checks that start and goal lie inside the bounds (inclusive), satisfy the task
 *  constraints and are collision-free, start first. Returns DP_OK, DP_ERR_OUT_OF_BOUNDS
 *  (the message names start or goal and the axis or the violated constraint), DP_ERR_IN_COLLISION (the message names start or goal and the first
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

/** A new handle to obstacle i's mesh, in the obstacle's own frame (place it with the
 *  pose of dp_scene_obstacle_info), e.g. to draw the scene: read it with
 *  dp_mesh_vertices / dp_mesh_triangles. The mesh is shared, not copied (meshes are
 *  immutable); free the handle with dp_mesh_destroy, before or after the scene.
 *  Errors: DP_ERR_NULL_POINTER (scene, out), DP_ERR_OUT_OF_RANGE (i >= the obstacle
 *  count); *out is NULL on failure. Thread-safe. */
DP_API dp_status dp_scene_obstacle_mesh(const dp_scene *scene, size_t i, dp_mesh **out);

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
 *  collision, exact on the mesh surfaces: touching counts as colliding; so does a part
 *  wholly inside a closed obstacle mesh, or a closed part enclosing an obstacle; an open
 *  mesh, such as a sheet or a mesh with holes, has no inside). Bounds are not checked.
 *  Errors: DP_ERR_NULL_POINTER, DP_ERR_INVALID_STATE (not committed),
 *  DP_ERR_NOT_FINITE, DP_ERR_BAD_QUATERNION. Thread-safe on a committed scene. */
DP_API dp_status dp_scene_check_pose(const dp_scene *scene, const double pose[7],
                                     dp_contact *out);

/** As dp_scene_check_pose, and also computes the minimum distance to the obstacles and
 *  the nearest points (exact on the meshes). Slower than dp_scene_check_pose: use that
 *  for yes/no questions. */
DP_API dp_status dp_scene_distance(const dp_scene *scene, const double pose[7],
                                   dp_contact *out);

/* ------------------------------------------------------------------------------ */
/* Object planning                                                                */
/* ------------------------------------------------------------------------------ */

/* Plans the moving object's 6-DOF path from the scene's start to its goal, guided by
 * the ranked key poses of a demonstration (paper, section IV.B; docs/method.md):
 * a short unguided try first, then, while a segment fails, the next candidate key pose
 * is inserted (visited in demonstration time order); a candidate in collision is
 * replaced by the nearest free pose around it. Every edge of the returned path is
 * certified: checked at poses between which no point of the part moves more than
 * `resolution` (dp_path_get_certificate). */

/** Planning outcomes (dp_path_status). They are results, not errors: dp_plan_object
 *  returns DP_OK for each of them. */
#define DP_PLAN_SOLVED 0
#define DP_PLAN_TIMEOUT 1    /* time_limit ran out                                   */
#define DP_PLAN_INFEASIBLE 2 /* every candidate used, the last attempts failed too   */
#define DP_PLAN_CANCELLED 3  /* should_stop returned non-zero                        */

/** A planned path and its report. Immutable; share it across threads. */
typedef struct dp_path dp_path;

/** Called on the planning thread after every planning attempt: attempts made so far,
 *  key poses inserted so far, seconds since the call began. */
typedef void (*dp_plan_progress_fn)(uint32_t attempts, uint32_t key_poses_inserted,
                                    double elapsed_s, void *user);

typedef struct dp_plan_def {
  uint32_t struct_size;
  /** Planner name (read during the call), see dp_planner_name; case, '-', '_' and
   *  spaces are ignored ("dd-rrt-connect"). Default "DDRRTConnect". */
  const char *planner;
  /** Seed of every random choice. Default 1. */
  uint64_t seed;
  /** t_e: budget of one segment attempt (s, > 0). Default 5. */
  double segment_time;
  /** Budget of the whole call (s, > 0), post-processing included. Default 30. */
  double time_limit;
  /** Budget of the first, unguided start-to-goal try (s, > 0; capped by segment_time
   *  and time_limit / 10), and of every later attempt (see budget_growth) until the
   *  candidates run out; then each unsolved segment gets one last attempt of
   *  segment_time. Default 0.005. */
  double first_try_time;
  /** A failing segment with no candidate left inside its demonstration time span gets
   *  first_try_time, then budget_growth times its previous budget per failed attempt,
   *  up to segment_time; then recovery rounds (docs/method.md). In [1, 1000]; 1 keeps
   *  every attempt at first_try_time (the segment's trees still grow across attempts).
   *  Default 2. */
  double budget_growth;
  /** Extension step of planners with a "range" parameter (distance units below); 0
   *  (default): each planner's own. */
  double range;
  /** 0 (default): budgets in seconds. > 0: every budget b counts b * checks_per_second
   *  collision checks instead, so that the same inputs and seed give the same path bit
   *  for bit on any machine (with DDRRTConnect), unless time_limit or should_stop
   *  cuts the call short. */
  double checks_per_second;
  /** Optional extra caps on edge checks: at most this translation (m) and rotation
   *  (rad) between checked poses; >= 0, 0 (default) = no cap beyond `resolution`. */
  double max_step_m;
  double max_step_rad;
  /** L in the planning distance |dp| + L * angle (m per rad, >= 0). 0 (default): the
   *  part's radius, the largest distance of its mesh from its frame origin. */
  double rotation_length;
  /** Candidate key poses taken from the ranking, best first; 0: no limit. Default 10. */
  uint32_t max_candidates;
  /** A ranked pose closer in demonstration time than this (s, >= 0) to a candidate
   *  already taken is passed over (neighbouring poses rank alike). Default 0.2. */
  double min_separation_s;
  /** How far (distance units, > 0) to look for a free pose around a colliding
   *  candidate before skipping it. Default 0.005: a tracker's drift and a hand's
   *  wobble are a few mm; a pose moved farther no longer carries the demonstration,
   *  and searching farther costs hundreds of collision checks per candidate. */
  double free_pose_radius;
  /** Ranking of the demonstration (read during the call). NULL (default): the
   *  defaults of dp_rank_def_init with fit = DP_FIT_SPLINE (a polynomial ranks the
   *  ends of long demonstrations first). */
  const dp_rank_def *rank;
  /** 1 (default): shortcut and smooth the path (every edge checked); 0: as planned. */
  int32_t postprocess;
  /** 1 (default): once the ranked candidates are used, a failing segment gets the
   *  demonstration pose nearest the middle of its time span (docs/method.md); 0: the
   *  ranked candidates only, as in the paper. */
  int32_t subdivide;
  /** Optional: polled at least every millisecond; non-zero cancels. Default NULL. */
  dp_should_stop_fn should_stop;
  /** Optional progress report. Default NULL. */
  dp_plan_progress_fn progress;
  /** Passed to should_stop and progress. */
  void *user;
  /** Budget (s, >= 0) of a planning attempt on a segment that still has an unused
   *  candidate inside its demonstration time span (after the first try); when it
   *  fails, that candidate is inserted. 0 (default): insert as soon as the straight edge
   *  fails, so sampling runs only where the demonstration has nothing more to offer
   *  (docs/method.md). (Appended after user: callers built against the smaller struct get
   *  the default.) */
  double split_try_time;
  /** Certified edge checks (m, > 0): every edge the planner accepts and every edge of
   *  the returned path is checked at poses so close that no point of the part moves more
   *  than this between two of them (from the edge's translation, its rotation and the
   *  part's radius about the rotation's axis, bounded by the part's box). Keep it well
   *  under the smallest clearance of the task. Default 0.0001 (0.1 mm). (Appended: callers built against a smaller struct get the default.) */
  double resolution;
  /** Distance (m, >= 0) that every edge made by post-processing (shortcuts, cut
   *  corners) keeps from the obstacles, so the robot that follows the path never touches
   *  what the planned path only grazed; edges kept from the planned path are certified
   *  collision-free only. Default 0.0001. */
  double clearance_margin;
  /** > 0: the call also ends (DP_PLAN_TIMEOUT) after this many collision checks; with
   *  checks_per_second > 0 the whole call is then reproducible bit for bit on any
   *  machine, whatever its speed (unless time_limit or should_stop ends it first).
   *  0 (default): no such limit. */
  uint64_t max_checks;
  /** 1 (default): before a sampling planner runs on a segment whose straight edge is
   *  blocked, demoplan's local moves try it: the compliant slide along the contacts, the
   *  bisection bridge, and the approach slide out of the goal (docs/method.md). 0: the
   *  straight edge, then the sampling planner alone, as plain OMPL would (for
   *  comparisons). (Appended: callers built against a smaller struct get the default.) */
  int32_t local_moves;
} dp_plan_def;

/** Fills def with the defaults above. NULL is ignored. */
DP_API void dp_plan_def_init(dp_plan_def *def);

/** One named tuning parameter of dp_plan_def (dp_plan_param_info). Strings are static. */
typedef struct dp_param_info {
  const char *name;        /**< e.g. "budget_growth": the field of dp_plan_def it sets */
  const char *description; /**< unit and meaning, one line */
  double min_value;        /**< smallest value accepted (see min_exclusive) */
  double max_value;        /**< largest value accepted; DBL_MAX: any finite value */
  int32_t min_exclusive;   /**< 1: min_value itself is refused */
  int32_t integer;         /**< 1: whole numbers only */
  double default_value;    /**< what dp_plan_def_init sets */
} dp_param_info;

/** Tuning parameters: the research knobs of dp_plan_def (first_try_time, budget_growth,
 *  split_try_time, range, checks_per_second, max_step_m, max_step_rad, rotation_length,
 *  max_candidates, min_separation_s, free_pose_radius) by name, each with its range, in
 *  the style of zstd's setParameter: set and read through dp_plan_def_set_param /
 *  dp_plan_def_get_param, listed with dp_plan_param_count / dp_plan_param_info. The
 *  values are the def's own fields (setting by name or by field is the same), checked
 *  against the same ranges as dp_plan_object checks them. Number of parameters: */
DP_API size_t dp_plan_param_count(void);

/** The i-th tuning parameter (0 <= i < dp_plan_param_count()).
 *  Errors: DP_ERR_NULL_POINTER (out), DP_ERR_OUT_OF_RANGE (i). */
DP_API dp_status dp_plan_param_info(size_t i, dp_param_info *out);

/** Sets the tuning parameter `name` of def (from dp_plan_def_init) to value. def is left
 *  unchanged on error. Errors: DP_ERR_NULL_POINTER, DP_ERR_UNKNOWN_NAME (listing the
 *  names), DP_ERR_NOT_FINITE, DP_ERR_OUT_OF_RANGE (naming the range; a fraction for a
 *  whole-number parameter), DP_ERR_BAD_STRUCT_SIZE (def->struct_size invalid, or a def of
 *  an older header too small to hold the parameter). */
DP_API dp_status dp_plan_def_set_param(dp_plan_def *def, const char *name, double value);

/** Reads the tuning parameter `name` of def into *value. Errors: as dp_plan_def_set_param
 *  (without the range errors). */
DP_API dp_status dp_plan_def_get_param(const dp_plan_def *def, const char *name,
                                       double *value);

/** Plans the scene's object from its start to its goal, guided by demo_or_null (poses
 *  of the object in the scene frame; NULL plans without key poses). def may be NULL.
 *  Returns DP_OK whenever planning ran, whatever its outcome: ask dp_path_status. The
 *  call never gives up while time (and max_checks) remain: without a path it ends in
 *  DP_PLAN_TIMEOUT (or DP_PLAN_CANCELLED), with the message saying what was tried;
 *  start or goal in collision, out of bounds or outside the constraints are errors.
 *  Errors: DP_ERR_NULL_POINTER (scene, out), DP_ERR_BAD_STRUCT_SIZE,
 *  DP_ERR_INVALID_STATE (scene not committed), DP_ERR_UNKNOWN_NAME (planner, naming
 *  the known ones), DP_ERR_OUT_OF_RANGE (a time <= 0, a step <= 0, other fields; the
 *  field is named), DP_ERR_NOT_FINITE, DP_ERR_OUT_OF_BOUNDS (start or goal outside the
 *  bounds or the scene's task constraints, or a demonstration none of whose poses lies
 *  inside the bounds),
 *  DP_ERR_IN_COLLISION (start or goal), the errors of dp_demo_rank (def->rank),
 *  DP_ERR_UNSUPPORTED (a planner that cannot run on this problem).
 *  On success *out owns a new path: free it with dp_path_destroy. Thread-safe for
 *  concurrent calls on the same committed scene and demonstration; callbacks run on
 *  the calling thread. */
DP_API dp_status dp_plan_object(const dp_scene *scene, const dp_demo *demo_or_null,
                                const dp_plan_def *def, dp_path **out);

/** Frees a path; NULL is accepted. */
DP_API void dp_path_destroy(dp_path *path);

/** DP_PLAN_*; -1 for NULL. */
DP_API int32_t dp_path_status(const dp_path *path);

/** Static name of a DP_PLAN_* value ("solved", "timeout", "infeasible", "cancelled"),
 *  or NULL if unknown. */
DP_API const char *dp_plan_status_name(int32_t status);

/** What happened, in a sentence (owned by the path); "" for NULL. */
DP_API const char *dp_path_message(const dp_path *path);

/** Copies the path, start to goal (count * 7 doubles, poses of the object in the scene
 *  frame; empty unless solved), or the raw path as planned before post-processing.
 *  Buffer rule: see the top of the file; capacity and *count in poses.
 *  Errors: DP_ERR_NULL_POINTER (path or count), DP_ERR_BUFFER_TOO_SMALL. */
DP_API dp_status dp_path_poses(const dp_path *path, double *out7, size_t capacity,
                               size_t *count);
DP_API dp_status dp_path_raw_poses(const dp_path *path, double *out7, size_t capacity,
                                   size_t *count);

/** Copies the demonstration indices of the key poses the path visits, in visiting
 *  order, or of the candidates offered to the planner, in rank order. Buffer rule.
 *  Errors as dp_path_poses. */
DP_API dp_status dp_path_used_keyposes(const dp_path *path, uint64_t *out, size_t capacity,
                                       size_t *count);
DP_API dp_status dp_path_candidates(const dp_path *path, uint64_t *out, size_t capacity,
                                    size_t *count);

/** Waypoint ids in dp_path_segment: a demonstration index, or these. */
#define DP_WAYPOINT_START (-1)
#define DP_WAYPOINT_GOAL (-2)
/** The end of the longest free straight slide out of the goal (out of the start), added
 *  when a segment ending at the goal (starting at the start) keeps failing. */
#define DP_WAYPOINT_GOAL_APPROACH (-3)
#define DP_WAYPOINT_START_DEPARTURE (-4)

/** One segment between consecutive waypoints. Layout fixed for this major version. */
typedef struct dp_path_segment {
  int64_t from;        /* a demonstration index or a DP_WAYPOINT_* value            */
  int64_t to;          /* a demonstration index or a DP_WAYPOINT_* value            */
  const char *planner; /* owned by the path; "straight edge" when the direct edge
                          was free                                                  */
  double time_s;       /* over all its attempts                                     */
  int32_t attempts;
  int32_t solved;
} dp_path_segment;

/** Copies the segments of the final waypoint sequence. Buffer rule. Errors as
 *  dp_path_poses. */
DP_API dp_status dp_path_segments(const dp_path *path, dp_path_segment *out,
                                  size_t capacity, size_t *count);

/** A colliding candidate replaced by a free pose nearby. Layout fixed. */
typedef struct dp_replaced_keypose {
  uint64_t index;        /* demonstration index                                     */
  double original[7];
  double replacement[7];
  double distance;       /* |dp| + L angle between them (m)                         */
  double translation_m;
  double rotation_rad;
} dp_replaced_keypose;

/** Copies the replaced candidates. Buffer rule. Errors as dp_path_poses. */
DP_API dp_status dp_path_replaced(const dp_path *path, dp_replaced_keypose *out,
                                  size_t capacity, size_t *count);

/** Collision checks made, total time (s), seed and canonical planner name (owned by
 *  the path); 0 / "" for NULL. */
/** How safe the path is. Layout fixed for this major version. */
typedef struct dp_path_certificate {
  double resolution;       /* no point of the part moved more than this (m) between two
                              checked poses of any edge of the path                     */
  double part_radius;      /* the part's radius about its origin (m): the bound's upper
                              limit; rotations count by the radius about their axis     */
  double min_clearance;    /* smallest distance to the obstacles (m, dp_scene_distance)
                              over the path's poses sampled every clearance_step of
                              point motion, vertices included; the true minimum along
                              the path is at least min_clearance - clearance_step / 2.
                              NaN without a path                                        */
  double clearance_step;   /* m                                                         */
  double clearance_margin; /* kept by the edges post-processing made (m)                */
} dp_path_certificate;

/** Copies the path's certificate. Errors: DP_ERR_NULL_POINTER. */
DP_API dp_status dp_path_get_certificate(const dp_path *path, dp_path_certificate *out);

DP_API uint64_t dp_path_validity_checks(const dp_path *path);
DP_API double dp_path_total_time(const dp_path *path);
DP_API uint64_t dp_path_seed(const dp_path *path);
DP_API const char *dp_path_planner(const dp_path *path);

/** Writes the path and its report as JSON (format "demoplan.path", docs/file-formats.md).
 *  Errors: DP_ERR_NULL_POINTER, DP_ERR_IO (file not writable). */
DP_API dp_status dp_path_write_json(const dp_path *path, const char *file);

/** Reads a path file written by dp_path_write_json (format "demoplan.path", version 1)
 *  into a new path: every dp_path_* accessor then returns what the writer's path
 *  returned (poses bit for bit). Keys the accessors do not need may be absent; unknown
 *  keys are ignored. The message of every error names the file, and the field with its
 *  index (e.g. "poses[3][4]").
 *  Errors: DP_ERR_NULL_POINTER (file, out), DP_ERR_IO (missing, a directory,
 *  unreadable), DP_ERR_PARSE (not JSON, with line and column; "format" other than
 *  "demoplan.path"; a missing or mistyped key; a pose not of 7 numbers; a solved path
 *  of fewer than 2 poses; a bad segment waypoint), DP_ERR_UNSUPPORTED ("version" other
 *  than 1, "units" other than "m", another "pose_layout"),
 *  DP_ERR_UNKNOWN_NAME (status), DP_ERR_NOT_FINITE (null, as NaN and infinity are
 *  written), DP_ERR_BAD_QUATERNION (a non-unit quaternion), DP_ERR_OUT_OF_RANGE (a
 *  negative time). On success *out owns the new path: free it with dp_path_destroy;
 *  on failure *out is NULL. Thread-safe. */
DP_API dp_status dp_path_load_json(const char *file, dp_path **out);

/** Planners selectable by name: DDRRTConnect first, then OMPL's geometric planners.
 *  dp_planner_name returns a static string, or NULL if i >= dp_planner_count(). */
DP_API size_t dp_planner_count(void);
DP_API const char *dp_planner_name(size_t i);

/* ------------------------------------------------------------------------------ */
/* Robots: URDF models, kinematics, timing of joint paths                         */
/* ------------------------------------------------------------------------------ */

/** A robot: a URDF model and, optionally, one serial chain cut from it (base link ->
 *  tip link, with a tool frame) that FK, IK and timing act on. The chain runs along the
 *  tree, up from the base to the common ancestor and down to the tip; its variables are
 *  the moving joints on that path in order (a mimic joint is driven by its leading
 *  joint, which is then a variable even when it is off the path). At most 16 variables.
 *  Immutable; share it across threads. */
typedef struct dp_robot dp_robot;

/** Joint types (dp_joint_info.type). */
#define DP_JOINT_FIXED 0
#define DP_JOINT_REVOLUTE 1
#define DP_JOINT_CONTINUOUS 2
#define DP_JOINT_PRISMATIC 3
#define DP_JOINT_FLOATING 4 /* listed by dp_robot_joint_info; never on a chain */
#define DP_JOINT_PLANAR 5   /* idem */

typedef struct dp_robot_def {
  uint32_t struct_size;
  /** Base link of the chain (copied); NULL: the model's root link. */
  const char *base_link;
  /** Tip link of the chain (copied); NULL: no chain (only the model's information;
   *  FK, IK and timing then return DP_ERR_INVALID_STATE). Default NULL. */
  const char *tip_link;
  /** tip_T_tool, the tool frame in the tip link's frame. Default identity. */
  double tool_pose[7];
  /** Folders searched, in order, for mesh paths package://<pkg>/<rest>: <dir>/<pkg>/<rest>,
   *  or <dir>/<rest> when <dir> is itself named <pkg>; then the URDF's folder and its
   *  ancestors. No environment variable is read. Strings copied; NULL with count 0. */
  const char *const *package_dirs;
  size_t package_dir_count;
  /** 1 (default): a collision mesh file that cannot be found is DP_ERR_IO. 0: such a
   *  shape is dropped with a DP_LOG_WARNING (for kinematics only). */
  int32_t require_meshes;
  /** SRDF file (read at load; NULL default): its <disable_collisions> pairs are the
   *  self-collision pairs not checked. Without it they are computed on first use: a
   *  link and its nearest ancestor with geometry, and pairs that collide in none or in
   *  all of self_collision_samples random configurations (seeded: always the same). */
  const char *srdf_path;
  /** 10..10^7. Default 1000. */
  int32_t self_collision_samples;
  /** Where joints that are not chain variables stay for collision checking and
   *  planning (e.g. the other arm): rest_joint_count names (model joints) and values
   *  (within their limits), copied. Joints not named stay at 0, clamped into their
   *  limits. NULL, NULL, 0 (default): all of them. */
  const char *const *rest_joint_names;
  const double *rest_joint_values;
  size_t rest_joint_count;
  /** MoveIt's joint_limits.yaml (read at load; NULL default; docs/file-formats.md): for
   *  each joint listed, has_velocity_limits: true with max_velocity replaces the URDF's
   *  velocity limit and has_acceleration_limits: true with max_acceleration gives the
   *  acceleration limit the URDF lacks (dp_robot_chain_limits; used by
   *  dp_robot_time_parameterize and dp_plan_robot when their def gives none).
   *  default_velocity_scaling_factor and default_acceleration_scaling_factor are kept
   *  for dp_robot_default_scaling; they are not applied by themselves. */
  const char *joint_limits_path;
  /* Appended in 0.1 (issue 16); a struct_size without them means their defaults. */
  /** The collision model -- every link's collision mesh loaded (isolated, as
   *  dp_mesh_load), the meshes' collision hierarchies built and, without srdf_path, the
   *  self-collision pairs computed (self_collision_samples configurations) -- takes from
   *  about a hundred milliseconds to seconds for vendor meshes. 1: it is built here, under
   *  time_limit_s and should_stop, and dp_robot_check, dp_robot_collision_pairs and
   *  dp_plan_robot never load anything. 0 (default): it is built by the first of those
   *  calls that needs it; dp_plan_robot counts it in its own time limit and polls its
   *  should_stop, the other two have no limit. */
  int32_t collision_at_load;
  /** Wall-clock limit of the load (s, > 0); DP_NO_TIME_LIMIT or more, +INFINITY
   *  included, is no limit. Default DP_NO_TIME_LIMIT. Polled after the URDF, the SRDF and
   *  the joint-limits file are read, before every link mesh and every millisecond while
   *  the isolated loader parses one (it is killed on a stop), before every mesh's
   *  hierarchy is built and between the pair tests of the self-collision sampling. Not
   *  interrupted: parsing one of the text files (bounded by its input size cap,
   *  dp_set_input_limit), building one mesh's hierarchy (about 1 ms per 10^4 triangles)
   *  and a mesh parsed in the calling process (DEMOPLAN_ISOLATION=off). */
  double time_limit_s;
  /** Polled with time_limit_s; non-zero cancels. Default NULL. */
  dp_should_stop_fn should_stop;
  /** Passed to should_stop. */
  void *user;
} dp_robot_def;

/** Fills def with the defaults above. NULL is ignored. */
DP_API void dp_robot_def_init(dp_robot_def *def);

/** Loads a URDF file (parsed by urdfdom). xacro:* elements left in the file are skipped
 *  with a DP_LOG_WARNING; ${...} or $(...) expressions are an error (run xacro first).
 *  Box, cylinder, sphere and mesh collision shapes are read; mesh paths are resolved
 *  (see def->package_dirs); the meshes are loaded here only with def->collision_at_load.
 *  Errors: DP_ERR_NULL_POINTER, DP_ERR_BAD_STRUCT_SIZE, DP_ERR_IO (unreadable file, a
 *  mesh that cannot be found), DP_ERR_PARSE (malformed XML with its line; no <robot>;
 *  duplicate names; a joint naming a link that is not defined; a link with two parent
 *  joints; several root links; cycles; mimic of an unknown joint; bad limits; anything
 *  urdfdom rejects, with its message), DP_ERR_UNSUPPORTED (a mesh URI scheme other than
 *  package:// and file://; a floating or planar joint on the chain), DP_ERR_UNKNOWN_NAME
 *  (base or tip link not in the model; the message lists the links), DP_ERR_NOT_FINITE
 *  and DP_ERR_BAD_QUATERNION (tool_pose), DP_ERR_INVALID_ARGUMENT (base without tip),
 *  DP_ERR_OUT_OF_RANGE (self_collision_samples, require_meshes, a rest joint value
 *  outside its limits), DP_ERR_UNKNOWN_NAME also for a rest joint name, DP_ERR_IO and
 *  DP_ERR_PARSE also for srdf_path. joint_limits_path: DP_ERR_IO (unreadable),
 *  DP_ERR_PARSE (outside the YAML subset of MoveIt's files, an unknown or duplicate key,
 *  a value of the wrong kind, has_*_limits: true without its max_*; the message names
 *  the file, line and key), DP_ERR_NOT_FINITE, DP_ERR_OUT_OF_RANGE (a limit <= 0, a
 *  scaling factor outside (0, 1]), DP_ERR_UNKNOWN_NAME (a joint not in the model).
 *  With collision_at_load (0 or 1, else DP_ERR_OUT_OF_RANGE) also the errors of building
 *  the collision model (see dp_robot_check). DP_ERR_OUT_OF_RANGE / DP_ERR_NOT_FINITE
 *  (def->time_limit_s <= 0 or NaN), DP_ERR_TIMEOUT (def->time_limit_s ran out),
 *  DP_ERR_CANCELLED (def->should_stop): *out is then NULL and every helper process the
 *  load started has been killed and reaped.
 *  On success *out owns a new object: free it with dp_robot_destroy. */
DP_API dp_status dp_robot_load_urdf(const char *path, const dp_robot_def *def, dp_robot **out);

/** As dp_robot_load_urdf from URDF text (copied). base_dir (may be NULL) resolves
 *  relative mesh paths and starts the package search. */
DP_API dp_status dp_robot_from_urdf_string(const char *xml, const char *base_dir,
                                           const dp_robot_def *def, dp_robot **out);

/** Frees a robot; NULL is accepted. */
DP_API void dp_robot_destroy(dp_robot *robot);

/** The URDF's robot name (owned by the robot), or NULL for NULL. */
DP_API const char *dp_robot_name(const dp_robot *robot);

/** Links of the model, in file order; 0 / NULL for NULL or an index out of range. */
DP_API size_t dp_robot_link_count(const dp_robot *robot);
DP_API const char *dp_robot_link_name(const dp_robot *robot, size_t i);

/** A joint of the model. Strings are owned by the robot. Layout fixed for this major
 *  version. */
typedef struct dp_joint_info {
  const char *name;
  const char *parent_link;
  const char *child_link;
  int32_t type;                /* DP_JOINT_*                                          */
  int32_t has_position_limits; /* 1 for revolute and prismatic joints                 */
  double lower, upper;         /* rad or m; 0 without position limits                 */
  double max_velocity;         /* rad/s or m/s; 0 when the URDF gives none            */
  double max_effort;           /* N m or N; 0 when the URDF gives none                */
  const char *mimic_joint;     /* the leading joint, or NULL                          */
  double mimic_multiplier;     /* value = multiplier * leader + offset (0 if no mimic) */
  double mimic_offset;
} dp_joint_info;

/** Number of joints of the model (fixed ones included), in file order; 0 for NULL. */
DP_API size_t dp_robot_joint_count(const dp_robot *robot);

/** Describes model joint i. Errors: DP_ERR_NULL_POINTER, DP_ERR_OUT_OF_RANGE. */
DP_API dp_status dp_robot_joint_info(const dp_robot *robot, size_t i, dp_joint_info *out);

/** Number of chain variables (the length of every joint vector below); 0 without a
 *  chain or for NULL. */
DP_API size_t dp_robot_dof(const dp_robot *robot);

/** Model joint index (for dp_robot_joint_info) of chain variable k, or -1. */
DP_API int64_t dp_robot_chain_joint(const dp_robot *robot, size_t k);

/** The chain's limits as loaded, n = dof values each (out; either may be NULL):
 *  max_velocity from the URDF or def->joint_limits_path, max_acceleration from
 *  joint_limits_path (0 for a joint it does not give: URDF has no acceleration limits).
 *  Errors: DP_ERR_NULL_POINTER (robot), DP_ERR_INVALID_STATE (no chain),
 *  DP_ERR_INVALID_ARGUMENT (n != dof). Thread-safe. */
DP_API dp_status dp_robot_chain_limits(const dp_robot *robot, double *max_velocity,
                                       double *max_acceleration, size_t n);

/** The default_velocity_scaling_factor and default_acceleration_scaling_factor of
 *  def->joint_limits_path (1 when absent or without such a file), for the caller to put
 *  into dp_timing_def / dp_robot_plan_def (MoveIt applies them to requests that give no
 *  scaling; demoplan applies only the def's). Either output may be NULL.
 *  Errors: DP_ERR_NULL_POINTER (robot). Thread-safe. */
DP_API dp_status dp_robot_default_scaling(const dp_robot *robot, double *velocity_scaling,
                                          double *acceleration_scaling);

/** Forward kinematics: base_T_tool for the n = dof joint values q (rad or m), written
 *  to pose. Errors: DP_ERR_NULL_POINTER, DP_ERR_INVALID_STATE (no chain),
 *  DP_ERR_INVALID_ARGUMENT (n != dof; the message lists the joints), DP_ERR_NOT_FINITE,
 *  DP_ERR_OUT_OF_RANGE (a value outside its limits by more than 1e-9, naming the joint).
 *  Thread-safe. */
DP_API dp_status dp_robot_fk(const dp_robot *robot, const double *q, size_t n, double pose[7]);

typedef struct dp_ik_def {
  uint32_t struct_size;
  /** Tolerances on |p - p_target| (m) and on the rotation angle (rad); > 0.
   *  Defaults 1e-5 and 1e-5. */
  double position_tolerance;
  double orientation_tolerance;
  /** Levenberg-Marquardt iterations per attempt, 1..100000. Default 60. */
  int32_t max_iterations;
  /** Attempts: the seed first, then random restarts within the limits, 1..1000000.
   *  Default 200. */
  int32_t max_attempts;
  /** Seed of the restarts: same seed, same answer. Default 0. */
  uint64_t random_seed;
  /** Wall-clock limit of the call (s, > 0); DP_NO_TIME_LIMIT or more, +INFINITY
   *  included, is no limit. Default DP_NO_TIME_LIMIT. (Appended: callers built against
   *  the smaller struct get the default.) */
  double time_limit_s;
  /** Polled at least every millisecond; non-zero cancels. Default NULL. */
  dp_should_stop_fn should_stop;
  /** Passed to should_stop. */
  void *user;
} dp_ik_def;

/** Fills def with the defaults above. NULL is ignored. */
DP_API void dp_ik_def_init(dp_ik_def *def);

/** Outcome of dp_robot_ik. Layout fixed for this major version. */
typedef struct dp_ik_result {
  int32_t solved;           /* 1: q reaches the pose within both tolerances          */
  int32_t attempts;         /* attempts made                                         */
  int32_t iterations;       /* iterations over all attempts                          */
  double position_error;    /* m, of the q returned                                  */
  double orientation_error; /* rad, of the q returned                                */
} dp_ik_result;

/** Inverse kinematics: joint values q (n = dof doubles, out) within the limits with
 *  base_T_tool = pose. Starts from seed (n values within the limits; the answer is the
 *  one this seed leads to when it converges, else one from a random restart, revolute
 *  joints shifted by 2 pi towards the seed where the limits allow). An unreachable pose
 *  is not an error: result->solved is 0, q holds the closest configuration found and the
 *  result its residual. def may be NULL.
 *  Errors: DP_ERR_NULL_POINTER, DP_ERR_BAD_STRUCT_SIZE, DP_ERR_INVALID_STATE (no chain),
 *  DP_ERR_INVALID_ARGUMENT (n != dof), DP_ERR_NOT_FINITE, DP_ERR_BAD_QUATERNION,
 *  DP_ERR_OUT_OF_RANGE (seed outside its limits; a def field out of range).
 *  DP_ERR_TIMEOUT (def->time_limit_s ran out) and DP_ERR_CANCELLED (def->should_stop)
 *  before a solution was found: q and *result still hold the closest configuration
 *  found so far (result->attempts may be 0 after a very short limit). Thread-safe. */
DP_API dp_status dp_robot_ik(const dp_robot *robot, const double pose[7], const double *seed,
                             size_t n, const dp_ik_def *def, double *q, dp_ik_result *result);

/* ------------------------------------------------------------------------------ */
/* Trajectories                                                                   */
/* ------------------------------------------------------------------------------ */

/** A timed joint trajectory: points with times, positions, velocities, accelerations.
 *  Immutable; share it across threads. */
typedef struct dp_trajectory dp_trajectory;

typedef struct dp_timing_def {
  uint32_t struct_size;
  /** Per-joint velocity limits (dof values, rad/s or m/s, > 0; copied). NULL (default):
   *  the robot's (the URDF's, or its joint_limits_path's). */
  const double *max_velocity;
  /** Per-joint acceleration limits (dof values, > 0; copied). NULL (default): the
   *  robot's from dp_robot_def.joint_limits_path, which must then give every chain
   *  joint one (URDF has none). */
  const double *max_acceleration;
  /** Corners of the joint path are rounded by circular blends that pass at most this
   *  far from them (rad or m, joint-space norm); 0 stops at every corner. Default 0.01. */
  double path_tolerance;
  /** Sampling rate, (0, 1e6] Hz. Default 100. */
  double rate_hz;
  /** Velocity and acceleration scaling factors, (0, 1] (MoveIt's meaning): the timing
   *  keeps every joint within scaling * its limit. Defaults 1. */
  double velocity_scaling;
  double acceleration_scaling;
  /** Wall-clock limit of dp_robot_time_parameterize (s, > 0); DP_NO_TIME_LIMIT or more,
   *  +INFINITY included, is no limit. Default DP_NO_TIME_LIMIT. dp_plan_robot ignores
   *  this and the two fields below (its own time_limit_s and should_stop cover it).
   *  (Appended in 0.1, issue 16: callers built against the smaller struct get the
   *  default.) */
  double time_limit_s;
  /** Polled at least every millisecond of work; non-zero cancels. Default NULL. */
  dp_should_stop_fn should_stop;
  /** Passed to should_stop. */
  void *user;
} dp_timing_def;

/** Fills def with the defaults above. NULL is ignored. */
DP_API void dp_timing_def_init(dp_timing_def *def);

/** Times the joint path through n waypoints (n * dof doubles, row-major, each within the
 *  limits) as fast as the scaled velocity and acceleration limits allow: time-optimal path
 *  parameterization (reachability analysis) along the blended path, from rest to rest,
 *  sampled every 1 / rate_hz seconds plus the end time (at least t = 0 and the end time,
 *  whatever the rate). Every sample meets every limit
 *  and lies on the blended path (within path_tolerance of the polyline).
 *  Errors: DP_ERR_NULL_POINTER (also max_acceleration NULL when the robot has no
 *  acceleration limit for some joint, naming it), DP_ERR_BAD_STRUCT_SIZE,
 *  DP_ERR_INVALID_STATE (no chain), DP_ERR_TOO_FEW_POSES (n < 2), DP_ERR_NOT_FINITE,
 *  DP_ERR_OUT_OF_RANGE (a waypoint outside the limits, naming it and the joint; a limit
 *  <= 0 or a URDF joint without velocity limit; rate, tolerance, a scaling factor outside
 *  (0, 1]; more than 10^8 samples; def->time_limit_s NaN or <= 0), DP_ERR_TIMEOUT
 *  (def->time_limit_s ran out), DP_ERR_CANCELLED (def->should_stop); both leave *out NULL.
 *  On success *out owns a new object: free it with dp_trajectory_destroy. Thread-safe. */
DP_API dp_status dp_robot_time_parameterize(const dp_robot *robot, const double *waypoints,
                                            size_t n, const dp_timing_def *def,
                                            dp_trajectory **out);

/** Frees a trajectory; NULL is accepted. */
DP_API void dp_trajectory_destroy(dp_trajectory *trajectory);

/** Number of points, joints per point, duration (s); 0 for NULL. */
DP_API size_t dp_trajectory_count(const dp_trajectory *trajectory);
DP_API size_t dp_trajectory_dof(const dp_trajectory *trajectory);
DP_API double dp_trajectory_duration(const dp_trajectory *trajectory);

/** Name of joint i (owned by the trajectory), or NULL if out of range. */
DP_API const char *dp_trajectory_joint_name(const dp_trajectory *trajectory, size_t i);

/** Copies the times (count doubles, s) or the positions, velocities, accelerations
 *  (count * dof doubles, row-major). capacity and *count are in points. Buffer rule: see
 *  the top of the file. Errors: DP_ERR_NULL_POINTER (trajectory or count),
 *  DP_ERR_BUFFER_TOO_SMALL. */
DP_API dp_status dp_trajectory_times(const dp_trajectory *trajectory, double *out,
                                     size_t capacity, size_t *count);
DP_API dp_status dp_trajectory_positions(const dp_trajectory *trajectory, double *out,
                                         size_t capacity, size_t *count);
DP_API dp_status dp_trajectory_velocities(const dp_trajectory *trajectory, double *out,
                                          size_t capacity, size_t *count);
DP_API dp_status dp_trajectory_accelerations(const dp_trajectory *trajectory, double *out,
                                             size_t capacity, size_t *count);

/** Writes the trajectory as JSON for a controller (format "demoplan.trajectory",
 *  version 2, docs/file-formats.md): shaped like ROS trajectory_msgs/JointTrajectory
 *  (header, joint_names, points with positions, velocities, accelerations, effort and
 *  time_from_start as {sec, nanosec}, plus "seconds"), and naming the robot, the chain
 *  (base and tip links, tool frame), the base pose and grasp (dp_plan_robot; null for a
 *  dp_robot_time_parameterize trajectory), each joint's velocity and acceleration limit
 *  and where it came from, and the scaling used. file is replaced.
 *  Errors: DP_ERR_NULL_POINTER (trajectory, file), DP_ERR_INVALID_STATE (no points: an
 *  unsolved dp_plan_robot result), DP_ERR_IO (file cannot be created or written).
 *  Thread-safe. */
DP_API dp_status dp_trajectory_write_json(const dp_trajectory *trajectory, const char *file);

/** Writes the trajectory as CSV: a header row "time_from_start,position.<joint>...,
 *  velocity.<joint>...,acceleration.<joint>..." (the chain's joints in order), then one
 *  row per point, numbers with 17 significant digits (s, rad or m and their
 *  derivatives). file is replaced. Errors as dp_trajectory_write_json. Thread-safe. */
DP_API dp_status dp_trajectory_write_csv(const dp_trajectory *trajectory, const char *file);

/* ------------------------------------------------------------------------------ */
/* Robot motion along an object path: collision, planning with a fixed grasp      */
/* ------------------------------------------------------------------------------ */

/** Where a robot configuration collides (dp_robot_check). Layout fixed for this major
 *  version. */
typedef struct dp_robot_contact {
  int32_t colliding;  /* 1: in collision                                             */
  int32_t link;       /* model link index (dp_robot_link_name) or -1                 */
  int32_t other_link; /* self-collision: the second link; else -1                    */
  int32_t obstacle;   /* scene obstacle index (dp_scene_obstacle_name) or -1         */
} dp_robot_contact;

/** Checks the chain configuration q (n = dof values within the limits) for collisions:
 *  every link's collision shapes against the obstacles of a committed scene (NULL: no
 *  obstacles) with the chain's base link at world_T_base (NULL: identity), and the
 *  robot's self-collision pairs. Joints off the chain stay at their rest values
 *  (dp_robot_def.rest_joint_names). Unless the robot was loaded with
 *  dp_robot_def.collision_at_load, the first call builds the robot's collision model
 *  (meshes loaded, the self-collision pairs read from def->srdf_path or computed), with
 *  no time limit, and keeps it: later calls and dp_plan_robot reuse it. The scene's
 *  obstacle hierarchies are those its commit built (shared, not rebuilt).
 *  Errors: DP_ERR_NULL_POINTER, DP_ERR_INVALID_STATE (no
 *  chain; scene not committed), DP_ERR_INVALID_ARGUMENT (n != dof), DP_ERR_NOT_FINITE,
 *  DP_ERR_BAD_QUATERNION, DP_ERR_OUT_OF_RANGE (q outside its limits), DP_ERR_IO,
 *  DP_ERR_PARSE, DP_ERR_BAD_MESH (a mesh that cannot be loaded). Thread-safe. */
DP_API dp_status dp_robot_check(const dp_robot *robot, const dp_scene *scene,
                                const double world_T_base[7], const double *q, size_t n,
                                dp_robot_contact *out);

/** Why a self-collision pair is not checked (dp_robot_collision_pairs). */
#define DP_PAIR_SRDF 0     /* listed in the SRDF's disable_collisions               */
#define DP_PAIR_ADJACENT 1 /* a link and its nearest ancestor with geometry          */
#define DP_PAIR_NEVER 2    /* in collision in none of the random configurations      */
#define DP_PAIR_ALWAYS 3   /* in collision in all of them                            */

/** Self-collision pairs of the collision model (built as by dp_robot_check): pairs of
 *  link indices, 2 int32 per pair. which = 0: the pairs checked; 1: the pairs disabled.
 *  reasons (may be NULL, else capacity entries) receives DP_PAIR_* per disabled pair
 *  (-1 for checked pairs). Buffer rule: see the top of the file (capacity and *count in
 *  pairs). Errors: DP_ERR_NULL_POINTER, DP_ERR_OUT_OF_RANGE (which),
 *  DP_ERR_BUFFER_TOO_SMALL, and those of building the model (see dp_robot_check). */
DP_API dp_status dp_robot_collision_pairs(const dp_robot *robot, int32_t which, int32_t *pairs,
                                          int32_t *reasons, size_t capacity, size_t *count);

/** Outcomes of dp_plan_robot (dp_robot_plan_report.outcome). */
#define DP_ROBOT_PLAN_SOLVED 0          /* the trajectory is timed and checked        */
#define DP_ROBOT_PLAN_NO_IK 1           /* some path poses have no collision-free IK  */
#define DP_ROBOT_PLAN_PLANNING_FAILED 2 /* a break could not be bridged in joint space */
#define DP_ROBOT_PLAN_TIMEOUT 3         /* def->time_limit_s ran out                  */
#define DP_ROBOT_PLAN_CANCELLED 4       /* def->should_stop asked to stop             */
#define DP_ROBOT_PLAN_IN_COLLISION 5    /* the timed trajectory could not be made free */

/** Static name of a DP_ROBOT_PLAN_* value ("solved", "no_ik", "planning_failed",
 *  "timeout", "cancelled", "in_collision"; as in the trajectory reports), or NULL if
 *  unknown. */
DP_API const char *dp_robot_plan_outcome_name(int32_t outcome);

typedef struct dp_robot_plan_def {
  uint32_t struct_size;
  /** world_T_base: the chain's base link in the scene frame. Default identity. */
  double world_T_base[7];
  /** The grasp object_T_tool: the tool frame (dp_robot_def.tool_pose on the tip) in the
   *  object's frame, fixed for the whole motion. Default identity. */
  double object_T_tool[7];
  /** Start configuration (dof values within the limits; copied): the first pose's
   *  collision-free IK solution nearest to it is taken. NULL (default): the middle of
   *  every joint's range. */
  const double *seed;
  /** Per-joint velocity limits (dof values, > 0; copied). NULL (default): the robot's
   *  (the URDF's, or its joint_limits_path's). */
  const double *max_velocity;
  /** Per-joint acceleration limits (dof values, > 0; copied). NULL (default): the
   *  robot's from dp_robot_def.joint_limits_path, and default_max_acceleration for the
   *  joints it does not give (URDF has no acceleration limits). */
  const double *max_acceleration;
  /** Default 1.0 (rad/s^2 or m/s^2), > 0. */
  double default_max_acceleration;
  /** The object path is densified so that no step exceeds these. Defaults 0.002 m and
   *  0.02 rad; > 0. */
  double max_translation_step;
  double max_rotation_step;
  /** A larger joint change between neighbouring samples is a break (rad or m).
   *  Default 0.2; > 0. */
  double max_joint_step;
  /** Largest joint change between collision checks along joint segments. Default
   *  0.01; > 0. */
  double check_resolution;
  /** Blend tolerance of the timing (see dp_timing_def.path_tolerance); reduced
   *  automatically if a blend collides. Default 1e-4; >= 0. */
  double path_tolerance;
  /** Sampling rate of the trajectory, (0, 1e6] Hz. Default 100. */
  double rate_hz;
  /** Wall-clock limit of the whole call (s, > 0; DP_NO_TIME_LIMIT or more, +INFINITY
   *  included, is no limit), counted from its start: checking the poses, building the
   *  robot's collision model on first use (dp_robot_def.collision_at_load), following
   *  the path, joint-space planning, the timing and the final checks all spend it.
   *  Default 10. NaN is DP_ERR_NOT_FINITE. */
  double time_limit_s;
  /** Polled at least every millisecond in every phase (the timing included; while a
   *  link mesh is parsed by the isolated loader, every millisecond too); may be NULL
   *  (default). Not interrupted: building one link mesh's collision hierarchy (about
   *  1 ms per 10^4 triangles). */
  dp_should_stop_fn should_stop;
  void *user;
  /** Seed of the IK restarts and the joint-space planner. Default 0. */
  uint64_t random_seed;
  /** 1 (default): check self-collision; 0: not. */
  int32_t self_collision;
  /** 1 (default): check the scene's object, carried by the grasp, against the
   *  obstacles; 0: not. */
  int32_t check_held_object;
  /** Velocity and acceleration scaling factors, (0, 1] (as dp_timing_def's): the
   *  trajectory keeps every joint within scaling * its limit. Defaults 1. */
  double velocity_scaling;
  double acceleration_scaling;
} dp_robot_plan_def;

/** Fills def with the defaults above. NULL is ignored. */
DP_API void dp_robot_plan_def_init(dp_robot_plan_def *def);

/** The joint motion of the robot carrying the scene's object along object_poses7 (n >= 1
 *  poses world_T_object, n * 7 doubles, e.g. a planned object path): the path is
 *  densified; at every sample the tool must be at world_T_object * object_T_tool; IK is
 *  warm-started from the previous sample; where IK fails, a joint jumps by more than
 *  max_joint_step, or the joint segment collides, the next reachable sample is joined by
 *  a joint-space path (DD-RRT-Connect, the object carried along). Collision: links
 *  against the obstacles, self-collision, the held object against the obstacles. Then
 *  the joint path is timed (as dp_robot_time_parameterize, from rest to rest) and every
 *  sample is checked against the limits and for collision.
 *  Planning outcomes are not errors: on DP_OK *out holds a trajectory whose report
 *  (dp_trajectory_plan_report) says whether it is solved; an unsolved one has no
 *  points, and dp_trajectory_message says why (a timeout or cancel names the phase it
 *  came in, e.g. "... while sampling the trajectory").
 *  Errors: DP_ERR_NULL_POINTER, DP_ERR_BAD_STRUCT_SIZE, DP_ERR_INVALID_STATE (no chain;
 *  scene not committed), DP_ERR_TOO_FEW_POSES (n = 0), DP_ERR_NOT_FINITE,
 *  DP_ERR_BAD_QUATERNION (naming the pose), DP_ERR_INVALID_ARGUMENT, DP_ERR_OUT_OF_RANGE
 *  (seed outside the limits; a def field, def->time_limit_s <= 0, a scaling factor outside (0, 1]; a limit <= 0
 *  or a URDF joint without velocity limit), and those of building the collision model (see dp_robot_check). On success
 *  free *out with dp_trajectory_destroy. The robot and scene may be shared with other
 *  threads during the call. */
DP_API dp_status dp_plan_robot(const dp_robot *robot, const dp_scene *scene,
                               const double *object_poses7, size_t n,
                               const dp_robot_plan_def *def, dp_trajectory **out);

/** What dp_plan_robot did. Layout fixed for this major version. */
typedef struct dp_robot_plan_report {
  int32_t outcome;          /* DP_ROBOT_PLAN_*                                       */
  int32_t reserved;
  uint64_t samples;         /* path samples after densification                       */
  uint64_t followed;        /* samples reached by following the path                  */
  uint64_t breaks;          /* gaps handed to joint-space planning                    */
  uint64_t ik_failures;     /* samples without a collision-free IK solution           */
  double blend_tolerance;   /* path tolerance the timing finally used                 */
  double time_scaling;      /* >= 1, the timing's final uniform stretch               */
  double seconds;           /* wall time of the call                                  */
} dp_robot_plan_report;

/** The report of a trajectory made by dp_plan_robot. A trajectory from
 *  dp_robot_time_parameterize reports DP_ROBOT_PLAN_SOLVED and zero counts.
 *  Errors: DP_ERR_NULL_POINTER. */
DP_API dp_status dp_trajectory_plan_report(const dp_trajectory *trajectory,
                                           dp_robot_plan_report *out);

/** A sentence on the outcome (owned by the trajectory; "" if none); NULL for NULL. */
DP_API const char *dp_trajectory_message(const dp_trajectory *trajectory);

/* ------------------------------------------------------------------------------ */
/* Marker capture: detection, cameras, marker objects, multi-camera tracking      */
/* ------------------------------------------------------------------------------ */

/* File formats (docs/file-formats.md): cameras are OpenCV calibration files (YAML,
 * XML or JSON with camera_matrix, distortion_coefficients, image_width, image_height);
 * marker objects are JSON (object name, dictionary, markers with id, side and
 * object_T_marker); a rig file lists the cameras with their world_T_camera and their
 * frames (an image folder or a video). Pixel coordinates follow OpenCV: integer values
 * at pixel centres. Dictionaries: any OpenCV predefined name ("DICT_6X6_250",
 * "DICT_APRILTAG_36h11", also "6x6_250", "tag36h11"), or the path of a custom
 * dictionary file. */

#define DP_PIXEL_GRAY8 1
#define DP_PIXEL_BGR8 2
#define DP_PIXEL_RGB8 3

/** A caller's image, read during the call only (copied if kept). Layout fixed for this
 *  major version. */
typedef struct dp_image {
  const uint8_t *data; /* the first row                                           */
  int32_t width;       /* pixels, 1..65536                                        */
  int32_t height;
  size_t stride;       /* bytes from one row to the next, >= width * channels      */
  int32_t format;      /* DP_PIXEL_*                                               */
} dp_image;

/** Corner refinement. EDGES (default): line fits to the marker's four outer edges,
 *  0.03-0.1 px on rendered 1080p frames and unbiased on real ones; the others are
 *  OpenCV 4.6's own methods (APRILTAG corrected for its +0.5 px offset). */
#define DP_CORNERS_EDGES 0
#define DP_CORNERS_NONE 1
#define DP_CORNERS_SUBPIX 2
#define DP_CORNERS_CONTOUR 3
#define DP_CORNERS_APRILTAG 4

/** Which detector finds the markers. AUTO (default): the AprilTag library (AprilTag 3,
 *  Debian's libapriltag) for the AprilTag families it shares with OpenCV
 *  (DICT_APRILTAG_16h5, _25h9, _36h10, _36h11) with the EDGES, NONE and APRILTAG
 *  refinements, OpenCV 4.6's aruco module otherwise. On the shared real photos the
 *  library finds 47 of 47 tag36h11 tags, OpenCV 20 (docs/benchmarks.md). OPENCV:
 *  always OpenCV. APRILTAG: the library, and DP_ERR_INVALID_ARGUMENT for another
 *  dictionary or the SUBPIX / CONTOUR refinements (OpenCV's, which need its detector).
 *  With the library, APRILTAG refinement is the library's own edge refinement
 *  (refine_edges), NONE its quad corners, EDGES demoplan's edge fit from them. */
#define DP_DETECTOR_AUTO 0
#define DP_DETECTOR_OPENCV 1
#define DP_DETECTOR_APRILTAG 2

typedef struct dp_detect_def {
  uint32_t struct_size;
  /** Dictionary name or custom dictionary file (not copied; read during the call).
   *  Default "DICT_6X6_250". */
  const char *dictionary;
  /** DP_CORNERS_*. Default DP_CORNERS_EDGES. */
  int32_t refinement;
  /** Optional calibration file: the image must have its size. Default NULL. */
  const char *camera_file;
  /** Marker side (m, the outer edge of the black square); with camera_file, each
   *  marker's pose is computed. 0 (default): no poses. */
  double marker_side;
  /* Appended in 0.1 (issue 16); a struct_size without them means their defaults. */
  /** Wall-clock limit of the call (s, > 0); DP_NO_TIME_LIMIT or more, +INFINITY
   *  included, is no limit. Default DP_NO_TIME_LIMIT. With a limit or should_stop the
   *  detection runs on a worker thread while the calling thread polls both every half
   *  millisecond and returns as soon as either says stop; the worker, told to stop, ends
   *  at its next step: OpenCV's threshold and contour passes are single calls (about
   *  0.1 s for a 1 MP noise image, less for photos; images over 1024 px a side are
   *  searched downscaled), and with DP_CORNERS_APRILTAG its AprilTag quad search (up to
   *  about 1 s for a 1 MP noise image) is one. It owns copies of what it reads (the image
   *  is copied before the call can return, polled between bands of rows). At most 8 such
   *  workers run at once: a call that finds 8 abandoned ones still ending waits for one,
   *  within its limit. Without a limit and should_stop it runs on the calling thread. */
  double time_limit_s;
  /** Polled with time_limit_s, on the calling thread; non-zero cancels. Default NULL. */
  dp_should_stop_fn should_stop;
  /** Passed to should_stop. */
  void *user;
  /* Appended in 0.1 (issue 13); a struct_size without it means its default. */
  /** DP_DETECTOR_*. Default DP_DETECTOR_AUTO. The library's quad search runs on the
   *  image decimated by 2 when its longer side exceeds 1024 px (quads then fitted at
   *  full resolution), at full resolution otherwise; it is one call that a stop
   *  cannot cut (the abandoned worker ends after it). */
  int32_t detector;
} dp_detect_def;

/** Fills def with the defaults above. NULL is ignored. */
DP_API void dp_detect_def_init(dp_detect_def *def);

/** One detected marker. Layout fixed for this major version. */
typedef struct dp_marker {
  int32_t id;
  int32_t refined;           /* 1: corners refined; 0: refinement refused (e.g. a
                                grazing view), the detector's raw corners (~1-2 px)   */
  double corners[8];         /* x0 y0 x1 y1 x2 y2 x3 y3 (px), clockwise from the
                                marker's top-left, as cv::aruco::detectMarkers       */
  int32_t has_pose;          /* 1 when camera_file and marker_side were given         */
  double pose[7];            /* camera_T_marker: the better of the two solutions of a
                                single square (SOLVEPNP_IPPE_SQUARE)                  */
  double rms_px;             /* its reprojection RMS                                 */
  double alternative_rms_px; /* the other solution's; close to rms_px = ambiguous    */
} dp_marker;

/** Detects the markers of a dictionary in one image (no tracking). Several markers may
 *  share an id. Buffer rule: see the top of the file (out == NULL detects and counts).
 *  The candidates are OpenCV 4.6's cv::aruco::detectMarkers' (the same markers and
 *  corners), found in stages that stay linear in the candidates (a textured 1024 px
 *  image of 2*10^4 candidate squares kept OpenCV's own call busy for 85 s; figures in
 *  docs/benchmarks.md).
 *  Errors: DP_ERR_NULL_POINTER, DP_ERR_BAD_STRUCT_SIZE, DP_ERR_UNKNOWN_NAME (dictionary,
 *  format, refinement), DP_ERR_OUT_OF_RANGE (image size, stride, marker_side;
 *  def->time_limit_s <= 0), DP_ERR_NOT_FINITE (def->time_limit_s NaN), DP_ERR_IO /
 *  DP_ERR_PARSE (dictionary or calibration file), DP_ERR_INVALID_ARGUMENT (image size
 *  differs from the calibration; both sizes named), DP_ERR_BUFFER_TOO_SMALL,
 *  DP_ERR_TIMEOUT (def->time_limit_s ran out), DP_ERR_CANCELLED (def->should_stop); after
 *  either nothing is written to out or *count. Thread-safe. */
DP_API dp_status dp_detect_markers(const dp_image *image, const dp_detect_def *def,
                                   dp_marker *out, size_t capacity, size_t *count);

/** As dp_detect_markers, reading an image file. Errors also DP_ERR_IO (missing or
 *  unreadable file), DP_ERR_PARSE (not decodable). */
DP_API dp_status dp_detect_markers_file(const char *path, const dp_detect_def *def,
                                        dp_marker *out, size_t capacity, size_t *count);

/** How one marker was found (dp_detect_markers_ex). Layout fixed for this major
 *  version. */
typedef struct dp_marker_quality {
  int32_t detector;       /* DP_DETECTOR_OPENCV or DP_DETECTOR_APRILTAG: which found it */
  int32_t hamming;        /* bits the AprilTag library corrected (0..2); -1 for OpenCV */
  double decision_margin; /* the AprilTag library's decode margin: the mean distance of
                             the code's cells from the decision threshold (grey levels;
                             higher is a surer decode); -1 for OpenCV                 */
} dp_marker_quality;

/** As dp_detect_markers (image given) or dp_detect_markers_file (path given): exactly one
 *  of image and path is non-NULL (DP_ERR_INVALID_ARGUMENT otherwise). quality may be
 *  NULL; else it has room for capacity entries and quality[i] describes out[i]. */
DP_API dp_status dp_detect_markers_ex(const dp_image *image, const char *path,
                                      const dp_detect_def *def, dp_marker *out,
                                      dp_marker_quality *quality, size_t capacity,
                                      size_t *count);

/** A tracker: calibrated cameras and marker objects in, per multi-camera frame the pose
 *  of every object, and demonstrations out. Images pushed with times within
 *  sync_tolerance_s of the first image of the open frame form one frame; a later image,
 *  closes the frame (a second image of a camera within it is DP_ERR_BAD_TIMESTAMPS).
 *  An object no camera saw in a frame is reported missing, never interpolated; so is an object whose views
 *  fail the consistency gate (dp_tracker_def.reprojection_gate_px). A working object:
 *  one thread at a time. */
typedef struct dp_tracker dp_tracker;

typedef struct dp_tracker_def {
  uint32_t struct_size;
  /** DP_CORNERS_*. Default DP_CORNERS_EDGES. */
  int32_t refinement;
  /** 1 (default): track markers from frame to frame (a full search every 10 frames);
   *  0: search every image whole (~10x slower at 1080p). */
  int32_t tracking;
  /** Images of different cameras within this of a frame's first image are one frame
   *  (dp_capture's pairing rule); two images of one camera must be farther apart.
   *  Default 0.008 s; 0..1. */
  double sync_tolerance_s;
  /** Robust loss: reprojection residuals beyond this count linearly. Default 1.5 px. */
  double huber_px;
  /** A marker whose RMS after the fit exceeds this is dropped and the pose refitted
   *  (partial occlusion). Default 4 px. */
  double outlier_marker_px;
  /* Appended in 0.1 (issue 13); a struct_size without them means their defaults. */
  /** Consistency gate (px, > 0): per frame and object, a camera whose markers' median
   *  RMS at the pose fused from all cameras exceeds this is dropped for that frame and
   *  the pose fused again from the rest. The cameras kept must be a strict majority of
   *  those that saw the object and fit within the gate (a lone camera's own fit too);
   *  otherwise the object is missing in that frame (never a guess). Default 4 px. */
  double reprojection_gate_px;
  /** A marker whose side and pixel width put it farther than this from the camera (or
   *  nearer than 0.01 m) is implausible -- wrong units in the marker layout -- and not
   *  used. Default 10 m; > 0.01. */
  double max_marker_distance_m;
  /** Optional names of the objects the caller will ask dp_tracker_demo for (strings
   *  read during the call): dp_tracker_create and dp_capture check them after reading
   *  the layout and before opening any frame: DP_ERR_UNKNOWN_NAME (listing the names),
   *  DP_ERR_INVALID_ARGUMENT (moving == fixed). Default NULL: not checked. */
  const char *moving;
  const char *fixed;
  /* Appended in 0.1 (issues 16, 13); a struct_size without them means their defaults. */
  /** Wall-clock limit of dp_capture (s, > 0), from the call; DP_NO_TIME_LIMIT or more,
   *  +INFINITY included, is no limit. Default DP_NO_TIME_LIMIT. dp_tracker_create
   *  ignores it (its calibration files are read under the isolated loader's limit). */
  double time_limit_s;
  /** DP_DETECTOR_* as in dp_detect_def (its full searches and search windows). Default
   *  DP_DETECTOR_AUTO. */
  int32_t detector;
} dp_tracker_def;

/** Fills def with the defaults above. NULL is ignored. */
DP_API void dp_tracker_def_init(dp_tracker_def *def);

/** Makes a tracker from camera_count calibration files (strings read during the call),
 *  their poses world_T_camera (camera_count * 7 doubles; NULL allowed for one camera:
 *  identity) and a marker-object file. def may be NULL (defaults).
 *  Errors: DP_ERR_NULL_POINTER, DP_ERR_BAD_STRUCT_SIZE, DP_ERR_OUT_OF_RANGE
 *  (camera_count 1..64, def fields), DP_ERR_NOT_FINITE, DP_ERR_BAD_QUATERNION (naming
 *  the camera), DP_ERR_UNKNOWN_NAME (refinement, dictionary; def->moving or def->fixed
 *  not an object of the layout, listing the names), DP_ERR_IO, DP_ERR_PARSE (a file,
 *  naming the field), DP_ERR_INVALID_ARGUMENT (duplicate marker ids across objects or
 *  duplicate names; def->moving == def->fixed). On success free *out with
 *  dp_tracker_destroy. */
DP_API dp_status dp_tracker_create(const char *const *camera_files,
                                   const double *world_T_cameras7, size_t camera_count,
                                   const char *objects_file, const dp_tracker_def *def,
                                   dp_tracker **out);

/** Progress of a capture: frames done, and the total (-1 if unknown). */
typedef void (*dp_frame_progress_fn)(int64_t frames_done, int64_t frames_total, void *user);

/** Runs a whole recording: the cameras, poses and frame sources of a rig file (image
 *  folders, files in name order, or videos) through a new tracker, then checks the rig
 *  as dp_tracker_check does. progress and should_stop may be NULL; progress gets the
 *  frames closed so far, on the calling thread.
 *
 *  Limits: without should_stop and def->time_limit_s the capture runs on the calling
 *  thread. With either, it runs on a worker thread while the calling thread polls both
 *  every half millisecond (and forwards progress, every count once and in order) and
 *  returns DP_ERR_TIMEOUT or DP_ERR_CANCELLED as soon as one says stop, with *out NULL.
 *  The abandoned worker ends after the image it is decoding and searching (one image's
 *  detection, tens of milliseconds at 1080p); it owns copies of everything it reads.
 *  At most 8 such workers run at once (shared with dp_detect_markers and
 *  dp_calibrate_rig); a call that finds 8 still ending waits for one, within its limit.
 *
 *  Pairing rule (the only one): camera c's frame k is taken at the k-th time of the
 *  camera's "timestamps" (a file of seconds, one per line; the number in each image's
 *  file name; or the video container's frame times: docs/file-formats.md) or, without
 *  them, at k / fps. All
 *  cameras' images are pushed in time order (ties in camera order), so frames form as
 *  for dp_tracker_push_frame: images within sync_tolerance_s of the first image of a
 *  frame, at most one per camera. A camera without an image in a frame is absent from
 *  it (dp_camera_report.frames_without counts them). Without timestamps a dropped or
 *  extra frame cannot be located, so the last frames of cameras timed by fps, at
 *  (frames - 1) / fps, must be less than one frame period of the slower camera apart:
 *  equal counts at equal rates, or counts in proportion to the rates (30 and 15 fps
 *  over the same seconds pair every other frame of the faster camera).
 *
 *  Errors: those of dp_tracker_create (including def->moving / def->fixed, checked
 *  before any frame source is opened) and of the frames (DP_ERR_IO, DP_ERR_PARSE,
 *  DP_ERR_INVALID_ARGUMENT for an image size that differs from its calibration,
 *  naming the camera and time), DP_ERR_OUT_OF_RANGE (more than 64 cameras in the rig
 *  file, found before any file it names is opened), DP_ERR_PARSE also for a frame
 *  source that yields no frame at all (an undecodable or empty video),
 *  DP_ERR_BAD_TIMESTAMPS (before any frame is decoded: cameras timed by fps whose
 *  last frames are too far apart, naming the odd camera -- the one that disagrees with
 *  the majority, or every camera when there is none -- with its frames and fps; a
 *  timestamps file whose count differs from its frames, or that is not increasing;
 *  frames of one camera closer than sync_tolerance_s), DP_ERR_INCONSISTENT (dp_tracker_check),
 *  DP_ERR_OUT_OF_RANGE (def->time_limit_s <= 0), DP_ERR_NOT_FINITE (def->time_limit_s
 *  NaN), DP_ERR_TIMEOUT, DP_ERR_CANCELLED. On success free *out with dp_tracker_destroy. */
DP_API dp_status dp_capture(const char *rig_file, const char *objects_file,
                            const dp_tracker_def *def, dp_frame_progress_fn progress,
                            dp_should_stop_fn should_stop, void *user, dp_tracker **out);

/** Frees a tracker; NULL is accepted. */
DP_API void dp_tracker_destroy(dp_tracker *tracker);

/** The rig's verdict over the closed frames, as dp_capture gives it: DP_OK, or
 *  DP_ERR_INCONSISTENT with a message naming each camera that disagreed with the others
 *  (was dropped by the reprojection_gate_px rule) in more than half of at least 2
 *  shared sightings, or whose lone fits failed the gate in more than half of at least
 *  2 sightings, with the likely cause: an inverted world_T_camera (camera_T_world
 *  given), a position in mm or cm in a rig in m, a wrong world_T_camera (with the pose
 *  the other cameras imply), wrong intrinsics, or frames out of sync; or naming each
 *  object whose markers were mostly of implausible size (max_marker_distance_m) with
 *  the likely units. Implausible sizes are reported instead of cameras, as they make
 *  every camera disagree. Also DP_ERR_NULL_POINTER. The poses of the frames are
 *  usable either way: dropped cameras and rejected objects are already left out. */
DP_API dp_status dp_tracker_check(const dp_tracker *tracker);

/** What one camera contributed over the closed frames. Layout fixed for this major
 *  version. */
typedef struct dp_camera_report {
  int64_t images;              /* images pushed                                       */
  int64_t frames_without;      /* closed frames without an image of this camera
                                  (dropped frames, slower rate)                        */
  int64_t compared;            /* object sightings shared with other cameras           */
  int64_t disagreed;           /* ... in which it was dropped by the gate              */
  int64_t lone;                /* object sightings by this camera alone                */
  int64_t lone_rejected;       /* ... whose fit was beyond the gate (object missing)   */
  int64_t implausible_markers; /* markers not used: implausible size for the image     */
} dp_camera_report;

/** Fills *out for camera `camera`. Errors: DP_ERR_NULL_POINTER, DP_ERR_OUT_OF_RANGE. */
DP_API dp_status dp_tracker_camera_report(const dp_tracker *tracker, size_t camera,
                                          dp_camera_report *out);

/** Pushes one camera's image taken at time t (s). The image is converted and not kept.
 *  Errors: DP_ERR_NULL_POINTER, DP_ERR_OUT_OF_RANGE (camera index, image size,
 *  stride), DP_ERR_UNKNOWN_NAME (format), DP_ERR_NOT_FINITE (t),
 *  DP_ERR_INVALID_ARGUMENT (size differs from the calibration), DP_ERR_BAD_TIMESTAMPS
 *  (earlier than the open frame, not later than the last closed one, or a second image
 *  of the camera in one frame). A failing call leaves the tracker unchanged. */
DP_API dp_status dp_tracker_push_frame(dp_tracker *tracker, uint32_t camera, double t,
                                       const dp_image *image);

/** As dp_tracker_push_frame, reading an image file. Also DP_ERR_IO, DP_ERR_PARSE. */
DP_API dp_status dp_tracker_push_file(dp_tracker *tracker, uint32_t camera, double t,
                                      const char *path);

/** Closes the open frame, if any (its poses are then available). Errors:
 *  DP_ERR_NULL_POINTER. */
DP_API dp_status dp_tracker_flush(dp_tracker *tracker);

/** Counts; 0 for NULL. Frames are the closed ones. */
DP_API size_t dp_tracker_camera_count(const dp_tracker *tracker);
DP_API size_t dp_tracker_object_count(const dp_tracker *tracker);
DP_API size_t dp_tracker_frame_count(const dp_tracker *tracker);

/** Name of object i (owned by the tracker), or NULL if out of range. */
DP_API const char *dp_tracker_object_name(const dp_tracker *tracker, size_t object);

/** One object in one frame. Layout fixed for this major version. */
typedef struct dp_object_pose {
  int32_t found;            /* 0: not seen in this frame; every other field is 0      */
  int32_t cameras;          /* cameras, markers and corners used in the fit           */
  int32_t markers;
  int32_t corners;
  int32_t rejected_markers; /* dropped as outliers                                   */
  int32_t ambiguous;        /* 1: a mirrored planar pose fitted almost as well; the one
                               nearer the previous pose was taken                     */
  double pose[7];           /* world_T_object                                        */
  double rms_px;            /* reprojection RMS over all its corners                 */
  double confidence;        /* 0..1: inlier fraction / (1 + (rms/huber)^2), halved
                               when ambiguous                                        */
  double sigma_position_m;  /* 1-sigma uncertainties from the fit                    */
  double sigma_rotation_rad;
} dp_object_pose;

/** The pose of object `object` in closed frame `frame`, and the frame's time (t may be
 *  NULL). Errors: DP_ERR_NULL_POINTER, DP_ERR_OUT_OF_RANGE. */
DP_API dp_status dp_tracker_object_pose(const dp_tracker *tracker, size_t frame,
                                        size_t object, double *t, dp_object_pose *out);

/** Which cameras made object `object`'s pose in closed frame `frame` (per-frame
 *  quality): bit c of *used is camera c (a tracker has at most 64), *dropped the cameras
 *  that saw the object but disagreed with the others (reprojection_gate_px) and were
 *  left out; *rejected is 1 when the object was seen but no pose passed the gate (it is
 *  then not found; every camera that saw it is in *dropped). Any output may be NULL.
 *  Errors: DP_ERR_NULL_POINTER (tracker), DP_ERR_OUT_OF_RANGE (frame, object). */
DP_API dp_status dp_tracker_object_cameras(const dp_tracker *tracker, size_t frame,
                                           size_t object, uint64_t *used, uint64_t *dropped,
                                           int32_t *rejected);

/** Number of closed frames in which `camera` saw at least one marker of `object` (0
 *  reveals a camera that never sees it). Errors: DP_ERR_NULL_POINTER,
 *  DP_ERR_OUT_OF_RANGE. */
DP_API dp_status dp_tracker_sightings(const dp_tracker *tracker, size_t camera,
                                      size_t object, size_t *frames);

/** The demonstration fixed_T_moving over the closed frames where both objects were
 *  found, with the frames' times, optionally smoothed by a Gaussian of
 *  smoothing_sigma_s seconds (0: none; gaps are never filled). Each pose carries a
 *  confidence (dp_demo_confidences): the lower of the two objects' in that frame
 *  (dp_object_pose.confidence), so that ranking can skip or down-weight poor frames.
 *  Errors: DP_ERR_NULL_POINTER, DP_ERR_UNKNOWN_NAME (object names), DP_ERR_INVALID_ARGUMENT
 *  (moving == fixed), DP_ERR_OUT_OF_RANGE (negative sigma), DP_ERR_NOT_FINITE,
 *  DP_ERR_TOO_FEW_POSES (fewer than 2 such frames; the message gives each object's
 *  count and the frames the consistency gate rejected it in). On success free *out with
 *  dp_demo_destroy; it does not refer to the tracker. */
DP_API dp_status dp_tracker_demo(const dp_tracker *tracker, const char *moving,
                                 const char *fixed, double smoothing_sigma_s,
                                 dp_demo **out);

/* Rig calibration from views of a ChArUco board. Per camera an image folder (files in
 * name order); the f-th image of every folder is taken at the same instant (a still
 * board or synchronised cameras). Each camera's intrinsics come from OpenCV's
 * calibrateCamera on its own views (5 distortion coefficients); the rig's extrinsics
 * world_T_camera (world = camera 0's frame) are seeded from views two cameras share and
 * refined, with every board pose, by a sparse bundle adjustment (SuiteSparse CHOLMOD)
 * of all corners' reprojection errors; the intrinsics are kept. */

typedef struct dp_calibration_def {
  uint32_t struct_size;
  /** Board squares along x and y. Default 5 x 7 (OpenCV's tutorial board). */
  int32_t squares_x;
  int32_t squares_y;
  /** Square and marker side (m). Default 0.04, 0.02; 0 < marker < square. */
  double square_m;
  double marker_m;
  /** Dictionary name or file (read during the call). Default "DICT_6X6_250". */
  const char *dictionary;
  /** Views with fewer chessboard corners are not used. Default 8; at least 6. */
  int32_t min_corners;
  /** Wall-clock limit of dp_calibrate_rig (s, > 0); DP_NO_TIME_LIMIT or more, +INFINITY
   *  included, is no limit. Default DP_NO_TIME_LIMIT. (Appended in 0.1, issue 16:
   *  callers built against the smaller struct get the default.) With a limit or
   *  should_stop the calibration runs on a worker thread while the calling thread polls
   *  both every half millisecond (and calls progress, every image once and in order) and
   *  returns as soon as either says stop. The worker, told to stop, ends at its next
   *  step: after the image it is reading (decode and board detection), the camera whose
   *  cv::calibrateCamera is running, or the bundle adjustment's current solve. Without
   *  them it runs on the calling thread. */
  double time_limit_s;
  /** Polled with time_limit_s, on the calling thread; non-zero cancels. Default NULL. */
  dp_should_stop_fn should_stop;
  /** Passed to should_stop. */
  void *user;
} dp_calibration_def;

/** Fills def with the defaults above. NULL is ignored. */
DP_API void dp_calibration_def_init(dp_calibration_def *def);

/** One camera's result. Layout fixed for this major version. */
typedef struct dp_camera_calibration {
  int32_t width;              /* image size (px)                                     */
  int32_t height;
  int32_t views;              /* images whose board was used                          */
  int32_t corners;            /* chessboard corners in them                           */
  double camera_matrix[9];    /* row-major [fx 0 cx; 0 fy cy; 0 0 1]                  */
  double distortion[5];       /* k1 k2 p1 p2 k3                                       */
  double intrinsic_rms_px;    /* calibrateCamera's RMS over the camera's own views    */
  double rig_rms_px;          /* RMS after the bundle adjustment                      */
  double world_T_camera[7];   /* world = camera 0's frame                             */
} dp_camera_calibration;

/** Calibrates camera_count cameras (1..64) from their image folders (strings read
 *  during the call) and fills out[0 .. camera_count-1]. output_dir (may be NULL: no
 *  files) is created if needed and receives camera<i>.yml (OpenCV calibration files)
 *  and rig.json (calibration, world_T_camera, and the folder as "images"), the rig file
 *  of dp_capture. progress (may be NULL) gets images read / images in all folders.
 *  Errors: DP_ERR_NULL_POINTER, DP_ERR_BAD_STRUCT_SIZE, DP_ERR_OUT_OF_RANGE
 *  (camera_count, board sizes, min_corners), DP_ERR_UNKNOWN_NAME (dictionary),
 *  DP_ERR_IO (a missing folder or unwritable output), DP_ERR_PARSE (an undecodable
 *  image), DP_ERR_INVALID_ARGUMENT (a folder without images or with images of different
 *  sizes; a camera that never sees the board together with the cameras linked to
 *  camera 0), DP_ERR_TOO_FEW_POSES (a camera with fewer than 3 usable views; the
 *  message names it and the counts), DP_ERR_TIMEOUT (def->time_limit_s ran out; also
 *  DP_ERR_OUT_OF_RANGE / DP_ERR_NOT_FINITE for a limit <= 0 or NaN), DP_ERR_CANCELLED
 *  (def->should_stop); after either no file is written and out is left as it was.
 *  Thread-safe. */
DP_API dp_status dp_calibrate_rig(const char *const *image_folders, size_t camera_count,
                                  const dp_calibration_def *def, const char *output_dir,
                                  dp_frame_progress_fn progress, void *user,
                                  dp_camera_calibration *out);

/* ------------------------------------------------------------------------------ */
/* Tasks: one file names a whole job, one call runs it                            */
/* ------------------------------------------------------------------------------ */

/* A task file (JSON, format "demoplan.task", docs/file-formats.md) names everything one
 * job needs: the demonstration (a recording -- rig file, marker-object file, moving and
 * fixed object, as dp_capture takes -- or a pose CSV), the scene file, optionally the
 * robot (URDF, SRDF, chain, base pose, grasp, rest joints, joint_limits.yaml, scaling),
 * and the options of the ranking, planning and trajectory stages (the fields of
 * dp_rank_def, dp_plan_def and dp_robot_plan_def, by the same names; absent fields keep
 * the *_def_init defaults). dp_task_run runs its stages in this order:
 *   "scene"          dp_scene_load
 *   "robot"          dp_robot_load_urdf                       (only with a robot)
 *   "capture"        dp_capture + dp_tracker_demo             (a recording), or
 *   "demonstration"  dp_demo_load_csv                         (a pose CSV)
 *   "ranking"        dp_demo_rank
 *   "plan"           dp_plan_object, guided by the demonstration
 *   "trajectory"     dp_plan_robot along the planned path     (only with a robot) */

/** A loaded task file, or a task built with dp_task_create and the setters. Immutable
 *  once filled: share it across threads, but do not call a setter while a dp_task_run of
 *  the same task is running. */
typedef struct dp_task dp_task;

/** The outcome of dp_task_run: what each stage made and its report. Immutable. */
typedef struct dp_task_result dp_task_result;

/** Loads and checks a task file: its keys (an unknown key is an error naming it and its
 *  place, e.g. "planning.segmnt_time"), value types and ranges that need no other file,
 *  and that every file it names exists (relative paths are relative to the task file's
 *  folder). The files named are read by dp_task_run.
 *  Errors: DP_ERR_NULL_POINTER, DP_ERR_IO (the task file missing, unreadable, not a
 *  regular file, larger than DP_MAX_JSON_BYTES; a file it names missing, naming the
 *  field), DP_ERR_PARSE (not JSON, with line and column; not an object; "format" other
 *  than "demoplan.task"; an unknown key; a missing key; a value of the wrong type;
 *  both or neither of "recording" and "demonstration"; "trajectory" without "robot"),
 *  DP_ERR_UNSUPPORTED ("version" other than 1), DP_ERR_UNKNOWN_NAME (a ranking
 *  coordinate or fit name), DP_ERR_NOT_FINITE, DP_ERR_BAD_QUATERNION (a pose),
 *  DP_ERR_OUT_OF_RANGE (a negative count or time). Every message starts with the task
 *  file's path and names the field. On success *out owns a new task: free it with
 *  dp_task_destroy; on failure *out is NULL. Thread-safe. */
DP_API dp_status dp_task_load_json(const char *file, dp_task **out);

/** Frees a task; NULL is accepted. */
DP_API void dp_task_destroy(dp_task *task);

/** The task file's path as given to dp_task_load_json (owned by the task); NULL for
 *  NULL; "" for a task made by dp_task_create. */
DP_API const char *dp_task_file(const dp_task *task);

/* Building a task in code instead of a file: dp_task_create, then at least a scene and
 * a demonstration (a pose array through dp_demo_from_poses, or any demo handle), and
 * optionally a robot. The setters also work on a loaded task file, replacing what the
 * file named: e.g. a task file for the cell, with each new demonstration set in code.
 * Each setter replaces the previous value of its kind. The stages are those of a task
 * file ("scene", "robot", "demonstration", ...); a stage whose input was given as a
 * handle reports it and loads nothing. Setters copy what they are given, except the
 * scene and the robot, which are borrowed (below). They check only what they can
 * check without the other inputs; each def is checked by its stage's own call during
 * dp_task_run, with that call's status and message. */

/** A new, empty task: dp_task_run fails with DP_ERR_INVALID_STATE until it has a scene
 *  and a demonstration. Free it with dp_task_destroy.
 *  Errors: DP_ERR_NULL_POINTER, DP_ERR_OUT_OF_MEMORY. */
DP_API dp_status dp_task_create(dp_task **out);

/** The demonstration, replacing a task file's recording or pose CSV. The task keeps its
 *  own reference to the poses (a demo is immutable): the caller may destroy `demo` at
 *  once. Errors: DP_ERR_NULL_POINTER. */
DP_API dp_status dp_task_set_demo(dp_task *task, const dp_demo *demo);

/** The scene, replacing a task file's: a committed scene, borrowed. It must stay alive
 *  and unchanged while the task uses it, and while any result of a run reads it
 *  (dp_task_result_scene returns this handle). Errors: DP_ERR_NULL_POINTER,
 *  DP_ERR_INVALID_STATE (the scene is not committed). */
DP_API dp_status dp_task_set_scene(dp_task *task, const dp_scene *scene);

/** The robot for the trajectory stage, replacing a task file's, borrowed like the
 *  scene (it must have a chain), with everything dp_plan_robot takes in `def`:
 *  placement (world_T_base), grasp (object_T_tool), limits, scaling, steps, rate and the
 *  stage's own time_limit_s. def is copied, with its seed, max_velocity and
 *  max_acceleration arrays (dof values each, when not NULL); its should_stop and user
 *  are ignored (the run's dp_task_run_def provides them) and dp_task_run_def.seed, when
 *  it overrides, replaces random_seed. NULL def: dp_robot_plan_def_init's defaults.
 *  A NULL robot removes the robot: the run then ends with the object path.
 *  Errors: DP_ERR_NULL_POINTER (task), DP_ERR_INVALID_STATE (the robot has no chain),
 *  DP_ERR_BAD_STRUCT_SIZE. */
DP_API dp_status dp_task_set_robot(dp_task *task, const dp_robot *robot,
                                   const dp_robot_plan_def *def);

/** The ranking options (copied; its should_stop, user and time_limit_s are replaced by
 *  the run's). NULL: dp_rank_def_init's defaults. Errors: DP_ERR_NULL_POINTER (task),
 *  DP_ERR_BAD_STRUCT_SIZE. */
DP_API dp_status dp_task_set_rank_def(dp_task *task, const dp_rank_def *def);

/** The planning options (copied, the planner name too; def->rank is ignored: planning
 *  is guided by the ranking stage's options; should_stop, progress and user are the
 *  run's). NULL: dp_plan_def_init's defaults. Errors: DP_ERR_NULL_POINTER (task),
 *  DP_ERR_BAD_STRUCT_SIZE. */
DP_API dp_status dp_task_set_plan_def(dp_task *task, const dp_plan_def *def);

/** Progress of dp_task_run, on the calling thread: at the start of every stage (done =
 *  0, total = -1), during "capture" after every frame (frames done and the total, -1 if
 *  unknown), during "plan" after every planning attempt (attempts so far, total -1),
 *  and at the end of every stage (done = total = 1). stage is a static string;
 *  elapsed_s counts from the start of the run. */
typedef void (*dp_task_progress_fn)(const char *stage, int64_t done, int64_t total,
                                    double elapsed_s, void *user);

typedef struct dp_task_run_def {
  uint32_t struct_size;
  /** Wall-clock limit of the whole run (s, > 0), all stages together: each stage gets
   *  at most the time that remains (and at most its own limit from the task file:
   *  planning.time_limit, trajectory.time_limit_s); a stage that starts with no time
   *  left, or whose limit runs out, fails with DP_ERR_TIMEOUT. The task file's
   *  "time_limit_s", when given, caps it too. DP_NO_TIME_LIMIT or more, +INFINITY
   *  included, is no limit. Default DP_NO_TIME_LIMIT. */
  double time_limit_s;
  /** Polled between stages, before every image of a capture, and at least every
   *  millisecond while ranking and planning; non-zero cancels the run (the stage then
   *  running fails with DP_ERR_CANCELLED). Default NULL. */
  dp_should_stop_fn should_stop;
  /** Optional progress report. Default NULL. */
  dp_task_progress_fn progress;
  /** Passed to should_stop and progress. */
  void *user;
  /** 1: `seed` replaces the task file's planning.seed and trajectory.random_seed;
   *  0 (default): the task file's. */
  int32_t override_seed;
  uint64_t seed;
} dp_task_run_def;

/** Fills def with the defaults above. NULL is ignored. */
DP_API void dp_task_run_def_init(dp_task_run_def *def);

/** Runs the task's stages in order (see above) until one fails or all are done.
 *  Returns DP_OK when every stage is done: the path is solved and, with a robot, the
 *  trajectory too. Otherwise returns the status of the stage that failed, and
 *  dp_last_error() names that stage, e.g. "plan: timeout: ...": the errors of the
 *  stage's call (dp_scene_load, dp_robot_load_urdf, dp_capture, dp_tracker_demo,
 *  dp_demo_load_csv, dp_demo_rank, dp_plan_object, dp_plan_robot: DP_ERR_IO,
 *  DP_ERR_PARSE, DP_ERR_IN_COLLISION, ...), DP_ERR_TIMEOUT (the run's or the stage's
 *  time limit ran out: planning timed out, or no time was left), DP_ERR_CANCELLED
 *  (def->should_stop), DP_ERR_NO_SOLUTION (planning ran and found no path
 *  (DP_PLAN_INFEASIBLE), or no robot motion: no IK, a break not bridged, no
 *  collision-free timing). In all these cases *out still receives a result that holds
 *  what the stages before made, the failed stage's own output when it made one (an
 *  unsolved path or trajectory with its message), and the report of every stage; the
 *  stages after it are "not_run". Free it with dp_task_result_destroy.
 *  Errors that leave *out NULL (nothing ran): DP_ERR_NULL_POINTER (task, out),
 *  DP_ERR_BAD_STRUCT_SIZE, DP_ERR_NOT_FINITE, DP_ERR_OUT_OF_RANGE (def->time_limit_s
 *  <= 0, def->override_seed not 0 or 1), DP_ERR_INVALID_STATE (a task from
 *  dp_task_create without a scene or a demonstration), DP_ERR_OUT_OF_MEMORY.
 *  Thread-safe for concurrent runs of the same task; callbacks run on the calling
 *  thread. */
DP_API dp_status dp_task_run(const dp_task *task, const dp_task_run_def *def,
                             dp_task_result **out);

/** Frees a result and every object it holds; NULL is accepted. */
DP_API void dp_task_result_destroy(dp_task_result *result);

/** The status dp_task_run returned for this result, a dp_status value (DP_OK or the
 *  failed stage's; typed int32_t because it reports the run, not this call);
 *  DP_ERR_NULL_POINTER for NULL. */
DP_API int32_t dp_task_result_status(const dp_task_result *result);

/** The objects the stages made, borrowed: owned by the result, valid until
 *  dp_task_result_destroy (do not destroy them; copy what must outlive the result).
 *  NULL when that stage did not run or failed before making it (and for a NULL result).
 *  The demonstration is in the scene frame (a capture's fixed_T_moving, placed by the
 *  task's recording.fixed_pose); the path may be unsolved (dp_path_status) and the
 *  trajectory unsolved (dp_trajectory_plan_report) when their stage failed. */
DP_API const dp_scene *dp_task_result_scene(const dp_task_result *result);
DP_API const dp_robot *dp_task_result_robot(const dp_task_result *result);
DP_API const dp_demo *dp_task_result_demo(const dp_task_result *result);
DP_API const dp_ranking *dp_task_result_ranking(const dp_task_result *result);
DP_API const dp_path *dp_task_result_path(const dp_task_result *result);
DP_API const dp_trajectory *dp_task_result_trajectory(const dp_task_result *result);

/** Stage states (dp_task_stage.state). */
#define DP_STAGE_DONE 0    /* the stage did its job                                 */
#define DP_STAGE_FAILED 1  /* the stage ran and failed: its status says why         */
#define DP_STAGE_NOT_RUN 2 /* an earlier stage failed                               */

/** One stage's report. Strings are owned by the result. Layout fixed for this major
 *  version. */
typedef struct dp_task_stage {
  const char *name;     /* "scene", "robot", "capture", "demonstration", "ranking",
                           "plan", "trajectory"                                      */
  int32_t state;        /* DP_STAGE_*                                                */
  dp_status status;     /* DP_OK when done, else what dp_task_run returned            */
  const char *outcome;  /* "done", "solved", "timeout", "cancelled", "infeasible",
                           "no_ik", "planning_failed", "in_collision", "error",
                           "not_run"                                                 */
  const char *message;  /* what happened, in a sentence ("" if nothing to say)       */
  double seconds;       /* wall time of the stage                                    */
  size_t counter_count; /* named numbers: dp_task_result_stage_counter               */
  size_t warning_count; /* dp_task_result_stage_warning                              */
} dp_task_stage;

/** Number of stages of the run (all of the task's stages, not-run ones included); 0 for
 *  NULL. */
DP_API size_t dp_task_result_stage_count(const dp_task_result *result);

/** Fills *out with stage `stage` (0 .. count-1, in run order).
 *  Errors: DP_ERR_NULL_POINTER, DP_ERR_OUT_OF_RANGE. */
DP_API dp_status dp_task_result_stage(const dp_task_result *result, size_t stage,
                                      dp_task_stage *out);

/** Counter k of a stage: its name (owned by the result, e.g. "frames", "poses",
 *  "validity_checks") and value (counts, or seconds and metres where the name says so:
 *  "duration_s", "min_clearance_m"). Either output may be NULL.
 *  Errors: DP_ERR_NULL_POINTER (result), DP_ERR_OUT_OF_RANGE (stage or k). */
DP_API dp_status dp_task_result_stage_counter(const dp_task_result *result, size_t stage,
                                              size_t k, const char **name, double *value);

/** Warning k of a stage (owned by the result), or NULL when out of range or for NULL. */
DP_API const char *dp_task_result_stage_warning(const dp_task_result *result, size_t stage,
                                                size_t k);

/** The whole report as JSON text (format "demoplan.report", docs/file-formats.md): the
 *  task file, status, the failed stage, total seconds, and per stage everything above.
 *  Owned by the result; NULL for NULL. */
DP_API const char *dp_task_result_report_json(const dp_task_result *result);

/** Writes the run's report as one self-contained HTML page (no script, no external
 *  file: docs/report.md): the run's status and every stage's report (outcome, status,
 *  seconds, message, counters, warnings), and SVG plots of what the stages made: the
 *  ranked coordinate with its fit, derivative and key poses; the part's path in three
 *  projections with the obstacles, the demonstration and the used key poses; the
 *  clearance along the path (dp_scene_distance at up to 400 poses); the robot's joint
 *  positions and velocities against their limits. A plot whose stage did not make its
 *  object (a failed run) is replaced by a sentence saying why, so a failed run's page
 *  is written too. Takes about as long as 400 distance queries of the scene. file is
 *  replaced.
 *  Errors: DP_ERR_NULL_POINTER (result, file), DP_ERR_IO (file cannot be created or
 *  written, naming it and the reason). Thread-safe. */
DP_API dp_status dp_task_result_write_report(const dp_task_result *result, const char *file);

#ifdef __cplusplus
}
#endif

/* ------------------------------------------------------------------------------ */
/* Isolated loading (issue 15)                                                    */
/* ------------------------------------------------------------------------------ */

/* COLLADA and glTF meshes (assimp; dp_mesh_load, dp_scene_load, link meshes) and camera
 * calibration and marker dictionary files (cv::FileStorage; dp_tracker_create,
 * dp_detect_markers, dp_capture, marker layouts) are parsed by third-party code that can
 * crash, hang or allocate without bound on a hostile file, so by default they are parsed
 * in a short-lived helper process (demoplan-mesh-loader, demoplan-calibration-loader,
 * installed in <libdir>/demoplan/ beside the library) under a wall-clock limit (30 s), a
 * CPU-time limit (1 s more) and an address-space limit (4 GiB). Nothing the file does
 * reaches the calling process: a crash, a signal, a limit or a malformed reply is
 * DP_ERR_PARSE whose dp_last_error() names the file and what happened ("the loader
 * crashed with SIGSEGV", "the loader was killed after 30 s", "the loader ran out of
 * memory (limit 4 GiB)"). A missing helper is DP_ERR_UNSUPPORTED naming the places
 * looked at. Environment variables, read at each load:
 *   DEMOPLAN_ISOLATION=off (or 0, no, false): parse in the calling process instead, for
 *     trusted files or speed (a helper start costs a few ms: docs/benchmarks.md);
 *   DEMOPLAN_LOADER_TIME_LIMIT_S (> 0), DEMOPLAN_LOADER_MEMORY_LIMIT_MB (>= 64): the
 *     limits; a malformed value is DP_ERR_OUT_OF_RANGE naming the variable;
 *   DEMOPLAN_LOADER_DIR: the folder holding the helpers (a relocated install, or a
 *     program linked with the static library).
 * Builds with AddressSanitizer limit the helpers' RSS through ASan instead of their
 * address space (ASan's shadow memory). What demoplan can check itself (GLB framing,
 * glTF offsets; NUL bytes, base64 blocks and YAML anchors or aliases in
 * calibration files, which none needs) is checked in the calling process first, with a
 * precise message. */

#endif /* DEMOPLAN_H */
