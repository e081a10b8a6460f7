#include "plan/seeded_sampler.hpp"

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/base/spaces/SO3StateSpace.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace dp::plan {
namespace ob = ompl::base;

namespace {

enum class Leaf { real_vector, so2, so3, compound, other };

Leaf kind(const ob::StateSpace *s) {
  // Order matters: SE2/SE3 are compound spaces, tested last among the known kinds.
  if (dynamic_cast<const ob::RealVectorStateSpace *>(s)) return Leaf::real_vector;
  if (dynamic_cast<const ob::SO2StateSpace *>(s)) return Leaf::so2;
  if (dynamic_cast<const ob::SO3StateSpace *>(s)) return Leaf::so3;
  if (dynamic_cast<const ob::CompoundStateSpace *>(s)) return Leaf::compound;
  return Leaf::other;
}

void set_quat(ob::State *st, const Eigen::Quaterniond &q) {
  auto *r = st->as<ob::SO3StateSpace::StateType>();
  r->w = q.w();
  r->x = q.x();
  r->y = q.y();
  r->z = q.z();
}

Eigen::Quaterniond get_quat(const ob::State *st) {
  const auto *r = st->as<ob::SO3StateSpace::StateType>();
  return Eigen::Quaterniond(r->w, r->x, r->y, r->z);
}

// Mode of one call: uniform, near (param = distance) or gaussian (param = std dev).
enum class Mode { uniform, near, gaussian };

void sample(const ob::StateSpace *space, Rng &rng, Mode mode, ob::State *out, const ob::State *ref,
            double param) {
  switch (kind(space)) {
    case Leaf::real_vector: {
      const auto *rv = space->as<ob::RealVectorStateSpace>();
      const auto &b = rv->getBounds();
      auto *v = out->as<ob::RealVectorStateSpace::StateType>()->values;
      const double *c = ref ? ref->as<ob::RealVectorStateSpace::StateType>()->values : nullptr;
      for (unsigned i = 0; i < rv->getDimension(); ++i) {
        double x = 0;
        if (mode == Mode::uniform)
          x = rng.uniform(b.low[i], b.high[i]);
        else if (mode == Mode::near)
          x = rng.uniform(std::max(b.low[i], c[i] - param), std::min(b.high[i], c[i] + param));
        else
          x = std::clamp(c[i] + param * rng.normal(), b.low[i], b.high[i]);
        v[i] = x;
      }
      return;
    }
    case Leaf::so2: {
      auto *a = out->as<ob::SO2StateSpace::StateType>();
      const double c = ref ? ref->as<ob::SO2StateSpace::StateType>()->value : 0.0;
      if (mode == Mode::uniform)
        a->value = rng.uniform(-M_PI, M_PI);
      else if (mode == Mode::near)
        a->value = c + rng.uniform(-param, param);
      else
        a->value = c + param * rng.normal();
      space->enforceBounds(out);  // wraps into [-pi, pi)
      return;
    }
    case Leaf::so3: {
      // OMPL's SO(3) distance is half the rotation angle, at most pi/2.
      if (mode == Mode::uniform || (mode == Mode::near && param >= 0.25 * M_PI) ||
          (mode == Mode::gaussian && param > 1.17)) {
        set_quat(out, rng.quaternion());
        return;
      }
      Eigen::Vector3d w;
      if (mode == Mode::near) {
        w = rng.unit_vector() * (2.0 * param * std::cbrt(rng.uniform01()));
      } else {
        const double s = 2.0 * param / std::sqrt(3.0);
        w = Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal()) * s;
      }
      const double angle = w.norm();
      Eigen::Quaterniond q = get_quat(ref);
      if (angle > 0) q = q * Eigen::Quaterniond(Eigen::AngleAxisd(angle, w / angle));
      set_quat(out, q.normalized());
      return;
    }
    case Leaf::compound: {
      const auto *cs = space->as<ob::CompoundStateSpace>();
      auto *o = out->as<ob::CompoundState>();
      const auto *r = ref ? ref->as<ob::CompoundState>() : nullptr;
      for (unsigned i = 0; i < cs->getSubspaceCount(); ++i) {
        const double w = cs->getSubspaceWeight(i);
        const double p = (mode != Mode::uniform && w > 0) ? param / w : param;
        sample(cs->getSubspace(i).get(), rng, mode, o->components[i],
               r ? r->components[i] : nullptr, p);
      }
      return;
    }
    case Leaf::other:
      break;
  }
  throw Error(DP_ERR_INTERNAL, "SeededStateSampler: unsupported subspace " + space->getName());
}

}  // namespace

bool SeededStateSampler::supports(const ob::StateSpace *space) {
  switch (kind(space)) {
    case Leaf::real_vector:
    case Leaf::so2:
    case Leaf::so3:
      return true;
    case Leaf::compound: {
      const auto *cs = space->as<ob::CompoundStateSpace>();
      for (unsigned i = 0; i < cs->getSubspaceCount(); ++i)
        if (!supports(cs->getSubspace(i).get())) return false;
      return true;
    }
    case Leaf::other:
      break;
  }
  return false;
}

SeededStateSampler::SeededStateSampler(const ob::StateSpace *space, std::uint64_t seed)
    : ob::StateSampler(space), rng_own_(seed) {
  require(supports(space), DP_ERR_UNSUPPORTED,
          "SeededStateSampler: state space '" + space->getName() +
              "' has a component that is not RealVector, SO2 or SO3");
}

void SeededStateSampler::sampleUniform(ob::State *state) {
  sample(space_, rng_own_, Mode::uniform, state, nullptr, 0.0);
}

void SeededStateSampler::sampleUniformNear(ob::State *state, const ob::State *near,
                                           double distance) {
  sample(space_, rng_own_, Mode::near, state, near, distance);
}

void SeededStateSampler::sampleGaussian(ob::State *state, const ob::State *mean, double stdDev) {
  sample(space_, rng_own_, Mode::gaussian, state, mean, stdDev);
}

}  // namespace dp::plan
