#include "robot/robot_plan.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>

#include "core/deadline.hpp"
#include "core/error.hpp"
#include "core/log.hpp"
#include "core/stop.hpp"
#include "plan/free_pose_search.hpp"
#include "plan/object_planning.hpp"
#include "plan/rng.hpp"
#include "plan/se3_motion_validator.hpp"
#include "plan/se3_setup.hpp"
#include "plan/stop.hpp"
#include "robot/joint_path.hpp"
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
  require(o.time_limit > 0, DP_ERR_OUT_OF_RANGE, "time_limit must be > 0 (+inf: no limit)");
  positive(o.min_clearance, "min_clearance");
  positive(o.detour_clearance, "detour_clearance");
  positive(o.max_deviation, "max_deviation");
  require(o.world_T_base.matrix().allFinite() && o.object_T_tool.matrix().allFinite(), DP_ERR_NOT_FINITE,
          "world_T_base or object_T_tool is not finite");
  if (!o.seed.empty()) check_joint_vector(chain, o.seed.data(), o.seed.size(), true, "seed");
}

double largest_step(const Config &a, const Config &b) {
  double s = 0;
  for (size_t i = 0; i < a.size(); ++i) s = std::max(s, std::abs(a[i] - b[i]));
  return s;
}

// Everything a validity check needs, and the reason of the last failure for messages.
class Checker {
 public:
  Checker(const Chain &chain, const RobotCollision &collision, const Scene &scene,
          const RobotPlanOptions &o)
      : chain_(chain), collision_(collision), scene_(scene), options_(o),
        obstacles_(scene), tool_T_object_(o.object_T_tool.inverse()),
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

  // Where the robot at q holds the object (world_T_object).
  Isometry object_pose(const double *q) const {
    return options_.world_T_base * forward_kinematics(chain_, q).isometry() * tool_T_object_;
  }
  // The held object alone, at a pose (no robot links).
  bool object_free(const Isometry &world_T_object) {
    ++object_checks_;
    const int hit = scene_.world().first_collision(world_T_object);
    if (hit < 0) return true;
    reason_ = "the held object with obstacle '" + scene_.obstacles()[hit].name + "'";
    return false;
  }
  size_t object_checks() const { return object_checks_; }
  // Distance of the held object at a pose to the nearest obstacle, capped: min(cap,
  // clearance), 0 when colliding. A caller that only compares it with thresholds up to
  // cap loses nothing, and obstacles farther than cap cost no distance query
  // (CollisionWorld::clearance); uncapped FCL distances took three quarters of the robot
  // stage on the twisted puzzle.
  double clearance(const Isometry &world_T_object, double cap = INFINITY) {
    ++object_checks_;
    const double c = scene_.world().clearance(world_T_object, std::max(cap, options_.min_clearance));
    if (c <= 0) {
      const int hit = scene_.world().first_collision(world_T_object);
      reason_ = hit >= 0 ? "the held object with obstacle '" + scene_.obstacles()[hit].name + "'"
                         : "the held object touching an obstacle";
      return 0.0;
    } else if (c < options_.min_clearance) {
      reason_ = "the held object closer than " + std::to_string(options_.min_clearance * 1e6) +
                " um to an obstacle (" + nearest_obstacle(world_T_object) + ")";
    }
    return c;
  }

 private:
  // For messages only (a full distance query): "obstacle 'name'".
  std::string nearest_obstacle(const Isometry &world_T_object) const {
    const DistanceQuery d = scene_.world().distance(world_T_object);
    return d.obstacle >= 0 ? "obstacle '" + scene_.obstacles()[d.obstacle].name + "'" : "an obstacle";
  }

  const Chain &chain_;
  const RobotCollision &collision_;
  const Scene &scene_;
  const RobotPlanOptions &options_;
  ObstacleSet obstacles_;
  Isometry tool_T_object_;
  int base_link_;
  std::vector<Isometry> links_;
  std::string reason_;
  size_t checks_ = 0, object_checks_ = 0;
};

// |dp| + L theta: with L the part's radius this bounds how far any point of it moves.
struct Metric {
  double rotation_length;
  double operator()(const Isometry &a, const Isometry &b) const {
    return plan::se3_distance(a, b, rotation_length);
  }
};

