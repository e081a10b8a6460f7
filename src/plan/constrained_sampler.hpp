// SE(3) sampling inside the task constraints (geometry/task_constraints.hpp): locked
// translation axes keep the start's value, and the rotation is drawn uniformly in the
// allowed roll, pitch and yaw ranges about the constraints' frame. Near and Gaussian
// samples are drawn as by SeededStateSampler and then projected into the constraints.
// Seeded like SeededStateSampler, so planning stays reproducible from the seed.
#pragma once

#include <memory>

#include "geometry/task_constraints.hpp"
#include "plan/seeded_sampler.hpp"

namespace dp::plan {

class ConstrainedSe3Sampler : public SeededStateSampler {
 public:
  // space must be an ompl::base::SE3StateSpace (throws dp::Error UNSUPPORTED otherwise).
  ConstrainedSe3Sampler(const ompl::base::StateSpace *space, std::uint64_t seed,
                        std::shared_ptr<const ConstraintFrame> constraints);

  void sampleUniform(ompl::base::State *state) override;
  void sampleUniformNear(ompl::base::State *state, const ompl::base::State *near,
                         double distance) override;
  void sampleGaussian(ompl::base::State *state, const ompl::base::State *mean,
                      double stdDev) override;
  void reseed(std::uint64_t seed) override;

 private:
  void project(ompl::base::State *state) const;
  std::shared_ptr<const ConstraintFrame> constraints_;
  Rng rng_;
};

}  // namespace dp::plan
