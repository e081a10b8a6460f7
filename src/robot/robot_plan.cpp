#include "robot/robot_plan.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>

#include "core/error.hpp"
#include "core/log.hpp"
#include "plan/rng.hpp"
#include "plan/stop.hpp"
#include "robot/joint_planner.hpp"
#include "robot/kinematics.hpp"
#include "robot/path_ik.hpp"

namespace dp {
namespace {

using Config = std::vector<double>;

struct Interrupted {
  RobotPlanOutcome outcome;
};

void check_options(const Chain &chain, const RobotPlanOptions &o) {
  const auto positive = [](double v, const char *name) {
    require(std::isfinite(v) && v > 0, DP_ERR_OUT_OF_RANGE, std::string(name) + " must be finite and > 0");
  };
  positive(o.max_translation_step, "max_translation_step");
  positive(o.max_rotation_step, "max_rotation_step");
  positive(o.max_joint_step, "max_joint_step");
  positive(o.check_resolution, "check_resolution");
  positive(o.time_limit, "time_limit");
  require(o.world_T_base.matrix().allFinite() && o.object_T_tool.matrix().allFinite(), DP_ERR_NOT_FINITE,
          "world_T_base or object_T_tool is not finite");
  if (!o.seed.empty()) check_joint_vector(chain, o.seed.data(), o.seed.size(), true, "seed");
}

// Everything a validity check needs, and the reason of the last failure for messages.
class Checker {
 public:
  Checker(const Chain &chain, const RobotCollision &collision, const Scene &scene,
          const RobotPlanOptions &o)
      : chain_(chain), collision_(collision), scene_(scene), options_(o),
        obstacles_(scene.obstacles()), tool_T_object_(o.object_T_tool.inverse()),
        base_link_(collision.model().find_link(chain.base)) {
    require(base_link_ >= 0, DP_ERR_INTERNAL, "the chain's base is not a link of the collision model");
  }

  bool valid(const double *q) {
    ++checks_;
    const std::vector<double> values = collision_.poses().joint_values(chain_, q);
    collision_.poses().in_world(values, base_link_, options_.world_T_base, links_);
    const RobotContact c = collision_.check(links_, &obstacles_, options_.self_collision);
    if (c.link >= 0) {
      reason_ = collision_.describe(c, &obstacles_);
      return false;
    }
    if (options_.held_object) {
      const Isometry world_T_object =
          options_.world_T_base * forward_kinematics(chain_, q).isometry() * tool_T_object_;
      const int hit = scene_.world().first_collision(world_T_object);
      if (hit >= 0) {
        reason_ = "the held object with obstacle '" + scene_.obstacles()[hit].name + "'";
        return false;
      }
    }
    return true;
  }
  const std::string &reason() const { return reason_; }
  size_t checks() const { return checks_; }

