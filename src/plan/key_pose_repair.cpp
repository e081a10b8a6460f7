#include "plan/key_pose_repair.hpp"

#include <algorithm>
#include <cmath>

namespace dp::plan {

Eigen::Isometry3d project_into_task(const Se3Setup &setup, const Eigen::Isometry3d &pose) {
  const Se3Options &o = setup.options();
  Eigen::Isometry3d T = o.constraints ? o.constraints->project(pose) : pose;
  const Eigen::Vector3d inset = 1e-6 * (o.position_max - o.position_min);
  for (int i = 0; i < 3; ++i)
    T.translation()[i] =
        std::clamp(T.translation()[i], o.position_min[i] + inset[i], o.position_max[i] - inset[i]);
  return T;
}

namespace {

Eigen::Isometry3d nominal(const Se3Setup &setup, const Eigen::Isometry3d &T) {
  const auto &c = setup.options().constraints;
  if (!c || !c->rotation_constrained()) return T;
  Eigen::Vector3d rpy = c->relative_rpy(T);
  for (int i = 0; i < 3; ++i)
    if (c->hi(i) - c->lo(i) <= kNarrowRange && c->lo(i) <= 0 && c->hi(i) >= 0) rpy[i] = 0;
  Eigen::Isometry3d out = T;
  out.linear() = c->rotation_of(rpy);
  return out;
}

}  // namespace

KeyPoseRepair repair_key_pose(const Se3Setup &setup, const Eigen::Isometry3d &pose,
                              const std::vector<Eigen::Isometry3d> &demo, std::size_t index,
                              std::uint64_t seed, const FreePoseSearchOptions &options,
                              const StopCheck &stop,
                              const std::vector<Eigen::Isometry3d> &anchors) {
  const double L = setup.options().rotation_length;
  // T as the repair's answer if it is free; found = false otherwise.
  auto attempt = [&](const Eigen::Isometry3d &T, const std::string &method) {
    KeyPoseRepair r;
    if (!setup.is_valid(T)) return r;
    r.found = true;
    r.pose = T;
    r.method = method;
    r.distance = se3_distance(pose, T, L);
    r.translation_m = (T.translation() - pose.translation()).norm();
    r.rotation_rad =
        Eigen::Quaterniond(pose.rotation()).angularDistance(Eigen::Quaterniond(T.rotation()));
    r.changed = r.distance > 0;
    return r;
  };
  KeyPoseRepair r = attempt(pose, "as demonstrated");
  if (r.found) return r;
  const Eigen::Isometry3d P = project_into_task(setup, pose);
  if ((r = attempt(P, "projection into the bounds and constraints")).found) return r;
  const Eigen::Isometry3d N = nominal(setup, P);
  if (se3_distance(N, P, L) > 0 && (r = attempt(N, "nominal orientation on narrow axes")).found)
    return r;

  if (index < demo.size()) {
    for (int k = 1; k <= kNeighbourFrames; ++k) {
      if (stop()) {
        r.stopped = true;
        return r;
      }
      // The closer of the free neighbours k frames away (projected, then nominal).
      KeyPoseRepair best;
      for (const int sign : {-1, 1}) {
        const std::ptrdiff_t j = static_cast<std::ptrdiff_t>(index) + sign * k;
        if (j < 0 || j >= static_cast<std::ptrdiff_t>(demo.size())) continue;
        const std::string method =
            "demonstration neighbour " + std::string(sign < 0 ? "-" : "+") + std::to_string(k);
        const Eigen::Isometry3d Q = project_into_task(setup, demo[static_cast<std::size_t>(j)]);
        KeyPoseRepair t = attempt(Q, method);
        if (!t.found) t = attempt(nominal(setup, Q), method);
        if (t.found && (!best.found || t.distance < best.distance)) best = t;
      }
      if (best.found) return best;
    }
    // Along the local direction of motion: tracking lag and a hand pressing ahead put
    // the part a little ahead of (or behind) where it can be.
    const std::size_t a = index > 0 ? index - 1 : index;
    const std::size_t b = index + 1 < demo.size() ? index + 1 : index;
    const Eigen::Vector3d v = demo[b].translation() - demo[a].translation();
    if (v.norm() > 1e-9) {
      const Eigen::Vector3d dir = v.normalized();
      for (double step = options.first_radius / 4; step <= options.max_radius; step *= 2) {
        for (const double s : {-step, step}) {
          Eigen::Isometry3d Q = P;
          Q.translation() += s * dir;
          if ((r = attempt(project_into_task(setup, Q), "moved along the direction of motion"))
                  .found)
            return r;
        }
      }
    }
  }

  for (const Eigen::Isometry3d &anchor : anchors) {
    Eigen::Isometry3d Q = P;
    Q.linear() = anchor.linear();
    if ((r = attempt(project_into_task(setup, Q), "rotation of the neighbouring waypoint")).found)
      return r;
  }

  const FreePoseSearchResult found = find_free_pose_near(setup, P, seed, options, stop);
  if (found.found) r = attempt(found.pose, "neighbourhood search");
  r.stopped = found.stopped;
  return r;
}

}  // namespace dp::plan
