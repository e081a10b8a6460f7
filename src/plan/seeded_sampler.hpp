// A StateSampler driven by our own seeded Rng instead of OMPL's process-wide seed
// generator, so a planner (or a whole setup) is reproducible from its seed alone and
// independent of other planners in the process. Covers the spaces built from
// RealVector, SO(2) and SO(3) components (R^n, SE(2), SE(3), their compounds).
#pragma once

#include <ompl/base/StateSampler.h>
#include <ompl/base/StateSpace.h>

#include <cstdint>

#include "core/rng.hpp"

namespace dp::plan {

class SeededStateSampler : public ompl::base::StateSampler {
 public:
  // Throws dp::Error(DP_ERR_UNSUPPORTED) if supports(space) is false.
  SeededStateSampler(const ompl::base::StateSpace *space, std::uint64_t seed);

  void sampleUniform(ompl::base::State *state) override;
  // Uniform within `distance` of near (per component: distance / component weight).
  void sampleUniformNear(ompl::base::State *state, const ompl::base::State *near,
                         double distance) override;
  void sampleGaussian(ompl::base::State *state, const ompl::base::State *mean,
                      double stdDev) override;

  virtual void reseed(std::uint64_t seed) { rng_own_.reseed(seed); }

  // True if every leaf of the space is a RealVector, SO(2) or SO(3) space.
  static bool supports(const ompl::base::StateSpace *space);

 private:
  Rng rng_own_;  // the base class's rng_ (global-seeded) is never used
};

}  // namespace dp::plan
