// Object planning on a scene: the glue between a committed dp::Scene (bounds, collision
// world, the part's mesh), an optional demonstration (ranked into candidate key poses)
// and the guided loop of guided_planner.hpp. The C API's dp_plan_object is this call.
//
// Candidate choice. The ranking orders every demonstration pose by |D_n|, and poses
// next to each other have almost the same D_n: the first ten ranks are typically ten
// consecutive frames of one motion, which help one segment and leave the rest of the
// passage without a key pose. We walk the ranking best first and keep a pose only if it
// is at least min_separation_s (demonstration time) away from every pose kept so far,
// until max_candidates are kept.
//
// Subdivision (optional, on by default). The ranking looks at one coordinate: on the L
// insertion it is the pitch, which is constant during the long slide under the lip, so
// no ranked pose lies on the slide and the segment across it stays unsolved. Once the
// ranked candidates are used, a failing segment gets the demonstration pose nearest the
// middle of its time span (the remaining poses are offered in binary-subdivision order
// of time: 1/2, 1/4, 3/4, 1/8, ...), so any failing stretch of the demonstration is
// bisected until its segments are short enough to plan.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/deadline.hpp"
#include "demo/demo.hpp"
#include "demoplan.h"
#include "geometry/scene.hpp"
#include "plan/guided_planner.hpp"

namespace dp::plan {

struct ObjectPlanOptions {
  std::string planner = defaults::planner;
  std::uint64_t seed = defaults::seed;
  double segment_time = defaults::segment_time;  // t_e (s)
  double time_limit = defaults::time_limit;      // s
  double first_try_time = defaults::first_try_time;
  double budget_growth = defaults::budget_growth;    // see guided_planner.hpp and dp_plan_def
  double split_try_time = defaults::split_try_time;  // see guided_planner.hpp and dp_plan_def
  double range = defaults::range;  // 0: the planner's own (DDRRTConnect: see dd_rrt_connect.hpp)
  double checks_per_second = 0;    // > 0: budgets in validity checks (reproducible)
  std::uint64_t max_checks = 0;    // > 0: the call ends after this many checks
  double resolution = defaults::resolution;  // m: certified edge checks (se3_setup.hpp)
  double clearance_margin =
      defaults::clearance_margin;  // m: kept by shortcut edges (path_postprocess.hpp)
  double max_step_m = 0;           // optional extra caps per checked step; 0 = none
  double max_step_rad = 0;
  double rotation_length = 0;  // m per rad; 0: the part's radius from its mesh
  std::size_t max_candidates = defaults::max_candidates;  // 0: no limit
  double min_separation_s = defaults::min_separation_s;
  double free_pose_radius = defaults::free_pose_radius;  // distance units (m)
  dp_rank_def rank{};  // struct_size 0: dp_rank_def_init's defaults + spline
  bool postprocess = true;
  bool subdivide = true;  // see above
  // Compliant slide, bisection bridge and approach slide before sampling (guided_planner.hpp).
  bool local_moves = true;
  std::function<bool()> should_stop;
  std::function<void(const AttemptReport &, std::size_t inserted, double elapsed)> progress;
};

struct ObjectPlanResult {
  GuidedResult guided;
  std::vector<std::size_t> candidates;     // ranked candidates (demo indices), in rank order
  std::size_t subdivision_candidates = 0;  // offered after them (see above)
  double rotation_length = 0;              // the L used (m per rad)
  int rank_coordinate = 0;                 // DP_COORD_* fitted (0 without a demonstration)
  double part_radius = 0;                  // R of the certification (m)
  double resolution = 0;                   // certified: no point moved more between checks (m)
  // Smallest distance to the obstacles over the returned path's poses sampled every
  // clearance_step of point motion (vertices included); the true minimum along the path
  // is at least min_clearance - clearance_step / 2. NaN when there is no path.
  double min_clearance = 0;
  double clearance_step = 0;
  double clearance_margin = 0;  // kept by post-processing's edges (m)
};

// Samples a path every `step` of point motion (vertices included) and returns the
// smallest clearance; NaN for an empty path.
double path_min_clearance(const CollisionWorld &world, const std::vector<Eigen::Isometry3d> &path,
                          double radius, double step);

// Largest distance of a vertex of the part's mesh from the part's frame origin (m).
double part_radius(const SceneObject &object);

// Ranks the demonstration and picks the candidates as described above. Returns the
// demonstration indices in rank order.
// limits (optional): polled during the ranking and the choice; throws TIMEOUT or
// CANCELLED once they say stop.
std::vector<std::size_t> choose_candidates(const Demo &demo, const dp_rank_def &rank,
                                           std::size_t max_candidates, double min_separation_s,
                                           int *coordinate = nullptr, CallLimits *limits = nullptr);

// The demonstration indices 0..n-1 not in `taken`, in binary-subdivision order of
// index (n/2, n/4, 3n/4, n/8, ...), each once.
std::vector<std::size_t> subdivision_order(std::size_t n, const std::vector<std::size_t> &taken);

// Plans the scene's object from its start to its goal. demo may be null (unguided).
// Throws dp::Error: INVALID_STATE (scene not committed), OUT_OF_BOUNDS (start, goal, or
// a demonstration none of whose poses lies inside the bounds), IN_COLLISION (start,
// goal), UNKNOWN_NAME (planner), OUT_OF_RANGE / NOT_FINITE (options), ranking errors.
ObjectPlanResult plan_object(const Scene &scene, const Demo *demo,
                             const ObjectPlanOptions &options);

}  // namespace dp::plan
