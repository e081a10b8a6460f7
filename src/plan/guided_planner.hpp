// Demonstration-guided object planning (paper, section IV.B), improved.
//
// 1. Start -> goal without key poses, for a short budget b0 = min(first_try_time, t_e,
//    first_try_fraction x time limit): it catches easy problems, which need no
//    demonstration and take milliseconds; a longer try only delays the guided search of
//    hard ones.
// 2. While a segment fails, insert the best-ranked unused candidate whose demonstration
//    time lies inside it (a key pose elsewhere cannot help it; the paper takes the next
//    in rank order wherever it lies). A segment that still has such a candidate gets
//    only split_try_time (default 0: its straight edge, then the split) before that
//    candidate is inserted: sampling runs where the demonstration has nothing more to
//    offer. A segment with nothing left inside gets the bisection bridge once
//    (bisection_bridge.hpp), then sampling attempts of first_budget, growing by
//    budget_growth per failed attempt up to t_e (escalate_budgets = false: t_e at once).
//    Waypoints are visited in demonstration time order (start, inserted key poses by
//    time, goal).
// 3. Segments are planned between consecutive waypoints. A solved segment is kept while
//    both its waypoints stay neighbours; an unsolved one keeps its planner, so a retry
//    continues the same trees instead of starting over. Each new segment first tries the
//    straight edge. Every segment path is densely re-validated when it is solved.
// 4. A candidate in collision, out of bounds or outside the task constraints is
//    repaired: projected, then its demonstration neighbours, its direction of motion
//    and an outward neighbourhood search (key_pose_repair.hpp); if nothing frees it
//    the candidate is skipped. Both are reported.
// 5. Once a segment with nothing left inside failed an attempt of t_e, recovery rounds
//    run until the time limit: a
//    replaced key pose at an end of the failing segment is dropped, fresh planners (new
//    seeds) and an unguided start-to-goal attempt alternate, with growing budgets. The
//    outcome is never "infeasible" while time remains: start and goal were checked, and
//    nothing else proves a problem unsolvable; the timeout message says what was tried.
// 6. The path is shortened and smoothed (path_postprocess.hpp) in the remaining time.
//
// Budgets: t_e per segment attempt and one time limit for the whole call (post-processing
// included); should_stop is polled at least every millisecond on the calling thread.
//
// Reproducibility. The loop's decisions hang on attempts that run out of budget, so with
// budgets in seconds (the paper's, and the default) the result depends on machine speed
// and load. With checks_per_second > 0 every attempt budget b is b x checks_per_second
// PoseValidity calls instead: then the same inputs and seed give the same path bit for
// bit on any machine (with DDRRTConnect; OMPL planners sample through seeded streams but
// some draw other numbers from OMPL's process-wide generator), unless the overall time
// limit or should_stop cuts the call short.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "plan/approach_pose.hpp"
#include "plan/bisection_bridge.hpp"
#include "plan/compliant_slide.hpp"
#include "plan/free_pose_search.hpp"
#include "plan/path_postprocess.hpp"
#include "plan/plan_defaults.hpp"
#include "plan/se3_setup.hpp"

