#include "plan/se3_setup.hpp"

#include <ompl/base/StateValidityChecker.h>

#include <cmath>
#include <sstream>

#include "core/error.hpp"
#include "core/rng.hpp"
#include "plan/constrained_sampler.hpp"
#include "plan/ompl_log.hpp"
#include "plan/se3_motion_validator.hpp"
#include "plan/seeded_sampler.hpp"

namespace dp::plan {
namespace ob = ompl::base;

namespace {

void require_positive(double v, const char *name, const char *hint) {
  require(std::isfinite(v), DP_ERR_NOT_FINITE, std::string(name) + " must be finite");
  std::ostringstream m;
  m << name << " = " << v << " must be > 0 (" << hint << ")";
  require(v > 0, DP_ERR_OUT_OF_RANGE, m.str());
}

class Checker : public ob::StateValidityChecker {
 public:
  Checker(ob::SpaceInformation *si, std::shared_ptr<const PoseChecker> c)
      : ob::StateValidityChecker(si), c_(std::move(c)) {}
  bool isValid(const ob::State *state) const override {
    const Eigen::Isometry3d T = pose_of(state);
    return c_->state_allowed(T) && c_->valid(T);
  }

 private:
  std::shared_ptr<const PoseChecker> c_;
};

}  // namespace

void validate_options(const Se3Options &o) {
  for (int i = 0; i < 3; ++i) {
    require(std::isfinite(o.position_min[i]) && std::isfinite(o.position_max[i]), DP_ERR_NOT_FINITE,
            "position bounds must be finite (axis " + std::to_string(i) + ")");
    std::ostringstream m;
    m << "position bounds: min[" << i << "] = " << o.position_min[i] << " must be < max[" << i
      << "] = " << o.position_max[i];
    require(o.position_min[i] < o.position_max[i], DP_ERR_OUT_OF_RANGE, m.str());
  }
  require_positive(o.rotation_length, "rotation_length",
                   "metres that one radian of rotation counts for; use the part's radius");
  require_positive(o.resolution, "resolution",
                   "largest motion of any point of the part between checked poses, e.g. 1e-4 m");
  require(std::isfinite(o.part_radius) && o.part_radius >= 0, DP_ERR_OUT_OF_RANGE,
          "part_radius must be >= 0 (0: rotation_length)");
  require(o.part_min.allFinite() && o.part_max.allFinite() &&
              (o.part_min.array() <= o.part_max.array()).all(),
          DP_ERR_OUT_OF_RANGE, "part box: part_min must be finite and <= part_max on every axis");
  require(std::isfinite(o.max_step_m) && std::isfinite(o.max_step_rad), DP_ERR_NOT_FINITE,
          "max_step_m and max_step_rad must be finite");
  require(o.max_step_m >= 0, DP_ERR_OUT_OF_RANGE,
          "max_step_m must be >= 0 (0: no extra cap on the translation per checked step)");
  require(o.max_step_rad >= 0, DP_ERR_OUT_OF_RANGE,
          "max_step_rad must be >= 0 (0: no extra cap on the rotation per checked step)");
}

double certified_radius(const Se3Options &o) {
  return o.part_radius > 0 ? o.part_radius : o.rotation_length;
}

double radius_about(const Se3Options &o, const Eigen::Vector3d &axis) {
  const double whole = certified_radius(o);
  if (!(o.part_max.array() > o.part_min.array()).any()) return whole;
  // The distance from a line is convex, so over a box it peaks at a corner.
  double r2 = 0;
  for (int c = 0; c < 8; ++c) {
    const Eigen::Vector3d corner(c & 1 ? o.part_max.x() : o.part_min.x(),
                                 c & 2 ? o.part_max.y() : o.part_min.y(),
                                 c & 4 ? o.part_max.z() : o.part_min.z());
    r2 = std::max(r2, axis.cross(corner).squaredNorm());
  }
  return std::min(whole, std::sqrt(r2));
}

PoseChecker::PoseChecker(const Se3Options &options, PoseValidity validity, PoseClearance clearance)
    : options_(options), validity_(std::move(validity)), clearance_(std::move(clearance)) {}

double PoseChecker::clearance(const Eigen::Isometry3d &pose, double cap) const {
  calls_.fetch_add(1, std::memory_order_relaxed);
  return clearance_(pose, cap);
}

bool PoseChecker::near_points(const Eigen::Isometry3d &pose, double reach,
                              std::vector<NearPoints> &out) const {
  calls_.fetch_add(1, std::memory_order_relaxed);
  return near_points_(pose, reach, out);
}

bool PoseChecker::in_bounds(const Eigen::Vector3d &p) const {
  return (p.array() >= options_.position_min.array()).all() &&
         (p.array() <= options_.position_max.array()).all();
}

bool PoseChecker::valid(const Eigen::Isometry3d &pose) const {
  return in_bounds(pose.translation()) && valid_inside(pose);
}

bool PoseChecker::valid_inside(const Eigen::Isometry3d &pose) const {
  calls_.fetch_add(1, std::memory_order_relaxed);
  return validity_(pose);
}

void PoseChecker::set_interrupt(std::function<bool()> hook) {
  interrupt_ = std::move(hook);
  clear_interrupted();
}

bool PoseChecker::poll_interrupt() const {
  if (!interrupt_ || !interrupt_()) return false;
  interrupted_.store(true, std::memory_order_relaxed);
  return true;
}

Eigen::Isometry3d pose_of(const ob::State *state) {
  const auto *s = state->as<ob::SE3StateSpace::StateType>();
  const auto &r = s->rotation();
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::Quaterniond(r.w, r.x, r.y, r.z).normalized().toRotationMatrix();
  T.translation() = Eigen::Vector3d(s->getX(), s->getY(), s->getZ());
  return T;
}

void write_pose(const Eigen::Isometry3d &pose, ob::State *state) {
  auto *s = state->as<ob::SE3StateSpace::StateType>();
  const Eigen::Vector3d &p = pose.translation();
  s->setXYZ(p.x(), p.y(), p.z());
  Eigen::Quaterniond q(pose.rotation());
  q.normalize();
  if (q.w() < 0) q.coeffs() = -q.coeffs();  // one representative per rotation
  auto &r = s->rotation();
  r.w = q.w();
  r.x = q.x();
  r.y = q.y();
  r.z = q.z();
}

double se3_distance(const Eigen::Isometry3d &a, const Eigen::Isometry3d &b,
                    double rotation_length) {
  const double dt = (b.translation() - a.translation()).norm();
  const double dr =
      Eigen::Quaterniond(a.rotation()).angularDistance(Eigen::Quaterniond(b.rotation()));
  return dt + rotation_length * dr;
}

Se3Setup::Se3Setup(const Se3Options &options, PoseValidity validity, PoseClearance clearance) {
  route_ompl_log_once();
  validate_options(options);
  require(static_cast<bool>(validity), DP_ERR_NULL_POINTER,
          "Se3Setup: the validity function is empty");
  checker_ = std::make_shared<PoseChecker>(options, std::move(validity), std::move(clearance));
  seeds_ = std::make_shared<SamplerSeeds>();

  space_ = std::make_shared<ob::SE3StateSpace>();
  ob::RealVectorBounds bounds(3);
  for (int i = 0; i < 3; ++i) {
    bounds.setLow(i, options.position_min[i]);
    bounds.setHigh(i, options.position_max[i]);
  }
  space_->setBounds(bounds);
  // Subspace 0 is R^3, 1 is SO(3) whose distance is half the angle: 2 L makes L per rad.
  space_->setSubspaceWeight(0, 1.0);
  space_->setSubspaceWeight(1, 2.0 * options.rotation_length);
  std::shared_ptr<SamplerSeeds> seeds = seeds_;
  std::shared_ptr<const ConstraintFrame> constraints = options.constraints;
  space_->setStateSamplerAllocator(
      [seeds, constraints](const ob::StateSpace *s) -> ob::StateSamplerPtr {
        const std::uint64_t k = seeds->next.fetch_add(1);
        const std::uint64_t seed = mix_seed(seeds->base.load(), k);
        if (constraints) return std::make_shared<ConstrainedSe3Sampler>(s, seed, constraints);
        return std::make_shared<SeededStateSampler>(s, seed);
      });
  if (constraints)
    checker_->set_state_filter(
        [constraints](const Eigen::Isometry3d &T) { return constraints->allows(T); });

  si_ = std::make_shared<ob::SpaceInformation>(space_);
  si_->setStateValidityChecker(std::make_shared<Checker>(si_.get(), checker_));
  si_->setMotionValidator(std::make_shared<Se3MotionValidator>(si_.get(), checker_));
  si_->setup();
}

std::shared_ptr<ompl::geometric::SimpleSetup> Se3Setup::simple_setup() const {
  return std::make_shared<ompl::geometric::SimpleSetup>(si_);
}

bool Se3Setup::in_bounds(const Eigen::Isometry3d &pose) const {
  return checker_->in_bounds(pose.translation());
}

bool Se3Setup::is_valid(const Eigen::Isometry3d &pose) const {
  return checker_->state_allowed(pose) && checker_->valid(pose);
}

bool Se3Setup::check_motion(const Eigen::Isometry3d &a, const Eigen::Isometry3d &b) const {
  return check_edge(*checker_, a, b, false);
}

bool Se3Setup::check_motion_clear(const Eigen::Isometry3d &a, const Eigen::Isometry3d &b,
                                  double margin) const {
  if (!(margin > 0) || !checker_->has_clearance()) return check_edge(*checker_, a, b, false);
  return check_edge_clear(*checker_, a, b, margin);
}

double Se3Setup::distance(const Eigen::Isometry3d &a, const Eigen::Isometry3d &b) const {
  return se3_distance(a, b, options().rotation_length);
}

void Se3Setup::seed_samplers(std::uint64_t seed) {
  seeds_->base.store(seed);
  seeds_->next.store(0);
}

InterruptScope::InterruptScope(PoseChecker &checker, std::function<bool()> hook)
    : checker_(checker), previous_(checker.interrupt_hook()) {
  checker_.set_interrupt(std::move(hook));
}

InterruptScope::~InterruptScope() { checker_.set_interrupt(std::move(previous_)); }

}  // namespace dp::plan
