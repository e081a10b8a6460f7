#include "plan/object_planning.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <tuple>

#include "core/deadline.hpp"
#include "core/error.hpp"
#include "core/pose.hpp"
#include "demo/ranking.hpp"
#include "plan/plan_params.hpp"
#include "plan/se3_motion_validator.hpp"

namespace dp::plan {

namespace {

// Throws TIMEOUT or CANCELLED once the call's limits say stop.
void stop_if(CallLimits &limits, const char *doing) {
  const dp_status s = limits.poll();
  if (s == DP_OK) return;
  throw Error(s, std::string(s == DP_ERR_CANCELLED ? "cancelled by should_stop"
                                                   : "the time limit ran out") +
                     " while " + doing);
}

}  // namespace

double part_radius(const SceneObject &object) {
  double r = 0;
  for (const Eigen::Vector3d &v : object.mesh->vertices)
    r = std::max(r, (object.mesh_pose * v).norm());
  return r;
}

std::pair<Eigen::Vector3d, Eigen::Vector3d> part_box(const SceneObject &object) {
  Eigen::Vector3d lo = Eigen::Vector3d::Zero(), hi = lo;  // the origin too: a box about it
  for (const Eigen::Vector3d &v : object.mesh->vertices) {
    const Eigen::Vector3d p = object.mesh_pose * v;
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return {lo, hi};
}

std::vector<std::size_t> choose_candidates(const Demo &demo, const dp_rank_def &rank,
                                           std::size_t max_candidates, double min_separation_s,
                                           int *coordinate, CallLimits *limits) {
  const Ranking ranking = rank_demo(demo, rank, limits);
  if (coordinate) *coordinate = ranking.coordinate;
  std::vector<std::size_t> kept;
  std::size_t work = 0;  // comparisons: O(n k), so polled by work, not by rank
  for (const KeyPose &k : ranking.keyposes) {
    if (max_candidates > 0 && kept.size() >= max_candidates) break;
    work += kept.size() + 1;
    if (limits && work >= 4096) {
      work = 0;
      stop_if(*limits, "choosing candidate key poses");
    }
    const bool apart = std::all_of(kept.begin(), kept.end(), [&](std::size_t i) {
      return std::fabs(demo.times[i] - k.t) >= min_separation_s;
    });
    if (apart) kept.push_back(k.index);
  }
  return kept;
}

std::vector<std::size_t> subdivision_order(std::size_t n, const std::vector<std::size_t> &taken) {
  std::vector<bool> seen(n, false);
  for (std::size_t i : taken)
    if (i < n) seen[i] = true;
  std::vector<std::size_t> order;
  std::size_t left = static_cast<std::size_t>(std::count(seen.begin(), seen.end(), false));
  for (std::size_t parts = 2; left > 0 && n > 1; parts *= 2) {
    for (std::size_t j = 1; j < parts && left > 0; j += 2) {
      const std::size_t i = static_cast<std::size_t>(std::llround(
          static_cast<double>(j) * static_cast<double>(n - 1) / static_cast<double>(parts)));
      if (seen[i]) continue;
      seen[i] = true;
      order.push_back(i);
      --left;
    }
    if (parts > 4 * n) {  // rounding skipped some: append them in index order
      for (std::size_t i = 0; i < n; ++i)
        if (!seen[i]) order.push_back(i);
      break;
    }
  }
  if (n == 1 && left == 1) order.push_back(0);
  return order;
}

namespace {

void require_positive(double v, const char *name) {
  require(std::isfinite(v), DP_ERR_NOT_FINITE, std::string(name) + " must be finite");
  std::ostringstream m;
  m << name << " = " << v << " must be > 0";
  require(v > 0, DP_ERR_OUT_OF_RANGE, m.str());
}

void validate(const ObjectPlanOptions &o) {
  require_positive(o.resolution, "resolution");
  require(std::isfinite(o.clearance_margin) && o.clearance_margin >= 0, DP_ERR_OUT_OF_RANGE,
          "clearance_margin must be >= 0 (m kept free by shortcut edges; 0: none)");
  // The tuning parameters' ranges are plan_params.cpp's (the named call checks the same).
  check_plan_param("max_step_m", o.max_step_m);
  check_plan_param("max_step_rad", o.max_step_rad);
  check_plan_param("free_pose_radius", o.free_pose_radius);
  check_plan_param("rotation_length", o.rotation_length);
  check_plan_param("min_separation_s", o.min_separation_s);
  check_plan_param("max_candidates", static_cast<double>(o.max_candidates));
  // Checked here too (the guided loop checks the others), before any ranking.
  require(!std::isnan(o.time_limit), DP_ERR_NOT_FINITE, "time_limit must be a number, not NaN");
  std::ostringstream m;
  m << "time_limit = " << o.time_limit
    << " s must be > 0 (the whole call's budget; +inf: no limit)";
  require(o.time_limit > 0, DP_ERR_OUT_OF_RANGE, m.str());
}

// The guided loop turns seconds into clock durations itself: a limit of 1e10 s or more
// (DBL_MAX, +inf) would overflow there, so "no limit" arrives as kNoTimeLimitSeconds.
// NaN and non-positive values pass unchanged, for its validation to name them.
double no_overflow(double s) { return s >= kNoTimeLimitSeconds ? kNoTimeLimitSeconds : s; }

dp_rank_def effective_rank_def(const ObjectPlanOptions &o) {
  if (o.rank.struct_size != 0) return o.rank;
  dp_rank_def d;
  dp_rank_def_init(&d);
  d.fit = DP_FIT_SPLINE;  // the polynomial ranks the ends of long demonstrations first
  return d;
}

}  // namespace

ObjectPlanResult plan_object(const Scene &scene, const Demo *demo, const ObjectPlanOptions &o) {
  // The call's clock starts here: ranking and candidate choice (O(n k) on an n-pose
  // demonstration) spend the same time_limit as planning, and poll should_stop too.
  const SteadyClock::time_point t0 = SteadyClock::now();
  require(scene.committed(), DP_ERR_INVALID_STATE,
          "the scene is not committed (call dp_scene_commit first)");
  require(scene.object().has_value(), DP_ERR_INVALID_STATE, "the scene has no moving object");
  validate(o);
  const CollisionWorld &world = scene.world();

  ObjectPlanResult out;
  Se3Options so;
  so.position_min = scene.bounds()->min;
  so.position_max = scene.bounds()->max;
  out.rotation_length = o.rotation_length > 0 ? o.rotation_length : part_radius(*scene.object());
  // A point-like part: any positive L keeps the distance a metric.
  if (!(out.rotation_length > 1e-6)) out.rotation_length = 1e-6;
  so.rotation_length = out.rotation_length;
  so.max_step_m = o.max_step_m;
  so.max_step_rad = o.max_step_rad;
  so.resolution = o.resolution;
  out.part_radius = part_radius(*scene.object());
  so.part_radius = std::max(out.part_radius, 1e-9);
  std::tie(so.part_min, so.part_max) = part_box(*scene.object());
  out.resolution = o.resolution;
  so.constraints = scene.constraint_frame();
  Se3Setup setup(
      so, [&world](const Eigen::Isometry3d &T) { return world.first_collision(T) < 0; },
      [&world](const Eigen::Isometry3d &T, double cap) { return world.clearance(T, cap); });
  // Contact pairs for the compliant slide (compliant_slide.hpp); at most 256 per pose.
  setup.checker().set_near_points(
      [&world](const Eigen::Isometry3d &T, double reach, std::vector<NearPoints> &out) {
        return world.near_points(T, reach, 256, out);
      });

  GuidedRequest q;
  q.start = *scene.start();
  q.goal = *scene.goal();
  q.planner = o.planner;
  q.range = o.range;
  q.seed = o.seed;
  q.segment_time = no_overflow(o.segment_time);
  q.time_limit = no_overflow(o.time_limit);
  q.first_try_time = no_overflow(o.first_try_time);
  q.budget_growth = o.budget_growth;
  q.split_try_time = no_overflow(o.split_try_time);
  q.checks_per_second = o.checks_per_second;
  q.max_checks = o.max_checks;
  q.slide = q.bridge = q.approach = o.local_moves;
  q.should_stop = o.should_stop;
  q.postprocess = o.postprocess;
  q.postprocess_options.clearance_margin = o.clearance_margin;
  q.free_pose.max_radius = o.free_pose_radius;
  q.free_pose.first_radius = std::min(q.free_pose.first_radius, o.free_pose_radius);
  if (o.progress) {
    q.on_attempt = [&o, t0](const AttemptReport &a, std::size_t inserted) {
      o.progress(a, inserted, std::chrono::duration<double>(SteadyClock::now() - t0).count());
    };
  }

  CallLimits limits(deadline_after(t0, o.time_limit), o.should_stop);
  std::string cut_short;  // why the demonstration's preparation stopped, if it did
  if (demo) {
    try {
      std::size_t inside = 0;
      for (std::size_t i = 0; i < demo->size(); ++i) {
        if ((i & 4095) == 0) stop_if(limits, "checking the demonstration against the bounds");
        inside += setup.in_bounds(pose_from7(&demo->poses7[7 * i], "demo pose"));
      }
      require(inside > 0, DP_ERR_OUT_OF_BOUNDS,
              "demo: none of its " + std::to_string(demo->size()) +
                  " poses lies inside the scene bounds (is it in the scene frame and in metres?)");
      const dp_rank_def rank = effective_rank_def(o);
      out.candidates = choose_candidates(*demo, rank, o.max_candidates, o.min_separation_s,
                                         &out.rank_coordinate, &limits);
      std::vector<std::size_t> offered = out.candidates;
      if (o.subdivide) {
        stop_if(limits, "ordering the subdivision candidates");
        std::vector<std::size_t> rest = subdivision_order(demo->size(), out.candidates);
        // A pose the ranking left out for its confidence is no waypoint either.
        if (demo->has_confidence() && rank.min_confidence > 0)
          rest.erase(std::remove_if(
                         rest.begin(), rest.end(),
                         [&](std::size_t i) { return demo->confidence[i] < rank.min_confidence; }),
                     rest.end());
        out.subdivision_candidates = rest.size();
        offered.insert(offered.end(), rest.begin(), rest.end());
      }
      for (std::size_t k = 0; k < offered.size(); ++k) {
        if ((k & 4095) == 0) stop_if(limits, "collecting the candidate key poses");
        const std::size_t i = offered[k];
        q.candidates.push_back({pose_from7(&demo->poses7[7 * i], "demo pose"), demo->times[i], i});
      }
      q.demonstration.reserve(demo->size());
      for (std::size_t i = 0; i < demo->size(); ++i) {
        if ((i & 4095) == 0) stop_if(limits, "collecting the demonstration");
        q.demonstration.push_back(pose_from7(&demo->poses7[7 * i], "demo pose"));
      }
    } catch (const Error &e) {
      if (e.status() != DP_ERR_TIMEOUT && e.status() != DP_ERR_CANCELLED) throw;
      // Not an error: the planner still validates start and goal, then reports the
      // timeout or cancel as its outcome, at once.
      cut_short = std::string(e.what()) + " (" + std::to_string(demo->size()) + " poses)";
      out.candidates.clear();
      out.subdivision_candidates = 0;
      q.candidates.clear();
      q.demonstration.clear();
      q.time_limit = 1e-9;
      if (e.status() == DP_ERR_CANCELLED) q.should_stop = [] { return true; };
    }
  }
  if (cut_short.empty()) {
    // What the preparation took comes out of the planner's budget.
    const double used = std::chrono::duration<double>(SteadyClock::now() - t0).count();
    q.time_limit = std::max(q.time_limit - used, 1e-9);
  }
  out.guided = plan_guided(setup, q);
  if (!cut_short.empty() && out.guided.status != PlanStatus::solved)
    out.guided.message = cut_short + "; " + out.guided.message;
  // Sampled at ten resolutions of point motion: a few hundred distance queries on an
  // insertion path, and the bound min - step / 2 stays within 0.5 mm of the truth.
  out.clearance_step = 10 * o.resolution;
  out.clearance_margin = o.postprocess ? o.clearance_margin : 0;
  out.min_clearance =
      path_min_clearance(world, out.guided.path, so.part_radius, out.clearance_step);
  return out;
}

double path_min_clearance(const CollisionWorld &world, const std::vector<Eigen::Isometry3d> &path,
                          double radius, double step) {
  if (path.empty()) return std::numeric_limits<double>::quiet_NaN();
  // clearance() with the running minimum as its cap skips every obstacle farther away.
  double best = world.clearance(path.front());
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const double sweep = edge_sweep(path[i], path[i + 1], radius);
    const std::size_t n = static_cast<std::size_t>(std::max(1.0, std::ceil(sweep / step)));
    for (std::size_t k = 1; k <= n; ++k) {
      const Eigen::Isometry3d T =
          k == n ? path[i + 1] : interpolate_pose(path[i], path[i + 1], static_cast<double>(k) / n);
      best = world.clearance(T, best);
    }
  }
  return best;
}

}  // namespace dp::plan
