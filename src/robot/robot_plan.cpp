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
#include "core/rng.hpp"
#include "core/stop.hpp"
#include "core/stop_check.hpp"
#include "plan/free_pose_search.hpp"
#include "plan/object_planning.hpp"
#include "plan/se3_motion_validator.hpp"
#include "plan/se3_setup.hpp"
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
    require(std::isfinite(v) && v > 0, DP_ERR_OUT_OF_RANGE,
            std::string(name) + " must be finite and > 0");
  };
  positive(o.max_translation_step, "max_translation_step");
  positive(o.max_rotation_step, "max_rotation_step");
  positive(o.max_joint_step, "max_joint_step");
  positive(o.check_resolution, "check_resolution");
  require(o.time_limit > 0, DP_ERR_OUT_OF_RANGE, "time_limit must be > 0 (+inf: no limit)");
  positive(o.min_clearance, "min_clearance");
  positive(o.detour_clearance, "detour_clearance");
  positive(o.max_deviation, "max_deviation");
  require(o.world_T_base.matrix().allFinite() && o.object_T_tool.matrix().allFinite(),
          DP_ERR_NOT_FINITE, "world_T_base or object_T_tool is not finite");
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
      : chain_(chain),
        collision_(collision),
        scene_(scene),
        options_(o),
        obstacles_(scene),
        tool_T_object_(o.object_T_tool.inverse()),
        base_link_(collision.model().find_link(chain.base)) {
    require(base_link_ >= 0, DP_ERR_INTERNAL,
            "the chain's base is not a link of the collision model");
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
    const double c =
        scene_.world().clearance(world_T_object, std::max(cap, options_.min_clearance));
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
    return d.obstacle >= 0 ? "obstacle '" + scene_.obstacles()[d.obstacle].name + "'"
                           : "an obstacle";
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
Follow certify_curve(Checker &checker, const Eval &eval, const Deviation *deviation,
                     const Metric &metric, const RobotPlanOptions &o, const ConfigValid &valid,
                     CurvePoint *hit, const std::function<bool()> *stop) {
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
    const bool object_fine =
        l.clearance + r.clearance > 1.1 * move && (!deviation || move <= deviation_step);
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
                      const ConfigValid &valid, CurvePoint *hit,
                      const std::function<bool()> &stop) {
  if (!segment_valid(qa, qb, o.check_resolution, valid)) return Follow::collides;
  const auto eval = [&](double u) { return lerp(qa, qb, u); };
  const auto deviation = [&](double u, const Isometry &T) {
    return metric(T, plan::interpolate_pose(A, B, u));
  };
  return certify_curve(checker, eval, &deviation, metric, o, valid, hit, &stop);
}

// The robot and the held object along the blended joint path that the timing follows
// (its samples lie on it), piece by piece. Returns the first failing configuration.
std::optional<Config> joint_path_collision(Checker &checker, const JointPath &jp,
                                           const Metric &metric, const RobotPlanOptions &o,
                                           const ConfigValid &valid,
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
    const Follow f =
        certify_curve(checker, eval, static_cast<const decltype(no_deviation) *>(nullptr), metric,
                      o, valid, &hit, &stop);
    if (f == Follow::stopped) return std::nullopt;  // as above
    if (f != Follow::ok) return hit.q.empty() ? a : hit.q;
  }
  return std::nullopt;
}

// The slack of the final limit check: rounding of the timing's arithmetic, not excess.
constexpr double kPositionSlack = 1e-9;      // rad or m
constexpr double kRelativeRateSlack = 1e-6;  // of each velocity and acceleration limit
constexpr double kAbsoluteRateSlack = 1e-12;

// Position, velocity and acceleration limits of every sample, with a relative margin.
std::string limit_violation(const Chain &chain, const Trajectory &t, const TimingOptions &o) {
  const int n = t.dof;
  for (size_t k = 0; k < t.count(); ++k) {
    stop_every(o.limits, k, "checking the trajectory against the limits");
    for (int i = 0; i < n; ++i) {
      const JointLimits &l = chain.variables[i].limits;
      const double q = t.positions[k * n + i], v = t.velocities[k * n + i],
                   a = t.accelerations[k * n + i];
      if ((l.has_position && (q < l.lower - kPositionSlack || q > l.upper + kPositionSlack)) ||
          std::abs(v) > o.max_velocity[i] * (1 + kRelativeRateSlack) + kAbsoluteRateSlack ||
          std::abs(a) > o.max_acceleration[i] * (1 + kRelativeRateSlack) + kAbsoluteRateSlack)
        return "sample " + std::to_string(k) + " exceeds a limit of joint '" +
               chain.variables[i].name + "'";
    }
  }
  return "";
}

}  // namespace