std::vector<double> lerp(const Config &a, const Config &b, double t) {
  Config q(a.size());
  for (size_t i = 0; i < a.size(); ++i) q[i] = a[i] + t * (b[i] - a[i]);
  return q;
}

// A point of a curve of configurations c(u), u in [0, 1], with the held object's pose
// and its clearance (distance to the nearest obstacle; infinite when not checked).
struct CurvePoint {
  double u;
  Config q;
  Isometry T;
  double clearance;
};

enum class Follow { ok, deviates, too_close, collides, stopped };

// The robot and the held object along c(u). The robot: full checks wherever neighbouring
// points differ by more than check_resolution in a joint. The held object: certified by
// its clearance. The metric |dp| + L theta bounds how far any point of the object moves,
// so an interval whose end clearances add up to more than the move between its ends
// (with 10 % for the curvature of c) cannot touch an obstacle; other intervals are
// bisected, and a point closer than min_clearance fails (*hit gets it). With
// `deviation`, every point is also compared with the object path and intervals are cut
// until the object moves at most deviation_step between points. stop (may be null) is
// polled before every bisection: Follow::stopped.
template <class Eval, class Deviation>
Follow certify_curve(Checker &checker, const Eval &eval, const Deviation *deviation, const Metric &metric,
                     const RobotPlanOptions &o, const ConfigValid &valid, CurvePoint *hit,
                     const std::function<bool()> *stop) {
  constexpr double deviation_step = 2e-4;  // m: a chord of 0.2 mm bends sub-micrometre
  // A point's clearance is asked up to what the intervals beside it can need: 1.1 times
  // the move of the interval being cut (its halves need less), for the ends that of the
  // whole curve. A cap never certifies more than the true clearance would; when it
  // proves too low for a longer, curved half, that half is only cut once more.
  const auto pose_at = [&](double u) {
    CurvePoint p{u, eval(u), Isometry::Identity(), INFINITY};
    p.T = checker.object_pose(p.q.data());
    return p;
  };
  const auto measure = [&](CurvePoint &p, double cap) {
    if (o.held_object) p.clearance = checker.clearance(p.T, cap);
  };
  const auto judge = [&](const CurvePoint &p) {
    if (p.clearance < o.min_clearance) {
      if (hit) *hit = p;
      return Follow::too_close;
    }
    if (deviation && (*deviation)(p.u, p.T) > o.max_deviation) return Follow::deviates;
    return Follow::ok;
  };
  CurvePoint a = pose_at(0.0), b = pose_at(1.0);
  const double whole = 1.1 * metric(a.T, b.T);
  measure(a, whole);
  measure(b, whole);
  for (const CurvePoint *p : {&a, &b})
    if (const Follow f = judge(*p); f != Follow::ok) return f;
  std::vector<std::pair<CurvePoint, CurvePoint>> stack;
  stack.emplace_back(std::move(a), std::move(b));
  while (!stack.empty()) {
    if (stop && (*stop)()) return Follow::stopped;
    std::pair<CurvePoint, CurvePoint> e = std::move(stack.back());
    stack.pop_back();
    const CurvePoint &l = e.first, &r = e.second;
    const double move = metric(l.T, r.T);
    const bool joints_fine = largest_step(l.q, r.q) <= o.check_resolution;
    const bool object_fine = l.clearance + r.clearance > 1.1 * move && (!deviation || move <= deviation_step);
    if (joints_fine && object_fine) continue;
    if (r.u - l.u < 1e-12) {  // cannot be cut further: not certified
      if (hit) *hit = l;
      return Follow::too_close;
    }
    CurvePoint m = pose_at((l.u + r.u) / 2);
    measure(m, 1.1 * move);
    if (const Follow f = judge(m); f != Follow::ok) return f;
    if (!joints_fine && !valid(m.q.data())) return Follow::collides;
    CurvePoint l2 = l, r2 = r;
    stack.emplace_back(m, std::move(r2));
    stack.emplace_back(std::move(l2), std::move(m));
  }
  return Follow::ok;
}