namespace dp::plan {

struct Candidate {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  double time = 0;        // demonstration time (s); inserted poses are visited by time
  std::size_t index = 0;  // index into the demonstration, reported back
};

enum class PlanStatus { solved, timeout, infeasible, cancelled };
const char *to_string(PlanStatus status);

struct AttemptReport;

struct GuidedRequest {
  Eigen::Isometry3d start = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d goal = Eigen::Isometry3d::Identity();
  std::vector<Candidate> candidates;  // rank order, best first; empty = unguided
  // Every demonstration pose by index (optional): the repair of a colliding candidate
  // tries its neighbours and its direction of motion first (key_pose_repair.hpp).
  std::vector<Eigen::Isometry3d> demonstration;
  std::string planner = defaults::planner;
  // Extension step for planners that have a "range" parameter (distance units, see
  // se3_setup.hpp); 0 keeps each planner's own default (OMPL: 0.2 x the space extent).
  double range = defaults::range;
  std::uint64_t seed = defaults::seed;
  double segment_time = defaults::segment_time;      // t_e (s)
  double time_limit = defaults::time_limit;          // whole call (s)
  double first_try_time = defaults::first_try_time;  // s, the unguided first try (see above)
  double first_try_fraction = 0.1;                   // of time_limit, caps the first try too
  // Budget of an attempt on a segment that still has an unused candidate inside its
  // time span (after the first try): the demonstration has more to offer there, so a
  // long search is wasted. 0: split as soon as the straight edge fails. The paper's loop
  // is escalate_budgets = false with split_try_time = segment_time.
  double split_try_time = defaults::split_try_time;
  bool escalate_budgets = true;  // false: every attempt after the first gets t_e
  double budget_growth =
      defaults::budget_growth;   // the 2 of b0 2^k above (>= 1; 1: every attempt b0)
  double checks_per_second = 0;  // > 0: attempt budgets in validity checks (see above)
  // > 0: the whole call also ends (timeout) after this many validity checks, so a call
  // with checks_per_second is reproducible to its end, whatever the machine's speed.
  std::uint64_t max_checks = 0;
  std::function<bool()> should_stop;  // optional; true = cancel
  // Optional; called on the calling thread after every attempt with its report and the
  // number of key poses inserted so far (progress reports).
  std::function<void(const AttemptReport &, std::size_t inserted)> on_attempt;
  FreePoseSearchOptions free_pose;
  // Before a sampling planner runs on a segment whose straight edge is blocked, try the
  // bisection bridge once (bisection_bridge.hpp).
  bool bridge = true;
  BridgeOptions bridge_options;
  // Before the bridge: the compliant slide (compliant_slide.hpp) from each end of the
  // segment toward the other, once per segment; needs the setup's near-points function.
  bool slide = true;
  SlideOptions slide_options;
  // When a segment ending at the goal (starting at the start) fails and nothing is left
  // to insert into it: the end of the longest free straight slide out of the goal (start)
  // becomes a waypoint, once per run (approach_pose.hpp).
  bool approach = true;
  ApproachOptions approach_options;
  bool postprocess = true;
  PostprocessOptions postprocess_options;
};

struct SegmentReport {
  std::string from, to;                         // "start", "goal" or "key <demo index>"
  std::int64_t from_index = -1, to_index = -2;  // demo indices; -1 start, -2 goal
  std::string planner;                          // "straight edge" when the direct edge was valid
  double time = 0;                              // s, over all attempts
  int attempts = 0;
  bool solved = false;
  std::size_t states = 0;  // poses of its path
};

struct AttemptReport {  // one planning attempt, in call order
  std::string from, to, planner;
  double budget = 0, time = 0;  // s (budget: in seconds even when counted in checks)
  bool solved = false;
  std::string outcome;  // OMPL's status, or what decided the attempt
};

struct ReplacedCandidate {
  std::size_t index = 0;  // demonstration index
  Eigen::Isometry3d original = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d replacement = Eigen::Isometry3d::Identity();
  double distance = 0, translation_m = 0, rotation_rad = 0;
  std::string method;  // which repair step found it (key_pose_repair.hpp)
};

struct SkippedCandidate {
  std::size_t index = 0;
  std::string reason;
};

struct GuidedResult {
  PlanStatus status = PlanStatus::infeasible;
  std::string message;                      // what happened, in a sentence
  std::vector<Eigen::Isometry3d> path;      // start ... goal, every edge validated
  std::vector<Eigen::Isometry3d> raw_path;  // as planned, before post-processing
  std::vector<std::size_t> used_key_poses;  // demonstration indices, in visiting order
  std::vector<SegmentReport> segments;      // the final waypoint sequence's segments
  std::vector<AttemptReport> attempts;
  std::vector<ReplacedCandidate> replaced;
  std::vector<SkippedCandidate> skipped;
  std::size_t candidates_inserted = 0;
  std::uint64_t validity_checks = 0;  // PoseValidity calls during this call
  double total_time = 0;              // s
  double postprocess_time = 0;        // s, included in total_time
  bool postprocessed = false;         // the path is the post-processed one
  std::string postprocess_note;
  std::uint64_t seed = 0;
  std::string planner;  // canonical name
};

// Throws dp::Error for bad requests: UNKNOWN_NAME (planner), OUT_OF_RANGE (times,
// fractions), NOT_FINITE / BAD_QUATERNION (poses), OUT_OF_BOUNDS / IN_COLLISION (start
// or goal). Planning outcomes are result.status, never exceptions.
GuidedResult plan_guided(Se3Setup &setup, const GuidedRequest &request);

}  // namespace dp::plan
