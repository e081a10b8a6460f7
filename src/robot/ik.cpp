// Levenberg-Marquardt IK. The damping follows Sugihara (IEEE T-RO 2011, "Solvability-
// unconcerned inverse kinematics by the Levenberg-Marquardt method"): lambda = |e|^2 +
// bias, large far from the target (gradient-like steps), vanishing near it (Gauss-Newton,
// quadratic convergence); the bias grows when a step fails to reduce the error. Steps
// are projected onto the joint limits. An attempt that stalls (a local minimum, often
// against a limit) ends early and a random restart follows.
#include "robot/ik.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>

#include "core/error.hpp"

namespace dp {
namespace {

constexpr double two_pi = 6.283185307179586;

using Vector6 = Eigen::Matrix<double, 6, 1>;
using SquareN = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor,
                              max_chain_joints, max_chain_joints>;

struct PoseError {
  Vector6 e;  // target - current: position (m), then rotation vector (rad), base frame
  double position = 0.0, orientation = 0.0;
};

PoseError pose_error(const Frame &f, const Frame &target) {
  PoseError out;
  out.e.head<3>() = target.translation - f.translation;
  const Eigen::AngleAxisd aa(Eigen::Matrix3d(target.rotation * f.rotation.transpose()));
  out.e.tail<3>() = aa.angle() * aa.axis();
  out.position = out.e.head<3>().norm();
  out.orientation = std::abs(aa.angle());
  return out;
}

// Joint ranges used for clamping and for drawing restarts.
struct Ranges {
  JointVector lower, upper;
  std::array<bool, max_chain_joints> clamp{};
  explicit Ranges(const Chain &chain) {
    const int n = chain.dof();
    lower.resize(n);
    upper.resize(n);
    for (int i = 0; i < n; ++i) {
      const JointLimits &l = chain.variables[i].limits;
      clamp[i] = l.has_position;
      lower[i] = l.has_position ? l.lower : -M_PI;
      upper[i] = l.has_position ? l.upper : M_PI;
    }
  }
  void project(JointVector &q) const {
    for (int i = 0; i < q.size(); ++i)
      if (clamp[i]) q[i] = std::min(upper[i], std::max(lower[i], q[i]));
  }
};

class Solver {
 public:
  Solver(const Chain &chain, const Isometry &target, const IkOptions &options)
      : chain_(chain), options_(options), ranges_(chain) {
    target_.rotation = target.linear();
    target_.translation = target.translation();
    // Rotation errors are weighted so that both tolerances count alike.
    weight_ = options.position_tolerance / options.orientation_tolerance;
  }

  struct Attempt {
    JointVector q;
    PoseError error;
    double cost = 0.0;
    int iterations = 0;
    bool converged = false;
  };

  Attempt run(JointVector q) const {
    ranges_.project(q);
    Jacobian J[2];
    int cur = 0;
    Attempt a;
    a.q = q;
    a.error = pose_error(forward_kinematics(chain_, q.data(), J[cur]), target_);
    a.cost = cost(a.error);
    double bias = 1e-6;
    int stalled = 0;
    for (; a.iterations < options_.max_iterations; ++a.iterations) {
      if (converged(a.error)) break;
      if ((a.iterations & 31) == 31 && options_.should_stop && options_.should_stop()) break;
      JointVector trial = a.q + step(J[cur], a.q, a.error, a.cost + bias);
      ranges_.project(trial);
      const int next = 1 - cur;
      const PoseError e = pose_error(forward_kinematics(chain_, trial.data(), J[next]), target_);
      const double c = cost(e);
      const bool better = c < a.cost;
      stalled = better && c < a.cost * (1.0 - 1e-3) ? 0 : stalled + 1;
      if (better) {
        a.q = trial;
        a.error = e;
        a.cost = c;
        cur = next;
        bias = std::max(bias * 0.5, 1e-12);
      } else {
        bias *= 10.0;
      }
      if (stalled >= 6 || bias > 1e6) {
        ++a.iterations;
        break;
      }
    }
    a.converged = converged(a.error);
    return a;
  }

  const Ranges &ranges() const { return ranges_; }

 private:
  bool converged(const PoseError &e) const {
    return e.position <= options_.position_tolerance &&
           e.orientation <= options_.orientation_tolerance;
  }
  double cost(const PoseError &e) const {
    return e.e.head<3>().squaredNorm() + weight_ * weight_ * e.e.tail<3>().squaredNorm();
  }

  // Damped least squares on the weighted system, in the smaller of the two normal forms.
  // Joints at a limit that the step would push further out are frozen (their columns
  // removed) and the step is recomputed, so the other joints make up for them instead
  // of the clamp undoing part of the step.
  JointVector step(const Jacobian &J, const JointVector &q, const PoseError &error,
                   double damping) const {
    Jacobian Jw = J;
    Jw.bottomRows<3>() *= weight_;
    Vector6 ew = error.e;
    ew.tail<3>() *= weight_;
    JointVector dq;
    for (int pass = 0; pass <= J.cols(); ++pass) {
      dq = solve(Jw, ew, damping);
      bool frozen = false;
      for (int i = 0; i < q.size(); ++i) {
        if (!ranges_.clamp[i] || Jw.col(i).isZero(0)) continue;
        const bool out =
            (q[i] <= ranges_.lower[i] && dq[i] < 0) || (q[i] >= ranges_.upper[i] && dq[i] > 0);
        if (out) {
          Jw.col(i).setZero();
          frozen = true;
        }
      }
      if (!frozen) break;
    }
    return dq;
  }

