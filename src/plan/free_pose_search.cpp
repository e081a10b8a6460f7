#include "plan/free_pose_search.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/error.hpp"
#include "core/rng.hpp"

namespace dp::plan {

void validate_options(const FreePoseSearchOptions &o) {
  auto bad = [](const char *name, double v, const char *want) {
    std::ostringstream m;
    m << "free pose search: " << name << " = " << v << " must be " << want;
    return m.str();
  };
  require(std::isfinite(o.first_radius) && o.first_radius > 0, DP_ERR_OUT_OF_RANGE,
          bad("first_radius", o.first_radius, "> 0"));
  require(std::isfinite(o.growth) && o.growth > 1, DP_ERR_OUT_OF_RANGE,
          bad("growth", o.growth, "> 1"));
  require(std::isfinite(o.max_radius) && o.max_radius >= o.first_radius, DP_ERR_OUT_OF_RANGE,
          bad("max_radius", o.max_radius, ">= first_radius"));
  require(o.samples_per_shell > 0 && o.samples_per_shell <= 100000, DP_ERR_OUT_OF_RANGE,
          bad("samples_per_shell", o.samples_per_shell, "in 1..100000"));
}

FreePoseSearchResult find_free_pose_near(const Se3Setup &setup, const Eigen::Isometry3d &pose,
                                         std::uint64_t seed, const FreePoseSearchOptions &o,
                                         const StopCheck &stop) {
  validate_options(o);
  const double L = setup.options().rotation_length;
  Rng rng(seed);
  FreePoseSearchResult best;
  double inner = 0.0, outer = std::min(o.first_radius, o.max_radius);
  // Tries T = pose moved by dp and turned by `angle` about the part's `axis`.
  // With task constraints every probe is projected into them first (a locked axis
  // cannot help), and its distance is measured after the projection.
  const std::shared_ptr<const ConstraintFrame> &constraints = setup.options().constraints;
  auto consider = [&](const Eigen::Vector3d &dp, double angle, const Eigen::Vector3d &axis) {
    if (best.found && dp.norm() + L * angle >= best.distance) return;
    Eigen::Isometry3d T = pose;
    T.translation() += dp;
    T.linear() = pose.linear() * Eigen::AngleAxisd(angle, axis).toRotationMatrix();
    if (constraints) T = constraints->project(T);
    const double d = se3_distance(pose, T, L);
    if (best.found && d >= best.distance) return;
    if (!setup.is_valid(T)) return;
    best.found = true;
    best.pose = T;
    best.distance = d;
    best.translation_m = (T.translation() - pose.translation()).norm();
    best.rotation_rad =
        Eigen::Quaterniond(pose.rotation()).angularDistance(Eigen::Quaterniond(T.rotation()));
  };
  while (true) {
    ++best.shells;
    // First the 12 axis moves at the shell's radius: a part pressed against a face
    // usually comes free by moving straight out of it.
    for (int k = 0; k < 12; ++k) {
      if (stop()) {
        best.stopped = true;
        return best;
      }
      const Eigen::Vector3d e = Eigen::Vector3d::Unit(k % 3) * (k / 3 % 2 ? -1.0 : 1.0);
      if (k < 6)
        consider(e * outer, 0.0, Eigen::Vector3d::UnitX());
      else
        consider(Eigen::Vector3d::Zero(), std::min(M_PI, outer / L), e);
    }
    for (int k = 0; k < o.samples_per_shell; ++k) {
      if (stop()) {
        best.stopped = true;
        return best;
      }
      // A perturbation of size r split between translation (f r) and rotation.
      const double r = rng.uniform(inner, outer);
      const double f = rng.uniform01();
      const Eigen::Vector3d dp = rng.unit_vector() * (f * r);
      const double angle = std::min(M_PI, (1.0 - f) * r / L);
      const Eigen::Vector3d axis = rng.unit_vector();
      consider(dp, angle, axis);
    }
    if (best.found || outer >= o.max_radius) return best;
    inner = outer;
    outer = std::min(o.max_radius, outer * o.growth);
  }
}

}  // namespace dp::plan
