// Random numbers of the planning and robot stages. OMPL's RNG draws its seeds from one process-wide
// generator, so two planners in one process influence each other; this one is seeded
// explicitly and uses no std:: distribution (their output differs between standard
// libraries), so a seed gives the same sequence on every platform and in every thread.
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>

namespace dp {

// splitmix64 step: spreads any seed, including 0 and consecutive ones, over 64 bits.
inline std::uint64_t splitmix64(std::uint64_t &x) {
  std::uint64_t z = (x += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// A seed for stream `k` of base seed `seed` (per segment, per sampler, per candidate).
inline std::uint64_t mix_seed(std::uint64_t seed, std::uint64_t k) {
  std::uint64_t x = seed ^ (0xD1B54A32D192ED03ull * (k + 1));
  return splitmix64(x);
}

// xoshiro256** (Blackman and Vigna): small state, fast, good equidistribution.
class Rng {
 public:
  explicit Rng(std::uint64_t seed = 0) { reseed(seed); }

  void reseed(std::uint64_t seed) {
    std::uint64_t x = seed;
    for (auto &w : s_) w = splitmix64(x);
  }

  std::uint64_t next() {
    const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }

  // Uniform in [0, 1): the top 53 bits as a double.
  double uniform01() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform01(); }

  // Standard normal by Box-Muller; no cached second value, so the stream stays simple.
  double normal() {
    const double u1 = 1.0 - uniform01();  // (0, 1]: log is finite
    const double u2 = uniform01();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
  }

  // Uniform direction on the unit sphere (Archimedes: z uniform in [-1, 1]).
  Eigen::Vector3d unit_vector() {
    const double z = uniform(-1.0, 1.0);
    const double phi = uniform(0.0, 2.0 * M_PI);
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    return {r * std::cos(phi), r * std::sin(phi), z};
  }

  // Uniform rotation (Shoemake, Graphics Gems III).
  Eigen::Quaterniond quaternion() {
    const double u0 = uniform01(), u1 = uniform01(), u2 = uniform01();
    const double r1 = std::sqrt(1.0 - u0), r2 = std::sqrt(u0);
    const double a = 2.0 * M_PI * u1, b = 2.0 * M_PI * u2;
    return Eigen::Quaterniond(r2 * std::cos(b), r1 * std::sin(a), r1 * std::cos(a),
                              r2 * std::sin(b));
  }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t s_[4];
};

}  // namespace dp
