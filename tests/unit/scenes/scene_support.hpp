// What the scene tests share: file names, handles that free themselves, and pose
// arithmetic on x y z qw qx qy qz arrays (the tests use the C API only).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "demoplan.h"

namespace scene_test_support {

using Pose = std::array<double, 7>;  // x y z qw qx qy qz (m)

inline std::string scene_file(const std::string &scene, const std::string &file) {
  return std::string(DEMOPLAN_SOURCE_DIR) + "/examples/scenes/" + scene + "/" + file;
}

struct SceneHandle {
  dp_scene *p = nullptr;
  ~SceneHandle() { dp_scene_destroy(p); }
};
struct DemoHandle {
  dp_demo *p = nullptr;
  ~DemoHandle() { dp_demo_destroy(p); }
};
struct MeshHandle {
  dp_mesh *p = nullptr;
  ~MeshHandle() { dp_mesh_destroy(p); }
};
struct PathHandle {
  dp_path *p = nullptr;
  ~PathHandle() { dp_path_destroy(p); }
};
struct TaskHandle {
  dp_task *p = nullptr;
  ~TaskHandle() { dp_task_destroy(p); }
};
struct ResultHandle {
  dp_task_result *p = nullptr;
  ~ResultHandle() { dp_task_result_destroy(p); }
};

inline double quat_dot(const Pose &a, const Pose &b) {
  return a[3] * b[3] + a[4] * b[4] + a[5] * b[5] + a[6] * b[6];
}
inline double turn_angle(const Pose &a, const Pose &b) {
  return 2.0 * std::acos(std::min(1.0, std::fabs(quat_dot(a, b))));
}
inline double distance(const Pose &a, const Pose &b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                   (a[2] - b[2]) * (a[2] - b[2]));
}

inline Pose interpolate(const Pose &a, const Pose &b, double s) {
  Pose out;
  for (int k = 0; k < 3; ++k) out[k] = a[k] + (b[k] - a[k]) * s;
  double d = quat_dot(a, b);
  const double sign = d < 0 ? -1.0 : 1.0;
  d = std::fabs(d);
  double wa = 1.0 - s, wb = s;
  if (d < 1.0 - 1e-12) {
    const double th = std::acos(d);
    wa = std::sin((1.0 - s) * th) / std::sin(th);
    wb = std::sin(s * th) / std::sin(th);
  }
  double n = 0;
  for (int k = 3; k < 7; ++k) {
    out[k] = wa * a[k] + wb * sign * b[k];
    n += out[k] * out[k];
  }
  for (int k = 3; k < 7; ++k) out[k] /= std::sqrt(n);
  return out;
}

}  // namespace scene_test_support