  static JointVector solve(const Jacobian &Jw, const Vector6 &ew, double damping) {
    if (Jw.cols() >= 6) {
      Eigen::Matrix<double, 6, 6> A = Jw * Jw.transpose();
      A.diagonal().array() += damping;
      return Jw.transpose() * A.llt().solve(ew);
    }
    SquareN A = Jw.transpose() * Jw;
    A.diagonal().array() += damping;
    return A.llt().solve(Jw.transpose() * ew);
  }

  const Chain &chain_;
  const IkOptions &options_;
  Ranges ranges_;
  Frame target_;
  double weight_ = 1.0;
};

// Among the 2*pi-equivalent values of each revolute joint that fit its limits, the one
// nearest to the seed (a wide-range joint like the UR's +-2 pi has two).
void nearest_to_seed(const Chain &chain, const JointVector &seed, JointVector &q) {
  for (int i = 0; i < q.size(); ++i) {
    const ChainVariable &v = chain.variables[i];
    if (v.type != JointType::revolute && v.type != JointType::continuous) continue;
    const double shift = std::round((seed[i] - q[i]) / two_pi) * two_pi;
    for (double k : {shift, shift - two_pi, shift + two_pi}) {
      const double c = q[i] + k;
      const bool fits = !v.limits.has_position || (c >= v.limits.lower && c <= v.limits.upper);
      if (fits && std::abs(c - seed[i]) < std::abs(q[i] - seed[i])) q[i] = c;
    }
  }
}

void check_options(const IkOptions &o) {
  require(std::isfinite(o.position_tolerance) && o.position_tolerance > 0, DP_ERR_OUT_OF_RANGE,
          "position_tolerance must be > 0 (m)");
  require(std::isfinite(o.orientation_tolerance) && o.orientation_tolerance > 0,
          DP_ERR_OUT_OF_RANGE, "orientation_tolerance must be > 0 (rad)");
  require(o.max_iterations >= 1 && o.max_iterations <= 100000, DP_ERR_OUT_OF_RANGE,
          "max_iterations must be 1..100000");
  require(o.max_attempts >= 1 && o.max_attempts <= 1000000, DP_ERR_OUT_OF_RANGE,
          "max_attempts must be 1..1000000");
  require(o.max_solutions >= 1 && o.max_solutions <= 10000, DP_ERR_OUT_OF_RANGE,
          "max_solutions must be 1..10000");
  require(std::isfinite(o.distinct_distance) && o.distinct_distance >= 0, DP_ERR_OUT_OF_RANGE,
          "distinct_distance must be >= 0");
}

}  // namespace

IkResult solve_ik(const Chain &chain, const Isometry &target, const double *seed, size_t n,
                  const IkOptions &options) {
  check_options(options);
  require(chain.dof() > 0, DP_ERR_INVALID_ARGUMENT,
          "the chain " + chain.base + " -> " + chain.tip + " has no moving joint");
  check_joint_vector(chain, seed, n, true, "seed");
  require(target.matrix().allFinite(), DP_ERR_NOT_FINITE, "target pose is not finite");

  const Solver solver(chain, target, options);
  const JointVector q_seed = Eigen::Map<const Eigen::VectorXd>(seed, chain.dof());
  std::mt19937_64 rng(options.random_seed);
  const auto uniform = [&rng] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };

  IkResult result;
  result.closest.q = q_seed;  // replaced by the first attempt
  result.closest.position_error = result.closest.orientation_error = INFINITY;
  double closest_cost = INFINITY;
  JointVector start = q_seed;
  for (; result.attempts < options.max_attempts; ++result.attempts) {
    if (result.attempts > 0 && options.should_stop && options.should_stop()) break;
    if (result.attempts > 0) {
      const Ranges &r = solver.ranges();
      for (int i = 0; i < chain.dof(); ++i)
        start[i] = r.lower[i] + (r.upper[i] - r.lower[i]) * uniform();
    }
    Solver::Attempt a = solver.run(start);
    result.iterations += a.iterations;
    IkSolution s;
    s.position_error = a.error.position;
    s.orientation_error = a.error.orientation;
    if (!a.converged) {
      if (a.cost < closest_cost || result.attempts == 0) {
        closest_cost = a.cost;
        s.q = a.q;
        s.distance_to_seed = (a.q - q_seed).norm();
        result.closest = s;
      }
      continue;
    }
    nearest_to_seed(chain, q_seed, a.q);
    s.q = a.q;
    s.distance_to_seed = (a.q - q_seed).norm();
    const bool known = std::any_of(
        result.solutions.begin(), result.solutions.end(),
        [&](const IkSolution &o) { return (o.q - s.q).norm() <= options.distinct_distance; });
    if (!known) result.solutions.push_back(s);
    if (static_cast<int>(result.solutions.size()) >= options.max_solutions) {
      ++result.attempts;
      break;
    }
  }
  result.success = !result.solutions.empty();
  std::stable_sort(result.solutions.begin(), result.solutions.end(),
                   [](const IkSolution &a, const IkSolution &b) {
                     return a.distance_to_seed < b.distance_to_seed;
                   });
  if (result.success) result.closest = result.solutions.front();
  return result;
}

}  // namespace dp
