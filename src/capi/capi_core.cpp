// C entry points for version, status, errors, logging and pose helpers.
#include <Eigen/Geometry>

#include "capi/barrier.hpp"
#include "core/input_limits.hpp"
#include "core/log.hpp"
#include "core/pose.hpp"

namespace dp::capi {
const char *last_error_text();
void clear_last_error();
}  // namespace dp::capi

using dp::capi::guard;
using dp::capi::require_ptr;

extern "C" {

uint32_t dp_version_number(void) { return DP_VERSION_NUMBER; }

const char *dp_version_string(void) {
#define DP_STR2(x) #x
#define DP_STR(x) DP_STR2(x)
  return DP_STR(DP_VERSION_MAJOR) "." DP_STR(DP_VERSION_MINOR) "." DP_STR(DP_VERSION_PATCH);
}

const char *dp_status_string(dp_status status) {
  switch (status) {
    case DP_OK:
      return "DP_OK: success";
    case DP_ERR_INVALID_ARGUMENT:
      return "DP_ERR_INVALID_ARGUMENT: invalid argument";
    case DP_ERR_NULL_POINTER:
      return "DP_ERR_NULL_POINTER: a required pointer is NULL";
    case DP_ERR_OUT_OF_RANGE:
      return "DP_ERR_OUT_OF_RANGE: value or size out of range";
    case DP_ERR_NOT_FINITE:
      return "DP_ERR_NOT_FINITE: NaN or infinite number";
    case DP_ERR_BAD_QUATERNION:
      return "DP_ERR_BAD_QUATERNION: not a unit quaternion or rotation";
    case DP_ERR_IO:
      return "DP_ERR_IO: file missing, unreadable or unwritable";
    case DP_ERR_PARSE:
      return "DP_ERR_PARSE: malformed input";
    case DP_ERR_BUFFER_TOO_SMALL:
      return "DP_ERR_BUFFER_TOO_SMALL: output buffer too small";
    case DP_ERR_OUT_OF_MEMORY:
      return "DP_ERR_OUT_OF_MEMORY: out of memory";
    case DP_ERR_INTERNAL:
      return "DP_ERR_INTERNAL: internal error";
    case DP_ERR_UNKNOWN_NAME:
      return "DP_ERR_UNKNOWN_NAME: unknown name";
    case DP_ERR_BAD_TIMESTAMPS:
      return "DP_ERR_BAD_TIMESTAMPS: timestamps not strictly increasing";
    case DP_ERR_TOO_FEW_POSES:
      return "DP_ERR_TOO_FEW_POSES: not enough poses";
    case DP_ERR_BAD_STRUCT_SIZE:
      return "DP_ERR_BAD_STRUCT_SIZE: struct_size not recognised";
    case DP_ERR_BAD_MESH:
      return "DP_ERR_BAD_MESH: invalid mesh";
    case DP_ERR_UNSUPPORTED:
      return "DP_ERR_UNSUPPORTED: unsupported format or feature";
    case DP_ERR_IN_COLLISION:
      return "DP_ERR_IN_COLLISION: pose in collision";
    case DP_ERR_OUT_OF_BOUNDS:
      return "DP_ERR_OUT_OF_BOUNDS: position outside the bounds";
    case DP_ERR_INVALID_STATE:
      return "DP_ERR_INVALID_STATE: operation not valid in this state";
    case DP_ERR_CANCELLED:
      return "DP_ERR_CANCELLED: cancelled by the caller";
    case DP_ERR_TIMEOUT:
      return "DP_ERR_TIMEOUT: time limit reached";
    case DP_ERR_INCONSISTENT:
      return "DP_ERR_INCONSISTENT: inputs that contradict each other";
    case DP_ERR_NO_SOLUTION:
      return "DP_ERR_NO_SOLUTION: planning found no solution";
    default:
      return "unknown status";
  }
}

const char *dp_last_error(void) { return dp::capi::last_error_text(); }
void dp_clear_error(void) { dp::capi::clear_last_error(); }

dp_status dp_set_log_callback(dp_log_fn fn, void *user, int32_t min_level) {
  return guard(__func__, [&] {
    dp::require(min_level >= DP_LOG_DEBUG && min_level <= DP_LOG_ERROR, DP_ERR_OUT_OF_RANGE,
                "min_level " + std::to_string(min_level) + " is not DP_LOG_DEBUG..DP_LOG_ERROR");
    dp::set_log_sink(fn, user, min_level);
  });
}

dp_status dp_set_input_limit(int32_t kind, uint64_t max_bytes) {
  return guard(__func__, [&] { dp::set_input_limit(kind, max_bytes); });
}

uint64_t dp_input_limit(int32_t kind) {
  if (kind < DP_INPUT_CSV || kind > DP_INPUT_IMAGE) return 0;
  return dp::input_limit(kind);
}

dp_status dp_rpy_to_quat(const double rpy[3], double quat_wxyz[4]) {
  return guard(__func__, [&] {
    require_ptr(rpy, "rpy");
    require_ptr(quat_wxyz, "quat_wxyz");
    dp::require_finite(rpy, 3, "rpy");
    dp::Isometry T = dp::Isometry::Identity();
    T.linear() = dp::rpy_to_matrix(rpy[0], rpy[1], rpy[2]);
    double p[7];
    dp::pose_to7(T, p);
    std::copy(p + 3, p + 7, quat_wxyz);
  });
}

dp_status dp_quat_to_rpy(const double quat_wxyz[4], double rpy[3]) {
  return guard(__func__, [&] {
    require_ptr(quat_wxyz, "quat_wxyz");
    require_ptr(rpy, "rpy");
    const Eigen::Vector3d v =
        dp::matrix_to_rpy(dp::quat_from_wxyz(quat_wxyz, "quat_wxyz").toRotationMatrix());
    rpy[0] = v[0];
    rpy[1] = v[1];
    rpy[2] = v[2];
  });
}

dp_status dp_pose_to_matrix(const double pose[7], double matrix[16]) {
  return guard(__func__, [&] {
    require_ptr(pose, "pose");
    require_ptr(matrix, "matrix");
    const Eigen::Matrix4d M = dp::pose_from7(pose, "pose").matrix();
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) matrix[r * 4 + c] = M(r, c);
  });
}