const char *robot_plan_outcome_name(RobotPlanOutcome outcome) {
  switch (outcome) {
    case RobotPlanOutcome::solved:
      return "solved";
    case RobotPlanOutcome::no_ik:
      return "no_ik";
    case RobotPlanOutcome::planning_failed:
      return "planning_failed";
    case RobotPlanOutcome::timeout:
      return "timeout";
    case RobotPlanOutcome::cancelled:
      return "cancelled";
    case RobotPlanOutcome::in_collision:
      return "in_collision";
  }
  return "unknown";
}

namespace {

// The numbers of the robot stage that are choices, not physics.
constexpr size_t kMaxInsertions = 10000;      // refinements + detours per call (a guard)
constexpr int kIkSolutionsPerSample = 8;      // IK solutions searched for a collision-free one
constexpr double kDetourSearchRadius = 2e-3;  // m (|dp| + L theta): farthest detour pose
constexpr double kMinRotationLength = 1e-3;   // m per rad for the detour search's metric
constexpr double kContinuousJointRange = 2 * M_PI;  // +- range planned for a joint without limits
constexpr int kBlendRounds = 3;                     // rounds of tighter blends after a collision
constexpr double kBlendShrink = 10;  // each round divides the blend tolerance by this
// Offsets of the seed streams of the joint planner (per break) and the detour search.
constexpr uint64_t kBreakSeedStream = 1000003, kDetourSeedStream = 2000003;

// Following the object path sample by sample (robot_plan.hpp): IK warm-started from the
// previous sample, the joint segment certified against the path; a sample inserted
// where the object strays or comes too close, a detour where the path itself touches
// an obstacle, a joint-space plan over a break.
class PathFollower {
 public:
  PathFollower(const Chain &chain, const Scene &scene, const RobotPlanOptions &options,
               Checker &checker, const Metric &metric, const dp::StopCheck &stop,
               RobotPlanResult &result)
      : chain_(chain),
        scene_(scene),
        options_(options),
        checker_(checker),
        metric_(metric),
        stop_(stop),
        result_(result),
        base_T_world_(options.world_T_base.inverse()),
        valid_([&checker](const double *q) { return checker.valid(q); }) {}

  const ConfigValid &valid() const { return valid_; }
  std::function<bool()> stop_fn() const {
    return [this] { return stop_(); };
  }
  [[noreturn]] void interrupted() const {
    throw Interrupted{stop_.cancelled() ? RobotPlanOutcome::cancelled : RobotPlanOutcome::timeout};
  }

  // The joint path along `samples` into path; false (result's outcome and message say
  // why) when a sample has no IK solution or a break no joint path. Throws Interrupted,
  // and Error(TIMEOUT / CANCELLED) from the polled loops.
  bool follow(std::vector<Isometry> samples, std::vector<Config> &path) {
    samples_ = std::move(samples);
    const std::optional<Config> first = solve_free(0, initial_seed());
    if (!first) {
      result_.outcome = RobotPlanOutcome::no_ik;
      result_.message =
          "the first pose of the path has no collision-free IK solution" + last_collision();
      result_.ik_failures = 1;
      return false;
    }
    path.push_back(*first);
    ++result_.followed;
    for (size_t i = 1; i < samples_.size();) {
      if (stop_()) interrupted();
      switch (step(i, path)) {
        case Step::followed:
          ++i;
          break;
        case Step::inserted:
          break;  // sample i is the inserted one now
        case Step::broken:
          if (!bridge_break(i, path)) return false;
          break;
      }
    }
    return true;
  }

  size_t sample_count() const { return samples_.size(); }

 private:
  enum class Step { followed, inserted, broken };

  Isometry target(size_t i) const { return base_T_world_ * samples_[i] * options_.object_T_tool; }

  std::string last_collision() const {
    return checker_.reason().empty() ? std::string()
                                     : " (last collision: " + checker_.reason() + ")";
  }

  // Where the motion starts from: the caller's seed, else the middle of every range.
  Config initial_seed() const {
    Config seed = options_.seed;
    if (seed.empty())
      for (const ChainVariable &v : chain_.variables)
        seed.push_back(v.limits.has_position ? (v.limits.lower + v.limits.upper) / 2 : 0.0);
    return seed;
  }

