// IK on the UR5e: demoplan's solver (robot/ik.hpp) against KDL's ChainIkSolverPos_LMA,
// in one run, on the same random reachable poses (FK of random configurations within the
// limits) from the same random seeds, at the same tolerance. The KDL chain is built from
// the same URDF chain, and its FK is checked against ours first.
//
// Success is judged identically for both: FK of the answer within tolerance of the target
// in position (m) and in rotation angle (rad), and every joint within its limits after
// wrapping revolute joints by 2 pi (KDL's LMA ignores limits; a wrapped answer is as good).
// Time is the wall clock of each solve call, failures included.
//
// Prints one JSON object. Usage: bench_ik [poses] [URDF] (default 10000 and the shared
// ur5e.urdf, else the project's examples/robots/ur5e_like.urdf).
#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <random>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "robot/chain.hpp"
#include "robot/ik.hpp"
#include "robot/kinematics.hpp"
#include "robot/urdf_model.hpp"

namespace {

constexpr double tolerance = 1e-5;
constexpr double two_pi = 6.283185307179586;

KDL::Frame to_kdl(const Eigen::Matrix3d &R, const Eigen::Vector3d &p) {
  return KDL::Frame(KDL::Rotation(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0),
                                  R(2, 1), R(2, 2)),
                    KDL::Vector(p.x(), p.y(), p.z()));
}

// The same chain as KDL segments: segment k turns joint k, then moves to joint k+1.
KDL::Chain to_kdl(const dp::Chain &c) {
  KDL::Chain out;
  out.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::None),
                              to_kdl(c.joints[0].before_rotation, c.joints[0].before_translation)));
  for (int k = 0; k < c.joint_count; ++k) {
    const dp::ChainJoint &j = c.joints[k];
    if (j.prismatic || j.variable != k || j.multiplier != 1.0 || j.offset != 0.0)
      throw dp::Error(DP_ERR_UNSUPPORTED, "bench_ik converts plain revolute chains only");
    const bool last = k + 1 == c.joint_count;
    const KDL::Frame next =
        last ? to_kdl(c.after_rotation, c.after_translation)
             : to_kdl(c.joints[k + 1].before_rotation, c.joints[k + 1].before_translation);
    const KDL::Vector axis(j.axis.x(), j.axis.y(), j.axis.z());
    out.addSegment(KDL::Segment(KDL::Joint(KDL::Vector::Zero(), axis, KDL::Joint::RotAxis), next));
  }
  return out;
}

dp::Isometry from_kdl(const KDL::Frame &f) {
  dp::Isometry T = dp::Isometry::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) T.linear()(r, c) = f.M(r, c);
    T.translation()[r] = f.p[r];
  }
  return T;
}

// Wraps revolute joints by 2 pi into their limits; false if some joint cannot fit.
bool into_limits(const dp::Chain &c, std::vector<double> &q) {
  for (int i = 0; i < c.dof(); ++i) {
    const dp::JointLimits &l = c.variables[i].limits;
    if (!l.has_position) continue;
    if (q[i] < l.lower) q[i] += two_pi * std::ceil((l.lower - q[i]) / two_pi);
    if (q[i] > l.upper) q[i] -= two_pi * std::ceil((q[i] - l.upper) / two_pi);
    if (q[i] < l.lower - 1e-12 || q[i] > l.upper + 1e-12) return false;
  }
  return true;
}

bool reaches(const dp::Chain &c, std::vector<double> q, const dp::Isometry &target) {
  if (!into_limits(c, q)) return false;
  const dp::Isometry T = dp::forward_kinematics(c, q.data()).isometry();
  return (T.translation() - target.translation()).norm() <= tolerance &&
         Eigen::AngleAxisd(T.linear() * target.linear().transpose()).angle() <= tolerance;
}

struct Stats {
  int solved = 0;
  std::vector<double> micros;
  double iterations = 0;
};

double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(p * static_cast<double>(v.size())))];
}

double mean(const std::vector<double> &v) {
  double s = 0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

void print_stats(const char *name, const Stats &s, int n, const char *extra, bool comma) {
  std::printf(
      "  \"%s\": {\"success_rate\": %.4f, \"solved\": %d, \"median_us\": %.2f, "
      "\"mean_us\": %.2f, \"p99_us\": %.2f, \"mean_iterations\": %.1f%s}%s\n",
      name, static_cast<double>(s.solved) / n, s.solved, percentile(s.micros, 0.5), mean(s.micros),
      percentile(s.micros, 0.99), s.iterations / n, extra, comma ? "," : "");
}

std::string default_urdf() {
  const char *env = std::getenv("DEMOPLAN_SHARED_DIR");
  const std::string shared = env && *env ? env : DEMOPLAN_SHARED_DIR;
  const std::string vendor = shared + "/robots/ur5e/ur_description/urdf/ur5e.urdf";
  if (std::filesystem::exists(vendor)) return vendor;
  return std::string(DEMOPLAN_SOURCE_DIR) + "/examples/robots/ur5e_like.urdf";
}

}  // namespace