dp_status dp_matrix_to_pose(const double matrix[16], double pose[7]) {
  return guard(__func__, [&] {
    require_ptr(matrix, "matrix");
    require_ptr(pose, "pose");
    dp::require_finite(matrix, 16, "matrix");
    Eigen::Matrix3d R;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) R(r, c) = matrix[r * 4 + c];
    dp::require_rotation(R, "matrix");
    dp::require(matrix[12] == 0 && matrix[13] == 0 && matrix[14] == 0 && matrix[15] == 1,
                DP_ERR_INVALID_ARGUMENT, "matrix: last row must be 0 0 0 1");
    dp::Isometry T = dp::Isometry::Identity();
    T.linear() = R;
    T.translation() = Eigen::Vector3d(matrix[3], matrix[7], matrix[11]);
    dp::pose_to7(T, pose);
  });
}

dp_status dp_pose_compose(const double a[7], const double b[7], double out[7]) {
  return guard(__func__, [&] {
    require_ptr(a, "a");
    require_ptr(b, "b");
    require_ptr(out, "out");
    dp::pose_to7(dp::pose_from7(a, "a") * dp::pose_from7(b, "b"), out);
  });
}

dp_status dp_pose_inverse(const double a[7], double out[7]) {
  return guard(__func__, [&] {
    require_ptr(a, "a");
    require_ptr(out, "out");
    dp::pose_to7(dp::pose_from7(a, "a").inverse(), out);
  });
}

dp_status dp_pose_relative(const double a[7], const double b[7], double out[7]) {
  return guard(__func__, [&] {
    require_ptr(a, "a");
    require_ptr(b, "b");
    require_ptr(out, "out");
    dp::pose_to7(dp::pose_from7(a, "a").inverse() * dp::pose_from7(b, "b"), out);
  });
}

}  // extern "C"