  // The collision-free IK solution of sample i nearest to `from`, among several.
  std::optional<Config> solve_free(size_t i, const Config &from) {
    IkOptions o = options_.ik;
    o.random_seed = dp::mix_seed(options_.random_seed, i);
    o.max_solutions = kIkSolutionsPerSample;
    o.should_stop = stop_fn();
    const IkResult r = solve_ik(chain_, target(i), from.data(), from.size(), o);
    if (stop_()) interrupted();
    for (const IkSolution &s : r.solutions) {
      if (stop_()) interrupted();
      Config q(s.q.data(), s.q.data() + chain_.dof());
      if (valid_(q.data())) return q;
    }
    return std::nullopt;
  }

  // Sample i from path.back(): followed (appended), a sample inserted before it, or a
  // break for bridge_break.
  Step step(size_t i, std::vector<Config> &path) {
    const Config &prev = path.back();
    IkOptions o = options_.ik;  // the warm start alone
    o.max_attempts = 1;
    o.max_solutions = 1;
    const IkResult r = solve_ik(chain_, target(i), prev.data(), prev.size(), o);
    if (!r.success) return Step::broken;
    Config q(r.solutions[0].q.data(), r.solutions[0].q.data() + chain_.dof());
    if (largest_step(prev, q) > options_.max_joint_step || !valid_(q.data())) return Step::broken;
    CurvePoint hit{0, {}, Isometry::Identity(), 0};
    const Follow f = follow_segment(checker_, prev, q, samples_[i - 1], samples_[i], metric_,
                                    options_, valid_, &hit, stop_fn());
    if (f == Follow::stopped) interrupted();
    if (f == Follow::ok) {
      path.push_back(std::move(q));
      ++result_.followed;
      return Step::followed;
    }
    const bool room = result_.refinements + result_.detours < kMaxInsertions;
    if (room && refine(i, f, hit)) return Step::inserted;
    if (room && f == Follow::too_close && options_.held_object && detour(i, hit))
      return Step::inserted;
    return Step::broken;
  }

  // Where the held object strays from the object path, or comes too close to an
  // obstacle while the path there keeps its distance, or the straight joint segment
  // collides (its object motion bulges off a path that passes within micrometres of an
  // obstacle, as in the twisted puzzle's keyholes): a sample of the path there, so the
  // joint chords shrink with the path's.
  bool refine(size_t i, Follow f, const CurvePoint &hit) {
    if (!(metric_(samples_[i - 1], samples_[i]) > options_.max_deviation)) return false;
    const double u = f == Follow::too_close ? std::clamp(hit.u, 0.25, 0.75) : 0.5;
    const Isometry on_path = plan::interpolate_pose(samples_[i - 1], samples_[i], u);
    if (f == Follow::too_close &&
        checker_.clearance(on_path, 2 * options_.min_clearance) < 2 * options_.min_clearance)
      return false;
    samples_.insert(samples_.begin() + static_cast<std::ptrdiff_t>(i), on_path);
    ++result_.refinements;
    return true;
  }

  // The object path itself comes closer to an obstacle than min_clearance between two
  // of its poses (closer than the object planner's edge checks resolve): go round
  // through the nearest pose with detour_clearance of room (robot_plan.hpp).
  bool detour(size_t i, const CurvePoint &hit) {
    if (!free_search_) {
      plan::Se3Options so;
      so.position_min = scene_.bounds()->min;
      so.position_max = scene_.bounds()->max;
      so.rotation_length = std::max(metric_.rotation_length, kMinRotationLength);
      const double want = options_.detour_clearance;
      free_search_ = std::make_unique<plan::Se3Setup>(
          so, [this, want](const Isometry &T) { return checker_.clearance(T, want) >= want; });
    }
    const bool at_end = hit.u >= 1.0 && i + 1 < samples_.size();
    const Isometry near = hit.u > 0.0 && hit.u < 1.0
                              ? plan::interpolate_pose(samples_[i - 1], samples_[i], hit.u)
                              : samples_[i];
    plan::FreePoseSearchOptions fo;
    fo.first_radius = options_.detour_clearance;
    fo.max_radius = kDetourSearchRadius;
    const plan::FreePoseSearchResult fr = plan::find_free_pose_near(
        *free_search_, near,
        dp::mix_seed(options_.random_seed, kDetourSeedStream + result_.detours), fo, stop_);
    if (fr.stopped) interrupted();
    if (!fr.found || !(hit.u < 1.0 || at_end)) return false;
    if (at_end)
      samples_[i] = fr.pose;  // the sample itself has no room: replaced
    else
      samples_.insert(samples_.begin() + static_cast<std::ptrdiff_t>(i), fr.pose);
    ++result_.detours;
    result_.largest_detour = std::max(result_.largest_detour, fr.distance);
    return true;
  }