int main(int argc, char **argv) {
  const int n = argc > 1 ? std::atoi(argv[1]) : 10000;
  const std::string urdf = argc > 2 ? argv[2] : default_urdf();
  if (n < 1) {
    std::fprintf(stderr, "usage: bench_ik [poses >= 1] [URDF]\n");
    return 2;
  }
  try {
    dp::UrdfOptions kinematics_only;
    kinematics_only.require_meshes = false;
    const dp::Chain chain = dp::make_chain(dp::load_urdf(urdf, kinematics_only), "base", "tool0");
    const KDL::Chain kchain = to_kdl(chain);
    const int dof = chain.dof();

    // Targets and seeds, uniform within the limits, from one fixed generator.
    std::mt19937_64 rng(20240611);
    const auto uniform = [&rng] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
    const auto random_q = [&] {
      std::vector<double> q(dof);
      for (int i = 0; i < dof; ++i) {
        const dp::JointLimits &l = chain.variables[i].limits;
        q[i] = l.lower + (l.upper - l.lower) * uniform();
      }
      return q;
    };
    std::vector<dp::Isometry> targets(n);
    std::vector<std::vector<double>> seeds(n);
    for (int k = 0; k < n; ++k) {
      targets[k] = dp::forward_kinematics(chain, random_q().data()).isometry();
      seeds[k] = random_q();
    }

    // The two chains agree before anything is timed.
    KDL::ChainFkSolverPos_recursive kfk(kchain);
    double fk_diff = 0;
    for (int k = 0; k < 100; ++k) {
      const std::vector<double> q = random_q();
      KDL::JntArray jq(dof);
      for (int i = 0; i < dof; ++i) jq(i) = q[i];
      KDL::Frame f;
      kfk.JntToCart(jq, f);
      const dp::Isometry ours = dp::forward_kinematics(chain, q.data()).isometry();
      fk_diff = std::max(fk_diff, (from_kdl(f).translation() - ours.translation()).norm());
    }

    using clock = std::chrono::steady_clock;
    Stats ours, kdl;
    dp::IkOptions options;
    options.position_tolerance = options.orientation_tolerance = tolerance;
    double attempts = 0;
    for (int k = 0; k < n; ++k) {
      options.random_seed = static_cast<uint64_t>(k);
      const auto t0 = clock::now();
      const dp::IkResult r = dp::solve_ik(chain, targets[k], seeds[k].data(), dof, options);
      ours.micros.push_back(std::chrono::duration<double, std::micro>(clock::now() - t0).count());
      ours.iterations += r.iterations;
      attempts += r.attempts;
      if (r.success) {
        const std::vector<double> q(r.solutions[0].q.data(), r.solutions[0].q.data() + dof);
        ours.solved += reaches(chain, q, targets[k]);
      }
    }

    // Unit weights so that KDL's eps bounds the same 6-D error (m and rad alike).
    Eigen::Matrix<double, 6, 1> L;
    L.setOnes();
    KDL::ChainIkSolverPos_LMA lma(kchain, L, tolerance, 500, 1e-15);
    KDL::JntArray jseed(dof), jout(dof);
    for (int k = 0; k < n; ++k) {
      for (int i = 0; i < dof; ++i) jseed(i) = seeds[k][i];
      const KDL::Frame goal = to_kdl(targets[k].linear(), targets[k].translation());
      const auto t0 = clock::now();
      const int rc = lma.CartToJnt(jseed, goal, jout);
      kdl.micros.push_back(std::chrono::duration<double, std::micro>(clock::now() - t0).count());
      kdl.iterations += lma.lastNrOfIter;
      if (rc >= 0) {
        std::vector<double> q(dof);
        for (int i = 0; i < dof; ++i) q[i] = jout(i);
        kdl.solved += reaches(chain, q, targets[k]);
      }
    }

    const double dp_median = percentile(ours.micros, 0.5), kdl_median = percentile(kdl.micros, 0.5);
    const double dp_rate = static_cast<double>(ours.solved) / n;
    char extra[64];
    std::snprintf(extra, sizeof extra, ", \"mean_attempts\": %.2f", attempts / n);
    std::printf(
        "{\n  \"benchmark\": \"ik\",\n  \"urdf\": \"%s\",\n  \"chain\": \"base -> tool0\",\n",
        urdf.c_str());
    std::printf(
        "  \"poses\": %d,\n  \"tolerance\": {\"position_m\": %g, \"orientation_rad\": %g},\n", n,
        tolerance, tolerance);
    std::printf("  \"kdl_fk_max_difference_m\": %.3g,\n", fk_diff);
    print_stats("demoplan", ours, n, extra, true);
    print_stats("kdl_lma", kdl, n, "", true);
    std::printf("  \"median_ratio_kdl_over_demoplan\": %.2f,\n", kdl_median / dp_median);
    std::printf(
        "  \"targets\": {\"success_rate_min\": 0.995, \"median_us_max\": 50, \"met\": %s}\n}\n",
        dp_rate >= 0.995 && dp_median <= 50 ? "true" : "false");
  } catch (const dp::Error &e) {
    std::fprintf(stderr, "bench_ik: %s\n", e.what());
    return 1;
  }
  return 0;
}