// The straight joint segment qa -> qb, meant to carry the object from pose A to pose B
// of the object path (straight in SE(3): linear position, slerp rotation), compared
// with the path at the same fraction u.
Follow follow_segment(Checker &checker, const Config &qa, const Config &qb, const Isometry &A,
                      const Isometry &B, const Metric &metric, const RobotPlanOptions &o,
                      const ConfigValid &valid, CurvePoint *hit, const std::function<bool()> &stop) {
  if (!segment_valid(qa, qb, o.check_resolution, valid)) return Follow::collides;
  const auto eval = [&](double u) { return lerp(qa, qb, u); };
  const auto deviation = [&](double u, const Isometry &T) {
    return metric(T, plan::interpolate_pose(A, B, u));
  };
  return certify_curve(checker, eval, &deviation, metric, o, valid, hit, &stop);
}

// The robot and the held object along the blended joint path that the timing follows
// (its samples lie on it), piece by piece. Returns the first failing configuration.
std::optional<Config> joint_path_collision(Checker &checker, const JointPath &jp, const Metric &metric,
                                           const RobotPlanOptions &o, const ConfigValid &valid,
                                           const std::function<bool()> &stop) {
  const int n = jp.dof();
  const auto no_deviation = [](double, const Isometry &) { return 0.0; };
  for (size_t p = 0; p < jp.pieces().size(); ++p) {
    if (stop()) return std::nullopt;  // the caller polls stop() again and reports it
    const JointPath::Piece &piece = jp.pieces()[p];
    const auto eval = [&](double u) {
      Config q(n);
      jp.evaluate(p, piece.s0 + u * piece.length, q.data(), nullptr, nullptr);
      return q;
    };
    const Config a = eval(0.0), b = eval(1.0);
    if (!valid(a.data())) return a;
    if (!valid(b.data())) return b;
    CurvePoint hit{0, {}, Isometry::Identity(), 0};
    const Follow f = certify_curve(checker, eval, static_cast<const decltype(no_deviation) *>(nullptr), metric,
                                   o, valid, &hit, &stop);
    if (f == Follow::stopped) return std::nullopt;  // as above
    if (f != Follow::ok) return hit.q.empty() ? a : hit.q;
  }
  return std::nullopt;
}