  // A break at sample i: the next sample with a collision-free solution, and a joint
  // path to it; i moves one past that sample. False when there is none (result says).
  bool bridge_break(size_t &i, std::vector<Config> &path) {
    ++result_.breaks;
    const Config prev = path.back();
    std::optional<Config> next;
    size_t j = i;
    for (; j < samples_.size() && !next; ++j) {
      next = solve_free(j, prev);
      if (!next) ++result_.ik_failures;
    }
    if (!next) {
      result_.outcome = RobotPlanOutcome::no_ik;
      result_.message = "no collision-free IK solution from path sample " + std::to_string(i) +
                        " of " + std::to_string(samples_.size()) + " to the end" + last_collision();
      return false;
    }
    JointPlanOptions jo;
    for (const ChainVariable &v : chain_.variables) {
      jo.lower.push_back(v.limits.has_position ? v.limits.lower : -kContinuousJointRange);
      jo.upper.push_back(v.limits.has_position ? v.limits.upper : kContinuousJointRange);
    }
    jo.resolution = options_.check_resolution;
    jo.random_seed = dp::mix_seed(options_.random_seed, kBreakSeedStream + result_.breaks);
    const JointPlan jp = plan_joint_path(prev, *next, valid_, jo, stop_fn());
    if (jp.status == JointPlanStatus::stopped) interrupted();
    if (jp.status != JointPlanStatus::solved) {
      result_.outcome = RobotPlanOutcome::planning_failed;
      result_.message =
          "joint-space planning found no path around the break at sample " + std::to_string(i);
      return false;
    }
    for (size_t k = 1; k < jp.waypoints.size(); ++k) path.push_back(jp.waypoints[k]);
    i = j;
    return true;
  }

  const Chain &chain_;
  const Scene &scene_;
  const RobotPlanOptions &options_;
  Checker &checker_;
  const Metric &metric_;
  const dp::StopCheck &stop_;
  RobotPlanResult &result_;
  const Isometry base_T_world_;
  const ConfigValid valid_;
  std::vector<Isometry> samples_;                // grows where poses are inserted (robot_plan.hpp)
  std::unique_ptr<plan::Se3Setup> free_search_;  // made at the first detour
};

struct Stopped {
  RobotPlanOutcome outcome;
  std::string message;
};

// Times the joint path; a blend that cuts a corner into an obstacle is redone tighter.
// The timing, the blended path and the checks poll `call` (its deadline and
// should_stop). Returns the outcome when it is not solved.
std::optional<Stopped> time_and_check(const Chain &chain, PathFollower &follower, Checker &checker,
                                      const Metric &metric, const RobotPlanOptions &options,
                                      const dp::StopCheck &stop, CallLimits &call,
                                      std::vector<double> waypoints, RobotPlanResult &result) {
  const int dof = chain.dof();
  TimingOptions timing = options.timing;
  timing.limits = &call;
  const ConfigValid &valid = follower.valid();
  for (int round = 0;; ++round) {
    result.trajectory = time_parameterize(waypoints.data(), waypoints.size() / dof, dof, timing);
    result.blend_tolerance = timing.path_tolerance;
    const Trajectory &t = result.trajectory;
    size_t bad = t.count();
    // The geometric path first (between the samples too), then every sample.
    const JointPath jp(waypoints.data(), waypoints.size() / dof, dof, timing.path_tolerance, &call);
    if (const std::optional<Config> hit =
            joint_path_collision(checker, jp, metric, options, valid, follower.stop_fn())) {
      // Report the time of the sample nearest to where it collides.
      double nearest = INFINITY;
      for (size_t k = 0; k < t.count(); ++k) {
        stop_every(&call, k, "locating the collision of the timed trajectory");
        const double d =
            largest_step(*hit, Config(&t.positions[k * dof], &t.positions[(k + 1) * dof]));
        if (d < nearest) {
          nearest = d;
          bad = k;
        }
      }
    }
    for (size_t k = 0; k < t.count() && bad == t.count(); ++k) {
      if (stop())
        return Stopped{
            stop.cancelled() ? RobotPlanOutcome::cancelled : RobotPlanOutcome::timeout,
            std::string(stop.cancelled() ? "cancelled by should_stop" : "the time limit ran out") +
                " while checking the timed trajectory for collisions"};
      if (!valid(&t.positions[k * dof])) bad = k;
    }
    if (bad == t.count()) break;
    if (round >= kBlendRounds || timing.path_tolerance == 0)
      return Stopped{RobotPlanOutcome::in_collision,
                     "the timed trajectory collides at t = " + std::to_string(t.times[bad]) +
                         " s: " + checker.reason()};
    timing.path_tolerance = round == kBlendRounds - 1 ? 0.0 : timing.path_tolerance / kBlendShrink;
  }
  const std::string limits = limit_violation(chain, result.trajectory, timing);
  require(limits.empty(), DP_ERR_INTERNAL, "the timed trajectory breaks its limits: " + limits);
  return std::nullopt;
}

std::string solved_message(const RobotPlanResult &r) {
  std::string m = "followed " + std::to_string(r.followed) + " of " + std::to_string(r.samples) +
                  " path samples, " + std::to_string(r.breaks) + " break(s) bridged in joint space";
  if (r.refinements > 0)
    m += ", " + std::to_string(r.refinements) + " sample(s) inserted to follow the path closely";
  if (r.detours > 0) {
    char um[32];
    std::snprintf(um, sizeof um, "%.0f", r.largest_detour * 1e6);
    m += ", " + std::to_string(r.detours) +
         " detour pose(s) where the object path touches an obstacle between its poses (up to " +
         um + " um off it)";
  }
  return m;
}

bool stopped_by(const Error &e) {
  return e.status() == DP_ERR_TIMEOUT || e.status() == DP_ERR_CANCELLED;
}

Stopped stopped_outcome(const Error &e) {
  return {e.status() == DP_ERR_CANCELLED ? RobotPlanOutcome::cancelled : RobotPlanOutcome::timeout,
          e.what()};
}

}  // namespace

