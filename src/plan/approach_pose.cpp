#include "plan/approach_pose.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "plan/se3_motion_validator.hpp"

namespace dp::plan {
namespace {

// The largest s >= 0 with p + s d inside [lo, hi] (p inside).
double room_in_bounds(const Eigen::Vector3d &p, const Eigen::Vector3d &d, const Se3Options &o) {
  double s = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {
    if (d[k] > 1e-12) s = std::min(s, (o.position_max[k] - p[k]) / d[k]);
    if (d[k] < -1e-12) s = std::min(s, (o.position_min[k] - p[k]) / d[k]);
  }
  return std::max(0.0, s);
}

}  // namespace

std::optional<Approach> find_approach(const Se3Setup &setup, const Eigen::Isometry3d &from,
                                      const ApproachOptions &options) {
  const PoseChecker &checker = setup.checker();
  const double engaged = options.engaged_clearance;
  if (checker.has_clearance() && !(checker.clearance(from, engaged) < engaged)) return std::nullopt;
  // The part's axes first: on a tie the part's own frame wins (parts are modelled along
  // their features more often than scenes are).
  std::vector<Eigen::Vector3d> directions;
  for (const Eigen::Matrix3d &R :
       {Eigen::Matrix3d(from.linear()), Eigen::Matrix3d::Identity().eval()})
    for (int k = 0; k < 3; ++k)
      for (const double sign : {1.0, -1.0}) {
        const Eigen::Vector3d d = sign * R.col(k);
        const bool seen =
            std::any_of(directions.begin(), directions.end(),
                        [&](const Eigen::Vector3d &e) { return e.dot(d) > 1 - 1e-9; });
        if (!seen) directions.push_back(d);
      }
  std::optional<Approach> best;
  for (const Eigen::Vector3d &d : directions) {
    const double reach =
        std::min(options.max_distance, room_in_bounds(from.translation(), d, setup.options()));
    if (!(reach > options.min_distance)) continue;
    Eigen::Isometry3d to = from;
    to.translation() += reach * d;
    double t = 0;
    const bool free = check_edge(checker, from, to, true, &t);
    if (checker.interrupted()) return std::nullopt;
    const double run = free ? reach : t * reach;
    if (run < options.min_distance || (best && run <= best->free_distance)) continue;
    // Short of the contact that ended the slide (a waypoint at contact has no clearance
    // for the next segment); a slide that never touched ends at its full length.
    const double keep = free ? reach : run * (1 - options.back_off);
    Eigen::Isometry3d pose = from;
    pose.translation() += keep * d;
    // A slide along a locked axis (or out of a position range) is not the task's.
    if (const auto &c = setup.options().constraints; c && !c->violation(pose).empty()) continue;
    best = Approach{pose, d, run};
  }
  return best;
}

}  // namespace dp::plan
