#include "robot/path_ik.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "core/stop.hpp"

namespace dp {

std::vector<Isometry> densify_poses(const std::vector<Isometry> &poses, double max_translation,
                                    double max_rotation, CallLimits *limits) {
  require(std::isfinite(max_translation) && max_translation > 0 && std::isfinite(max_rotation) &&
              max_rotation > 0,
          DP_ERR_OUT_OF_RANGE, "max_translation and max_rotation must be finite and > 0");
  std::vector<Isometry> out;
  for (size_t i = 0; i < poses.size(); ++i) {
    if (i > 0) {
      const Isometry &a = poses[i - 1], &b = poses[i];
      const Eigen::Quaterniond qa(a.linear()), qb(b.linear());
      const double dp = (b.translation() - a.translation()).norm();
      const double dr = qa.angularDistance(qb);
      const double steps = std::ceil(std::max(dp / max_translation, dr / max_rotation));
      require(steps < 1e7, DP_ERR_OUT_OF_RANGE, "densifying would make more than 10^7 poses");
      for (int k = 1; k < static_cast<int>(steps); ++k) {
        const double t = k / steps;
        Isometry T = Isometry::Identity();
        T.linear() = qa.slerp(t, qb).toRotationMatrix();
        T.translation() = (1 - t) * a.translation() + t * b.translation();
        out.push_back(T);
        stop_every(limits, out.size(), "densifying the object path");
      }
    }
    out.push_back(poses[i]);
    stop_every(limits, out.size(), "densifying the object path");
  }
  return out;
}

PathIkResult ik_along_path(const Chain &chain, const std::vector<Isometry> &world_T_object,
                           const Isometry &object_T_tool, const Isometry &world_T_base,
                           const double *seed, size_t n, const PathIkOptions &options) {
  require(!world_T_object.empty(), DP_ERR_INVALID_ARGUMENT, "the object path has no pose");
  require(std::isfinite(options.max_joint_step) && options.max_joint_step > 0, DP_ERR_OUT_OF_RANGE,
          "max_joint_step must be finite and > 0");
  check_joint_vector(chain, seed, n, true, "seed");
  const int dof = chain.dof();
  const Isometry base_T_world = world_T_base.inverse();
  PathIkResult out;
  out.dof = dof;
  out.joints.reserve(world_T_object.size() * dof);
  std::vector<double> previous(seed, seed + n);
  for (size_t i = 0; i < world_T_object.size(); ++i) {
    const Isometry target = base_T_world * world_T_object[i] * object_T_tool;
    IkOptions o = options.ik;
    o.random_seed = options.ik.random_seed + i;  // independent restarts per sample
    const IkResult r = solve_ik(chain, target, previous.data(), previous.size(), o);
    const JointVector &q = r.success ? r.solutions[0].q : r.closest.q;
    double step = 0;
    for (int k = 0; k < dof; ++k) step = std::max(step, std::abs(q[k] - previous[k]));
    if (!r.success || (i > 0 && step > options.max_joint_step)) out.breaks.push_back(i);
    out.solved.push_back(r.success ? 1 : 0);
    out.joints.insert(out.joints.end(), q.data(), q.data() + dof);
    // Warm start from the last solution; after a failure keep the last good one.
    if (r.success) previous.assign(q.data(), q.data() + dof);
  }
  return out;
}

}  // namespace dp