 private:
  const Chain &chain_;
  const RobotCollision &collision_;
  const Scene &scene_;
  const RobotPlanOptions &options_;
  ObstacleSet obstacles_;
  Isometry tool_T_object_;
  int base_link_;
  std::vector<Isometry> links_;
  std::string reason_;
  size_t checks_ = 0;
};

double largest_step(const Config &a, const Config &b) {
  double s = 0;
  for (size_t i = 0; i < a.size(); ++i) s = std::max(s, std::abs(a[i] - b[i]));
  return s;
}

// Position, velocity and acceleration limits of every sample, with a relative margin.
std::string limit_violation(const Chain &chain, const Trajectory &t, const TimingOptions &o) {
  const int n = t.dof;
  for (size_t k = 0; k < t.count(); ++k)
    for (int i = 0; i < n; ++i) {
      const JointLimits &l = chain.variables[i].limits;
      const double q = t.positions[k * n + i], v = t.velocities[k * n + i], a = t.accelerations[k * n + i];
      if ((l.has_position && (q < l.lower - 1e-9 || q > l.upper + 1e-9)) ||
          std::abs(v) > o.max_velocity[i] * (1 + 1e-6) + 1e-12 ||
          std::abs(a) > o.max_acceleration[i] * (1 + 1e-6) + 1e-12)
        return "sample " + std::to_string(k) + " exceeds a limit of joint '" + chain.variables[i].name + "'";
    }
  return "";
}

}  // namespace

const char *robot_plan_outcome_name(RobotPlanOutcome outcome) {
  switch (outcome) {
    case RobotPlanOutcome::solved: return "solved";
    case RobotPlanOutcome::no_ik: return "no_ik";
    case RobotPlanOutcome::planning_failed: return "planning_failed";
    case RobotPlanOutcome::timeout: return "timeout";
    case RobotPlanOutcome::cancelled: return "cancelled";
    case RobotPlanOutcome::in_collision: return "in_collision";
  }
  return "unknown";
}

RobotPlanResult plan_robot_along_path(const Chain &chain, const RobotCollision &collision,
                                      const Scene &scene, const std::vector<Isometry> &world_T_object,
                                      const RobotPlanOptions &options) {
  using plan::Clock;
  const Clock::time_point started = Clock::now();
  require(!world_T_object.empty(), DP_ERR_INVALID_ARGUMENT, "the object path has no pose");
  require(chain.dof() > 0, DP_ERR_INVALID_ARGUMENT, "the chain has no moving joint");
  check_options(chain, options);
  const int dof = chain.dof();
  const auto deadline = started + std::chrono::duration_cast<Clock::duration>(
                                      std::chrono::duration<double>(options.time_limit));
  const plan::StopCheck stop(deadline, options.should_stop);
  const auto stop_fn = [&stop] { return stop(); };
  const auto interrupted = [&stop] {
    throw Interrupted{stop.cancelled() ? RobotPlanOutcome::cancelled : RobotPlanOutcome::timeout};
  };

  RobotPlanResult result;
  const std::vector<Isometry> samples =
      densify_poses(world_T_object, options.max_translation_step, options.max_rotation_step);
  result.samples = samples.size();
  const Isometry base_T_world = options.world_T_base.inverse();
  const auto target = [&](size_t i) { return base_T_world * samples[i] * options.object_T_tool; };

  Checker checker(chain, collision, scene, options);
  const ConfigValid valid = [&checker](const double *q) { return checker.valid(q); };

  // The collision-free IK solution of sample i nearest to `from`, among several.
  const auto solve_free = [&](size_t i, const Config &from) -> std::optional<Config> {
    IkOptions o = options.ik;
    o.random_seed = plan::mix_seed(options.random_seed, i);
    o.max_solutions = 8;
    o.should_stop = stop_fn;
    const IkResult r = solve_ik(chain, target(i), from.data(), from.size(), o);
    if (stop()) interrupted();
    for (const IkSolution &s : r.solutions) {
      if (stop()) interrupted();
      Config q(s.q.data(), s.q.data() + dof);
      if (valid(q.data())) return q;
    }
    return std::nullopt;
  };

  Config seed = options.seed;
  if (seed.empty())
    for (const ChainVariable &v : chain.variables)
      seed.push_back(v.limits.has_position ? (v.limits.lower + v.limits.upper) / 2 : 0.0);

  std::vector<Config> path;
  try {
    // The first sample: where the motion starts.
    std::optional<Config> first = solve_free(0, seed);
    if (!first) {
      result.outcome = RobotPlanOutcome::no_ik;
      result.message = "the first pose of the path has no collision-free IK solution" +
                       (checker.reason().empty() ? std::string()
                                                 : " (last collision: " + checker.reason() + ")");
      result.ik_failures = 1;
      result.seconds = std::chrono::duration<double>(Clock::now() - started).count();
      return result;
    }
    path.push_back(*first);
    ++result.followed;
    size_t i = 1;
    while (i < samples.size()) {
      if (stop()) interrupted();
      const Config &prev = path.back();
      // Follow: the warm start alone.
      IkOptions o = options.ik;
      o.max_attempts = 1;
      o.max_solutions = 1;
      const IkResult r = solve_ik(chain, target(i), prev.data(), prev.size(), o);
      if (r.success) {
        Config q(r.solutions[0].q.data(), r.solutions[0].q.data() + dof);
        if (largest_step(prev, q) <= options.max_joint_step && valid(q.data()) &&
            segment_valid(prev, q, options.check_resolution, valid)) {
          path.push_back(std::move(q));
          ++result.followed;
          ++i;
          continue;
        }
      }
      // A break: the next sample with a collision-free solution, and a joint path to it.
      ++result.breaks;
      std::optional<Config> next;
      size_t j = i;
      for (; j < samples.size() && !next; ++j) {
        next = solve_free(j, prev);
        if (!next) ++result.ik_failures;
      }
      if (!next) {
        result.outcome = RobotPlanOutcome::no_ik;
        result.message = "no collision-free IK solution from path sample " + std::to_string(i) +
                         " of " + std::to_string(samples.size()) + " to the end" +
                         (checker.reason().empty() ? std::string() : " (last collision: " + checker.reason() + ")");
        break;
      }
      JointPlanOptions jo;
      for (const ChainVariable &v : chain.variables) {
        jo.lower.push_back(v.limits.has_position ? v.limits.lower : -2 * M_PI);
        jo.upper.push_back(v.limits.has_position ? v.limits.upper : 2 * M_PI);
      }
      jo.resolution = options.check_resolution;
      jo.random_seed = plan::mix_seed(options.random_seed, 1000003 + result.breaks);
      const JointPlan jp = plan_joint_path(prev, *next, valid, jo, stop_fn);
      if (jp.status == JointPlanStatus::stopped) interrupted();
      if (jp.status != JointPlanStatus::solved) {
        result.outcome = RobotPlanOutcome::planning_failed;
        result.message = "joint-space planning found no path around the break at sample " + std::to_string(i);
        break;
      }
      for (size_t k = 1; k < jp.waypoints.size(); ++k) path.push_back(jp.waypoints[k]);
      i = j;  // j is one past the sample reached
    }
  } catch (const Interrupted &e) {
    result.outcome = e.outcome;
    result.message = e.outcome == RobotPlanOutcome::cancelled ? "cancelled by should_stop"
                                                              : "the time limit ran out";
  }
  for (const Config &q : path) result.waypoints.insert(result.waypoints.end(), q.begin(), q.end());
  if (!result.message.empty()) {
    result.seconds = std::chrono::duration<double>(Clock::now() - started).count();
    return result;
  }

  // Timing; a blend that cuts a corner into an obstacle is redone tighter.
  std::vector<double> waypoints = result.waypoints;
  if (path.size() == 1) waypoints.insert(waypoints.end(), path[0].begin(), path[0].end());
  TimingOptions timing = options.timing;
  for (int round = 0;; ++round) {
    result.trajectory = time_parameterize(waypoints.data(), waypoints.size() / dof, dof, timing);
    result.blend_tolerance = timing.path_tolerance;
    const Trajectory &t = result.trajectory;
    size_t bad = t.count();
    for (size_t k = 0; k < t.count() && bad == t.count(); ++k) {
      if (stop()) {
        result.outcome = stop.cancelled() ? RobotPlanOutcome::cancelled : RobotPlanOutcome::timeout;
        result.message = stop.cancelled() ? "cancelled by should_stop" : "the time limit ran out";
        result.trajectory = Trajectory();
        result.seconds = std::chrono::duration<double>(Clock::now() - started).count();
        return result;
      }
      if (!valid(&t.positions[k * dof])) bad = k;
    }
    if (bad == t.count()) break;
    if (round >= 3 || timing.path_tolerance == 0) {
      result.outcome = RobotPlanOutcome::in_collision;
      result.message = "the timed trajectory collides at t = " + std::to_string(t.times[bad]) + " s: " +
                       checker.reason();
      result.trajectory = Trajectory();
      result.seconds = std::chrono::duration<double>(Clock::now() - started).count();
      return result;
    }
    timing.path_tolerance = round == 2 ? 0.0 : timing.path_tolerance / 10;
  }
  const std::string limits = limit_violation(chain, result.trajectory, timing);
  require(limits.empty(), DP_ERR_INTERNAL, "the timed trajectory breaks its limits: " + limits);
  result.outcome = RobotPlanOutcome::solved;
  result.message = "followed " + std::to_string(result.followed) + " of " + std::to_string(result.samples) +
                   " path samples, " + std::to_string(result.breaks) + " break(s) bridged in joint space";
  result.seconds = std::chrono::duration<double>(Clock::now() - started).count();
  return result;
}

}  // namespace dp