// Position, velocity and acceleration limits of every sample, with a relative margin.
std::string limit_violation(const Chain &chain, const Trajectory &t, const TimingOptions &o) {
  const int n = t.dof;
  for (size_t k = 0; k < t.count(); ++k) {
    stop_every(o.limits, k, "checking the trajectory against the limits");
    for (int i = 0; i < n; ++i) {
      const JointLimits &l = chain.variables[i].limits;
      const double q = t.positions[k * n + i], v = t.velocities[k * n + i], a = t.accelerations[k * n + i];
      if ((l.has_position && (q < l.lower - 1e-9 || q > l.upper + 1e-9)) ||
          std::abs(v) > o.max_velocity[i] * (1 + 1e-6) + 1e-12 ||
          std::abs(a) > o.max_acceleration[i] * (1 + 1e-6) + 1e-12)
        return "sample " + std::to_string(k) + " exceeds a limit of joint '" + chain.variables[i].name + "'";
    }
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
  const Clock::time_point started = options.started == Clock::time_point{} ? Clock::now() : options.started;
  require(!world_T_object.empty(), DP_ERR_INVALID_ARGUMENT, "the object path has no pose");
  require(chain.dof() > 0, DP_ERR_INVALID_ARGUMENT, "the chain has no moving joint");
  check_options(chain, options);
  const int dof = chain.dof();
  const auto deadline = deadline_after(started, options.time_limit);  // +inf: no limit
  const plan::StopCheck stop(deadline, options.should_stop);
  const auto stop_fn = [&stop] { return stop(); };
  const auto interrupted = [&stop] {
    throw Interrupted{stop.cancelled() ? RobotPlanOutcome::cancelled : RobotPlanOutcome::timeout};
  };
  // The same deadline and should_stop for the loops that poll CallLimits (densification,
  // timing, the limit check): they throw TIMEOUT / CANCELLED naming what they were doing.
  CallLimits call(deadline, [&stop] { return stop() && stop.cancelled(); });
  const auto stopped_by = [](const Error &e) {
    return e.status() == DP_ERR_TIMEOUT || e.status() == DP_ERR_CANCELLED;
  };

  RobotPlanResult result;
  // Grows where the follow step inserts poses (see robot_plan.hpp).
  std::vector<Isometry> samples;
  const Metric metric{scene.object() ? plan::part_radius(*scene.object()) : 0.0};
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
  std::unique_ptr<plan::Se3Setup> free_search;  // made at the first detour
  // Inserted poses of either kind, at most (a guard; the tests need a few dozen).
  const size_t max_insertions = 10000;
  try {
    samples = densify_poses(world_T_object, options.max_translation_step, options.max_rotation_step, &call);
    result.samples = samples.size();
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
        if (largest_step(prev, q) <= options.max_joint_step && valid(q.data())) {
          CurvePoint hit{0, {}, Isometry::Identity(), 0};
          const Follow f =
              follow_segment(checker, prev, q, samples[i - 1], samples[i], metric, options, valid, &hit, stop_fn);
          if (f == Follow::stopped) interrupted();
          if (f == Follow::ok) {
            path.push_back(std::move(q));
            ++result.followed;
            ++i;
            continue;
          }
          const bool splittable = metric(samples[i - 1], samples[i]) > options.max_deviation;
          const bool room = result.refinements + result.detours < max_insertions;
          // Where the held object strays from the object path, or comes too close to an
          // obstacle while the path there keeps its distance, or the straight joint
          // segment collides (its object motion bulges off a path that passes within
          // micrometres of an obstacle, as in the twisted puzzle's keyholes): a sample of
          // the path there, so the joint chords shrink with the path's.
          if (f != Follow::ok && splittable && room) {
            const double u = f == Follow::too_close ? std::clamp(hit.u, 0.25, 0.75) : 0.5;
            const Isometry on_path = plan::interpolate_pose(samples[i - 1], samples[i], u);
            if (f != Follow::too_close ||
                checker.clearance(on_path, 2 * options.min_clearance) >= 2 * options.min_clearance) {
              samples.insert(samples.begin() + static_cast<std::ptrdiff_t>(i), on_path);
              ++result.refinements;
              continue;
            }
          }
          // The object path itself comes closer to an obstacle than min_clearance between
          // two of its poses (closer than the object planner's edge checks resolve): go
          // round through the nearest pose with room (twice detour_clearance... see hpp).
          if (f == Follow::too_close && room && options.held_object) {
            if (!free_search) {
              plan::Se3Options so;
              so.position_min = scene.bounds()->min;
              so.position_max = scene.bounds()->max;
              so.rotation_length = std::max(metric.rotation_length, 1e-3);
              const double want = options.detour_clearance;
              free_search = std::make_unique<plan::Se3Setup>(
                  so, [&checker, want](const Isometry &T) { return checker.clearance(T, want) >= want; });
            }
            const bool at_end = hit.u >= 1.0 && i + 1 < samples.size();
            const Isometry near = hit.u > 0.0 && hit.u < 1.0
                                      ? plan::interpolate_pose(samples[i - 1], samples[i], hit.u)
                                      : samples[i];
            plan::FreePoseSearchOptions fo;
            fo.first_radius = options.detour_clearance;
            fo.max_radius = 2e-3;
            const plan::FreePoseSearchResult fr = plan::find_free_pose_near(
                *free_search, near, plan::mix_seed(options.random_seed, 2000003 + result.detours), fo, stop);
            if (fr.stopped) interrupted();
            if (fr.found && (hit.u < 1.0 || at_end)) {
              if (at_end)
                samples[i] = fr.pose;  // the sample itself has no room: replaced
              else
                samples.insert(samples.begin() + static_cast<std::ptrdiff_t>(i), fr.pose);
              ++result.detours;
              result.largest_detour = std::max(result.largest_detour, fr.distance);
              continue;
            }
          }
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
  } catch (const Error &e) {
    if (!stopped_by(e)) throw;
    result.outcome = e.status() == DP_ERR_CANCELLED ? RobotPlanOutcome::cancelled : RobotPlanOutcome::timeout;
    result.message = e.what();
  }
  result.samples = samples.size();
  for (const Config &q : path) result.waypoints.insert(result.waypoints.end(), q.begin(), q.end());
  if (!result.message.empty()) {
    result.seconds = std::chrono::duration<double>(Clock::now() - started).count();
    return result;
  }

  // Timing; a blend that cuts a corner into an obstacle is redone tighter. The timing,
  // the blended path and the checks poll the call's deadline and should_stop too.
  std::vector<double> waypoints = result.waypoints;
  if (path.size() == 1) waypoints.insert(waypoints.end(), path[0].begin(), path[0].end());
  TimingOptions timing = options.timing;
  timing.limits = &call;
  const auto stopped_result = [&](RobotPlanOutcome outcome, std::string message) {
    result.outcome = outcome;
    result.message = std::move(message);
    result.trajectory = Trajectory();
    result.seconds = std::chrono::duration<double>(Clock::now() - started).count();
    return result;
  };
  try {
    for (int round = 0;; ++round) {
      result.trajectory = time_parameterize(waypoints.data(), waypoints.size() / dof, dof, timing);
      result.blend_tolerance = timing.path_tolerance;
      const Trajectory &t = result.trajectory;
      size_t bad = t.count();
      // The geometric path first (between the samples too), then every sample.
      const JointPath jp(waypoints.data(), waypoints.size() / dof, dof, timing.path_tolerance, &call);
      if (const std::optional<Config> hit = joint_path_collision(checker, jp, metric, options, valid, stop_fn)) {
        // Report the time of the sample nearest to where it collides.
        double nearest = INFINITY;
        for (size_t k = 0; k < t.count(); ++k) {
          stop_every(&call, k, "locating the collision of the timed trajectory");
          const double d = largest_step(*hit, Config(&t.positions[k * dof], &t.positions[(k + 1) * dof]));
          if (d < nearest) {
            nearest = d;
            bad = k;
          }
        }
      }
      for (size_t k = 0; k < t.count() && bad == t.count(); ++k) {
        if (stop())
          return stopped_result(stop.cancelled() ? RobotPlanOutcome::cancelled : RobotPlanOutcome::timeout,
                                std::string(stop.cancelled() ? "cancelled by should_stop" : "the time limit ran out") +
                                    " while checking the timed trajectory for collisions");
        if (!valid(&t.positions[k * dof])) bad = k;
      }
      if (bad == t.count()) break;
      if (round >= 3 || timing.path_tolerance == 0)
        return stopped_result(RobotPlanOutcome::in_collision, "the timed trajectory collides at t = " +
                                                                   std::to_string(t.times[bad]) + " s: " +
                                                                   checker.reason());
      timing.path_tolerance = round == 2 ? 0.0 : timing.path_tolerance / 10;
    }
    const std::string limits = limit_violation(chain, result.trajectory, timing);
    require(limits.empty(), DP_ERR_INTERNAL, "the timed trajectory breaks its limits: " + limits);
  } catch (const Error &e) {
    if (!stopped_by(e)) throw;
    return stopped_result(e.status() == DP_ERR_CANCELLED ? RobotPlanOutcome::cancelled : RobotPlanOutcome::timeout,
                          e.what());
  }
  result.outcome = RobotPlanOutcome::solved;
  result.message = "followed " + std::to_string(result.followed) + " of " + std::to_string(result.samples) +
                   " path samples, " + std::to_string(result.breaks) + " break(s) bridged in joint space";
  if (result.refinements > 0)
    result.message += ", " + std::to_string(result.refinements) + " sample(s) inserted to follow the path closely";
  if (result.detours > 0) {
    char um[32];
    std::snprintf(um, sizeof um, "%.0f", result.largest_detour * 1e6);
    result.message += ", " + std::to_string(result.detours) +
                      " detour pose(s) where the object path touches an obstacle between its poses (up to " +
                      um + " um off it)";
  }
  result.seconds = std::chrono::duration<double>(Clock::now() - started).count();
  return result;
}

}  // namespace dp