RobotPlanResult plan_robot_along_path(const Chain &chain, const RobotCollision &collision,
                                      const Scene &scene,
                                      const std::vector<Isometry> &world_T_object,
                                      const RobotPlanOptions &options) {
  using dp::SteadyClock;
  const SteadyClock::time_point started =
      options.started == SteadyClock::time_point{} ? SteadyClock::now() : options.started;
  require(!world_T_object.empty(), DP_ERR_INVALID_ARGUMENT, "the object path has no pose");
  require(chain.dof() > 0, DP_ERR_INVALID_ARGUMENT, "the chain has no moving joint");
  check_options(chain, options);
  const auto deadline = deadline_after(started, options.time_limit);  // +inf: no limit
  const dp::StopCheck stop(deadline, options.should_stop);
  // The same deadline and should_stop for the loops that poll CallLimits (densification,
  // timing, the limit check): they throw TIMEOUT / CANCELLED naming what they were doing.
  CallLimits call(deadline, [&stop] { return stop() && stop.cancelled(); });

  RobotPlanResult result;
  // Every way out sets the wall time and, unless solved, drops a partial trajectory.
  const auto finish = [&](std::optional<Stopped> stopped) {
    if (stopped) {
      result.outcome = stopped->outcome;
      result.message = std::move(stopped->message);
      result.trajectory = Trajectory();
    }
    result.seconds = std::chrono::duration<double>(SteadyClock::now() - started).count();
    return result;
  };
  const Metric metric{scene.object() ? plan::part_radius(*scene.object()) : 0.0};
  Checker checker(chain, collision, scene, options);
  PathFollower follower(chain, scene, options, checker, metric, stop, result);

  std::vector<Config> path;
  try {
    std::vector<Isometry> samples = densify_poses(world_T_object, options.max_translation_step,
                                                  options.max_rotation_step, &call);
    result.samples = samples.size();
    follower.follow(std::move(samples), path);  // false: result's outcome and message say why
  } catch (const Interrupted &e) {
    result.outcome = e.outcome;
    result.message = e.outcome == RobotPlanOutcome::cancelled ? "cancelled by should_stop"
                                                              : "the time limit ran out";
  } catch (const Error &e) {
    if (!stopped_by(e)) throw;
    const Stopped s = stopped_outcome(e);
    result.outcome = s.outcome;
    result.message = s.message;
  }
  if (follower.sample_count() > 0) result.samples = follower.sample_count();
  for (const Config &q : path) result.waypoints.insert(result.waypoints.end(), q.begin(), q.end());
  if (!result.message.empty()) return finish(std::nullopt);

  std::vector<double> waypoints = result.waypoints;
  if (path.size() == 1) waypoints.insert(waypoints.end(), path[0].begin(), path[0].end());
  try {
    if (std::optional<Stopped> s = time_and_check(chain, follower, checker, metric, options, stop,
                                                  call, std::move(waypoints), result))
      return finish(std::move(s));
  } catch (const Error &e) {
    if (!stopped_by(e)) throw;
    return finish(stopped_outcome(e));
  }
  result.outcome = RobotPlanOutcome::solved;
  result.message = solved_message(result);
  return finish(std::nullopt);
}

}  // namespace dp
