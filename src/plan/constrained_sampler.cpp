#include "plan/constrained_sampler.hpp"

#include <ompl/base/spaces/SE3StateSpace.h>

#include "core/error.hpp"
#include "plan/se3_setup.hpp"

namespace dp::plan {
namespace ob = ompl::base;

ConstrainedSe3Sampler::ConstrainedSe3Sampler(const ob::StateSpace *space, std::uint64_t seed,
                                             std::shared_ptr<const ConstraintFrame> constraints)
    : SeededStateSampler(space, seed),
      constraints_(std::move(constraints)),
      rng_(mix_seed(seed, 7)) {
  require(dynamic_cast<const ob::SE3StateSpace *>(space) != nullptr && constraints_ != nullptr,
          DP_ERR_UNSUPPORTED, "constrained sampling needs an SE(3) space and constraints");
}

void ConstrainedSe3Sampler::reseed(std::uint64_t seed) {
  SeededStateSampler::reseed(seed);
  rng_.reseed(mix_seed(seed, 7));
}

void ConstrainedSe3Sampler::project(ob::State *state) const {
  write_pose(constraints_->project(pose_of(state)), state);
}

void ConstrainedSe3Sampler::sampleUniform(ob::State *state) {
  SeededStateSampler::sampleUniform(state);  // position uniform in the bounds
  Eigen::Isometry3d T = pose_of(state);
  if (constraints_->rotation_constrained()) {
    Eigen::Vector3d rpy;
    for (int i = 0; i < 3; ++i) rpy[i] = rng_.uniform(constraints_->lo(i), constraints_->hi(i));
    T.linear() = constraints_->rotation_of(rpy);
  }
  write_pose(constraints_->project(T), state);
}

void ConstrainedSe3Sampler::sampleUniformNear(ob::State *state, const ob::State *near,
                                              double distance) {
  SeededStateSampler::sampleUniformNear(state, near, distance);
  project(state);
}

void ConstrainedSe3Sampler::sampleGaussian(ob::State *state, const ob::State *mean, double stdDev) {
  SeededStateSampler::sampleGaussian(state, mean, stdDev);
  project(state);
}

}  // namespace dp::plan
