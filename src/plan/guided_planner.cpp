#include "plan/guided_planner.hpp"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Exception.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <sstream>

#include "core/deadline.hpp"
#include "core/error.hpp"
#include "core/log.hpp"
#include "core/pose.hpp"
#include "core/rng.hpp"
#include "core/stop_check.hpp"
#include "plan/bisection_bridge.hpp"
#include "plan/key_pose_repair.hpp"
#include "plan/ompl_log.hpp"
#include "plan/plan_params.hpp"
#include "plan/planner_registry.hpp"

namespace dp::plan {
namespace ob = ompl::base;
namespace og = ompl::geometric;

const char *to_string(PlanStatus s) {
  switch (s) {
    case PlanStatus::solved:
      return "solved";
    case PlanStatus::timeout:
      return "timeout";
    case PlanStatus::infeasible:
      return "infeasible";
    case PlanStatus::cancelled:
      return "cancelled";
  }
  return "unknown";
}

namespace {

constexpr int kStart = -1, kGoal = -2, kGoalApproach = -3, kStartDeparture = -4;
// Stream tags for mix_seed, so planners, free-pose searches and post-processing never
// share random numbers.
constexpr std::uint64_t kPlannerStream = 0x100000000ull, kSearchStream = 0x200000000ull,
                        kPostStream = 0x300000000ull, kBridgeStream = 0x400000000ull;

struct Waypoint {
  int id;       // kStart, kGoal or the candidate's rank
  double time;  // -inf for the start, +inf for the goal
  std::size_t demo_index;
  Eigen::Isometry3d pose;
};

bool before(const Waypoint &a, const Waypoint &b) {
  return a.time < b.time || (a.time == b.time && a.demo_index < b.demo_index);
}

std::string label(const Waypoint &w) {
  if (w.id == kStart) return "start";
  if (w.id == kGoal) return "goal";
  if (w.id == kGoalApproach) return "goal approach";
  if (w.id == kStartDeparture) return "start departure";
  return "key " + std::to_string(w.demo_index);
}

std::int64_t waypoint_index(const Waypoint &w) {
  if (w.id < 0) return w.id;  // the DP_WAYPOINT_* values
  return static_cast<std::int64_t>(w.demo_index);
}

struct Segment {
  bool solved = false;
  bool direct_tried = false;
  bool bridge_tried = false;
  bool slide_tried = false;
  int escalations = 0;     // attempts that had a budget (not split-only ones)
  double last_budget = 0;  // s
  Path path;
  double time = 0;
  int attempts = 0;
  std::string planner_name;
  ob::PlannerPtr planner;
  ob::ProblemDefinitionPtr pdef;

  Segment() = default;
  Segment(Segment &&) = default;
  Segment &operator=(Segment &&) = default;
  // OMPL 1.5's LazyPRM frees its roadmap states in clear() only, not when destroyed.
  ~Segment() {
    if (planner) planner->clear();
  }
};

// Budgets in seconds as deadlines, saturating (core/deadline.hpp): recovery budgets
// grow without bound, and a caller of the C++ API may pass 1e300 for "no limit".
SteadyClock::time_point after(SteadyClock::time_point start, double s) {
  return deadline_after(start, s);
}

// Budget b (s) as a count of validity checks at cps per second, saturating.
std::uint64_t checks_for(double b, double cps) {
  const double v = std::ceil(b * cps);
  return v < 1.8e19 ? static_cast<std::uint64_t>(v) : std::numeric_limits<std::uint64_t>::max();
}

double since(SteadyClock::time_point t) {
  return std::chrono::duration<double>(SteadyClock::now() - t).count();
}

void require_pose(const Eigen::Isometry3d &T, const std::string &what) {
  require_finite(T.matrix().data(), 16, what);
  require_rotation(T.linear(), what);
}

void require_time(double v, const char *name, const char *hint) {
  require(std::isfinite(v), DP_ERR_NOT_FINITE, std::string(name) + " must be finite");
  std::ostringstream m;
  m << name << " = " << v << " s must be > 0 (" << hint << ")";
  require(v > 0, DP_ERR_OUT_OF_RANGE, m.str());
}

std::string describe_position(const Eigen::Vector3d &p, const Se3Options &o) {
  std::ostringstream m;
  m << "position (" << p.x() << ", " << p.y() << ", " << p.z() << ") m is outside the bounds ["
    << o.position_min.x() << ", " << o.position_max.x() << "] x [" << o.position_min.y() << ", "
    << o.position_max.y() << "] x [" << o.position_min.z() << ", " << o.position_max.z() << "]";
  return m.str();
}

std::function<bool()> work_limit(const Se3Setup &setup, std::uint64_t max_checks,
                                 std::uint64_t checks0) {
  if (max_checks == 0) return {};
  return [&setup, max_checks, checks0] { return setup.validity_calls() - checks0 >= max_checks; };
}

class GuidedRun {
 public:
  GuidedRun(Se3Setup &setup, const GuidedRequest &req, SteadyClock::time_point t0,
            std::uint64_t checks0)
      : setup_(setup),
        req_(req),
        t0_(t0),
        stop_(after(t0, req.time_limit), req.should_stop, std::chrono::microseconds(100),
              work_limit(setup, req.max_checks, checks0)),
        checks0_(checks0) {}

  GuidedResult run();

 private:
  Segment &segment(const Waypoint &a, const Waypoint &b) { return segments_[{a.id, b.id}]; }
  void attempt(Segment &s, const Waypoint &a, const Waypoint &b, double budget);
  void create_planner(Segment &s, const Waypoint &a, const Waypoint &b);
  void try_slide(Segment &s, const Waypoint &a, const Waypoint &b, bool by_checks, double budget);
  std::function<bool()> own_budget(double budget, bool by_checks) const;
  bool insert_next(std::size_t failing);
  bool offer_approach(std::size_t failing);
  std::size_t best_inside(std::size_t i) const;
  bool prepare(std::size_t rank, Waypoint &w);
  void forget_split_segments();
  void finish(GuidedResult &r, PlanStatus status, const std::string &message);
  GuidedResult finish_solved(GuidedResult &r);
  bool recover(std::size_t failing);
  double recovery_budget() const;

  Se3Setup &setup_;
  const GuidedRequest &req_;
  SteadyClock::time_point t0_;
  StopCheck stop_;
  std::uint64_t checks0_;
  std::vector<Waypoint> wps_;
  std::vector<bool> used_;
  std::vector<bool> moved_;  // by rank: replaced by a free pose nearby
  // Candidates whose repair found no free pose. A demonstration dwells (the hand holds
  // still at the end, slows in the tight part), so dozens of candidates can lie within
  // a millimetre of one another: each would repeat the same fruitless search.
  std::vector<Eigen::Isometry3d> unrepairable_;
  std::map<std::pair<int, int>, Segment> segments_;
  std::uint64_t planners_made_ = 0, bridges_ = 0;
  int recovery_rounds_ = 0, fresh_planners_ = 0, dropped_in_recovery_ = 0, fallback_attempts_ = 0;
  bool goal_approach_tried_ = false, start_departure_tried_ = false;
  Segment fallback_;  // unguided start -> goal, tried in recovery rounds
  GuidedResult result_;
};

void GuidedRun::create_planner(Segment &s, const Waypoint &a, const Waypoint &b) {
  const std::uint64_t seed = mix_seed(req_.seed, kPlannerStream + planners_made_++);
  setup_.seed_samplers(mix_seed(seed, 1));
  const ob::SpaceInformationPtr &si = setup_.si();
  try {
    s.planner = make_planner(result_.planner, si, seed);
    s.pdef = std::make_shared<ob::ProblemDefinition>(si);
    ob::State *sa = si->allocState(), *sb = si->allocState();
    write_pose(a.pose, sa);
    write_pose(b.pose, sb);
    s.pdef->setStartAndGoalStates(sa, sb);
    si->freeState(sa);
    si->freeState(sb);
    configure_problem(*s.planner, *s.pdef);
    if (req_.range > 0 && s.planner->params().hasParam("range"))
      s.planner->params().setParam("range", std::to_string(req_.range));
    s.planner->setProblemDefinition(s.pdef);
    s.planner->setup();
  } catch (const ompl::Exception &e) {
    throw Error(DP_ERR_UNSUPPORTED,
                "planner " + result_.planner + " cannot run on this problem: " + e.what());
  }
  s.planner_name = result_.planner;
}

// The end of a local move with a budget of its own: `budget` seconds from now (or, with
// checks_per_second, that many seconds' worth of validity checks), or the call's stop.
std::function<bool()> GuidedRun::own_budget(double budget, bool by_checks) const {
  const SteadyClock::time_point until =
      std::min(after(SteadyClock::now(), budget), stop_.deadline());
  const std::uint64_t calls0 = setup_.validity_calls();
  const std::uint64_t max_calls = by_checks ? checks_for(budget, req_.checks_per_second)
                                            : std::numeric_limits<std::uint64_t>::max();
  return [this, until, calls0, max_calls, by_checks] {
    return stop_() || (!by_checks && SteadyClock::now() >= until) ||
           setup_.validity_calls() - calls0 >= max_calls;
  };
}

// The compliant slide a -> b, then b -> a (reversed), with a budget of its own.
void GuidedRun::try_slide(Segment &s, const Waypoint &a, const Waypoint &b, bool by_checks,
                          double budget) {
  const std::function<bool()> over = own_budget(budget, by_checks);
  InterruptScope scope(setup_.checker(), over);
  // `over` as work, read at every poll: a should_stop is polled by the clock, which would
  // end a budget in checks at a machine-dependent point.
  const StopCheck slide_stop(stop_.deadline(), {}, std::chrono::microseconds(100), over);
  SlideResult forward = slide_toward(setup_, a.pose, b.pose, slide_stop, req_.slide_options);
  if (!forward.reached && !forward.stopped && !setup_.checker().interrupted()) {
    SlideResult back = slide_toward(setup_, b.pose, a.pose, slide_stop, req_.slide_options);
    if (back.reached) {
      std::reverse(back.path.begin(), back.path.end());
      forward = std::move(back);
    }
  }
  if (forward.reached) {
    s.solved = true;
    s.path = std::move(forward.path);
    s.planner_name = "compliant slide";
  }
  s.slide_tried = s.solved || !setup_.checker().interrupted() || stop_();
}

void GuidedRun::attempt(Segment &s, const Waypoint &a, const Waypoint &b, double budget) {
  const SteadyClock::time_point begin = SteadyClock::now();
  const bool by_checks = req_.checks_per_second > 0;
  const SteadyClock::time_point until =
      by_checks ? stop_.deadline() : std::min(after(begin, budget), stop_.deadline());
  const std::uint64_t calls0 = setup_.validity_calls();
  const std::uint64_t max_calls = by_checks ? checks_for(budget, req_.checks_per_second)
                                            : std::numeric_limits<std::uint64_t>::max();
  auto over = [this, until, calls0, max_calls] {
    return stop_() || SteadyClock::now() >= until || setup_.validity_calls() - calls0 >= max_calls;
  };
  InterruptScope scope(setup_.checker(), over);
  std::string outcome = budget > 0 ? "not run (no budget left)"
                                   : "not run: straight edge blocked, a candidate lies inside";

  if (!s.direct_tried) {  // many segments between neighbouring key poses are straight
    // Bounded by the edge's length, so only the call's stop applies, not the budget:
    // a split-only attempt (budget 0) still gets its straight edge checked.
    InterruptScope edge_scope(setup_.checker(), [this] { return stop_(); });
    if (setup_.check_motion(a.pose, b.pose)) {
      s.solved = true;
      s.path = {a.pose, b.pose};
      s.planner_name = "straight edge";
      outcome = "straight edge valid";
    }
    s.direct_tried = s.solved || !setup_.checker().interrupted();  // retry a cut-short check
  }
  if (!s.solved && !s.slide_tried && budget > 0 && req_.slide &&
      setup_.checker().has_near_points() && !stop_()) {
    // The unguided first try keeps its short budget; a segment between waypoints gets t_e.
    const bool first_try = wps_.size() == 2 && result_.attempts.empty();
    try_slide(s, a, b, by_checks, first_try ? budget : req_.segment_time);
    if (s.solved) outcome = "slid along the contacts (compliant slide)";
  }
  if (!s.solved && !s.bridge_tried && budget > 0 && req_.bridge && !stop_()) {
    // Bisection through repaired midpoints (bisection_bridge.hpp), once per segment,
    // with a budget of t_e of its own: it is bounded, and usually far cheaper than a
    // sampling planner in a narrow passage.
    const std::function<bool()> bridge_over = own_budget(req_.segment_time, by_checks);
    InterruptScope bridge_scope(setup_.checker(), bridge_over);
    const StopCheck bridge_stop(stop_.deadline(), {}, std::chrono::microseconds(100), bridge_over);
    std::optional<Path> p =
        bridge_by_bisection(setup_, a.pose, b.pose, mix_seed(req_.seed, kBridgeStream + bridges_++),
                            bridge_stop, req_.bridge_options);
    if (p) {
      s.solved = true;
      s.path = std::move(*p);
      s.planner_name = "bisection bridge";
      outcome = "bridged by bisection through repaired midpoints";
    }
    s.bridge_tried = s.solved || !setup_.checker().interrupted() || stop_();
  }
  if (!s.solved && !over()) {
    if (!s.planner)
      create_planner(s, a, b);
    else
      s.pdef->clearSolutionPaths();
    ob::PlannerStatus status;
    try {
      const ob::PlannerTerminationCondition ptc(over);
      status = s.planner->solve(ptc);
      // Not every OMPL planner can continue a search (LBTRRT, BFMT refuse a second
      // solve()); those start over.
      if (s.attempts > 0 && status != ob::PlannerStatus::EXACT_SOLUTION &&
          status != ob::PlannerStatus::TIMEOUT &&
          status != ob::PlannerStatus::APPROXIMATE_SOLUTION && !over()) {
        s.planner->clear();
        status = s.planner->solve(ptc);
      }
    } catch (const ompl::Exception &e) {
      throw Error(DP_ERR_UNSUPPORTED, "planner " + s.planner_name + " failed: " + e.what());
    }
    outcome = status.asString();
    if (status == ob::PlannerStatus::EXACT_SOLUTION && s.pdef->hasExactSolution()) {
      Path p;
      for (const ob::State *st : s.pdef->getSolutionPath()->as<og::PathGeometric>()->getStates())
        p.push_back(pose_of(st));
      // Pin the exact waypoints: the states round-trip through quaternions (1e-16 off),
      // and a planner may stop within its goal threshold (then the edge is added).
      if (p.empty()) p.push_back(a.pose);
      if (setup_.distance(p.front(), a.pose) <= 1e-9)
        p.front() = a.pose;
      else
        p.insert(p.begin(), a.pose);
      if (setup_.distance(p.back(), b.pose) <= 1e-9)
        p.back() = b.pose;
      else
        p.push_back(b.pose);
      bool complete = false;
      if (validate_path(setup_, p, stop_, &complete)) {
        s.solved = true;
        s.path = std::move(p);
      } else if (complete) {
        outcome = "path rejected by the dense edge check";
        dp::log(DP_LOG_WARNING, "planner " + s.planner_name + " returned a path from " + label(a) +
                                    " to " + label(b) +
                                    " that fails the dense edge check; "
                                    "treating the segment as unsolved");
      }
    }
  }
  s.attempts++;
  if (budget > 0) {
    ++s.escalations;
    s.last_budget = budget;
  }
  s.time += since(begin);
  result_.attempts.push_back({label(a), label(b),
                              s.planner_name.empty() ? result_.planner : s.planner_name, budget,
                              since(begin), s.solved, outcome});
  if (req_.on_attempt) req_.on_attempt(result_.attempts.back(), result_.candidates_inserted);
}

// Makes candidate `rank` a waypoint, repaired (key_pose_repair.hpp) if it collides or
// lies outside the bounds or the task constraints.
bool GuidedRun::prepare(std::size_t rank, Waypoint &w) {
  const Candidate &c = req_.candidates[rank];
  w = Waypoint{static_cast<int>(rank), c.time, c.index, c.pose};
  const double L = setup_.options().rotation_length;
  const double near = 0.5 * req_.free_pose.max_radius;
  for (const Eigen::Isometry3d &failed : unrepairable_) {
    if (se3_distance(failed, c.pose, L) > near) continue;
    if (setup_.is_valid(c.pose)) break;  // free as demonstrated: no search needed
    std::ostringstream m;
    m << "in collision, within " << near
      << " (distance |dp| + L theta) of a candidate for which no free pose was found";
    result_.skipped.push_back({c.index, m.str()});
    return false;
  }
  // The free waypoints it would sit between lend their rotations to the repair.
  std::vector<Eigen::Isometry3d> anchors;
  const auto at = std::upper_bound(wps_.begin() + 1, wps_.end() - 1, w, before);
  anchors.push_back(std::prev(at)->pose);
  anchors.push_back(at->pose);
  const KeyPoseRepair fix =
      repair_key_pose(setup_, c.pose, req_.demonstration, c.index,
                      mix_seed(req_.seed, kSearchStream + rank), req_.free_pose, stop_, anchors);
  if (fix.stopped && !fix.found) return false;
  if (!fix.found) {
    std::ostringstream m;
    m << (!setup_.in_bounds(c.pose) ? describe_position(c.pose.translation(), setup_.options())
                                    : std::string("in collision"))
      << "; no free pose found by projection, the demonstration's neighbours or a search within "
      << req_.free_pose.max_radius << " (distance |dp| + L theta)";
    result_.skipped.push_back({c.index, m.str()});
    unrepairable_.push_back(c.pose);
    return false;
  }
  if (!fix.changed) return true;
  result_.replaced.push_back(
      {c.index, c.pose, fix.pose, fix.distance, fix.translation_m, fix.rotation_rad, fix.method});
  w.pose = fix.pose;
  moved_[rank] = true;
  return true;
}

// The best-ranked unused candidate inside the time span of segment wps_[i] -> wps_[i + 1],
// or used_.size() when there is none.
std::size_t GuidedRun::best_inside(std::size_t i) const {
  for (std::size_t r = 0; r < used_.size(); ++r) {
    if (used_[r]) continue;
    const Waypoint probe{0, req_.candidates[r].time, req_.candidates[r].index, {}};
    if (before(wps_[i], probe) && before(probe, wps_[i + 1])) return r;
  }
  return used_.size();
}

// Inserts the next usable candidate for the failing segment wps_[failing] ->
// wps_[failing + 1]; false when none is left.
bool GuidedRun::insert_next(std::size_t failing) {
  while (!stop_()) {
    std::size_t pick = best_inside(failing);
    if (pick == used_.size()) {
      // Nothing left inside the failing segment. If one of its ends is a replaced
      // candidate, its free pose may lie in a pocket that no path reaches: drop it from
      // the waypoints (it stays used).
      const std::size_t drop = wps_[failing + 1].id >= 0 && moved_[wps_[failing + 1].id]
                                   ? failing + 1
                               : wps_[failing].id >= 0 && moved_[wps_[failing].id] ? failing
                                                                                   : 0;
      if (drop != 0) {
        result_.skipped.push_back(
            {wps_[drop].demo_index, "dropped: the segment " + label(wps_[failing]) + " -> " +
                                        label(wps_[failing + 1]) +
                                        " failed and its replacement pose may be unreachable"});
        wps_.erase(wps_.begin() + static_cast<std::ptrdiff_t>(drop));
        forget_split_segments();
        return true;
      }
    }
    // A candidate outside the failing segment cannot help it (the paper takes the next
    // in rank order wherever it lies): the segment's budget escalates instead.
    if (pick == used_.size()) return false;
    used_[pick] = true;
    Waypoint w{};
    if (!prepare(pick, w)) continue;
    const auto at = std::upper_bound(wps_.begin() + 1, wps_.end() - 1, w, before);
    wps_.insert(at, w);
    result_.candidates_inserted++;
    forget_split_segments();
    return true;
  }
  return false;
}

// The goal's approach slide (the start's departure) as a waypoint, for a failing
// segment that ends at the goal (starts at the start); once each per run. The slide is
// a certified straight edge, so its segment is solved at once.
bool GuidedRun::offer_approach(std::size_t failing) {
  if (!req_.approach) return false;
  const bool to_goal = wps_[failing + 1].id == kGoal && !goal_approach_tried_;
  const bool from_start = !to_goal && wps_[failing].id == kStart && !start_departure_tried_;
  if (!to_goal && !from_start) return false;
  (to_goal ? goal_approach_tried_ : start_departure_tried_) = true;
  const SteadyClock::time_point begin = SteadyClock::now();
  const Waypoint end = to_goal ? wps_[failing + 1] : wps_[failing];
  std::optional<Approach> a;
  {
    InterruptScope scope(setup_.checker(), [this] { return stop_(); });
    a = find_approach(setup_, end.pose, req_.approach_options);
  }
  const double inf = std::numeric_limits<double>::max();
  Waypoint w{to_goal ? kGoalApproach : kStartDeparture, to_goal ? inf : -inf, 0,
             a ? a->pose : end.pose};
  std::ostringstream outcome;
  if (a)
    outcome << "straight slide of " << a->free_distance * 1e3 << " mm free along ("
            << a->direction.x() << ", " << a->direction.y() << ", " << a->direction.z() << ")";
  else
    outcome << "no straight slide of at least " << req_.approach_options.min_distance * 1e3
            << " mm out of the " << label(end);
  const Waypoint &from = to_goal ? w : end;
  const Waypoint &to = to_goal ? end : w;
  result_.attempts.push_back(
      {label(from), label(to), "approach slide", 0.0, since(begin), a.has_value(), outcome.str()});
  if (req_.on_attempt) req_.on_attempt(result_.attempts.back(), result_.candidates_inserted);
  if (!a) return false;
  Segment &s = segment(from, to);
  s.solved = s.direct_tried = true;
  s.path = {from.pose, to.pose};
  s.planner_name = "approach slide";
  s.time = since(begin);
  s.attempts = 1;
  wps_.insert(wps_.begin() + static_cast<std::ptrdiff_t>(failing + 1), w);
  forget_split_segments();
  return true;
}

// A segment whose ends are no longer neighbours will never be planned again.
void GuidedRun::forget_split_segments() {
  std::map<std::pair<int, int>, Segment> keep;
  for (std::size_t i = 0; i + 1 < wps_.size(); ++i) {
    const auto key = std::make_pair(wps_[i].id, wps_[i + 1].id);
    const auto it = segments_.find(key);
    if (it != segments_.end()) keep.emplace(key, std::move(it->second));
  }
  segments_.swap(keep);
}

void GuidedRun::finish(GuidedResult &r, PlanStatus status, const std::string &message) {
  r.status = status;
  r.message = message;
  for (std::size_t i = 1; i + 1 < wps_.size(); ++i)
    if (wps_[i].id >= 0) r.used_key_poses.push_back(wps_[i].demo_index);
  for (std::size_t i = 0; i + 1 < wps_.size(); ++i) {
    const Segment &s = segment(wps_[i], wps_[i + 1]);
    r.segments.push_back({label(wps_[i]), label(wps_[i + 1]), waypoint_index(wps_[i]),
                          waypoint_index(wps_[i + 1]),
                          s.planner_name.empty() ? r.planner : s.planner_name, s.time, s.attempts,
                          s.solved, s.path.size()});
  }
  r.validity_checks = setup_.validity_calls() - checks0_;
  r.total_time = since(t0_);
}

// Once every candidate is used and a segment failed its final attempt: one recovery
// step. A replaced key pose at an end of the failing segment is dropped first (its free
// pose may lie in a pocket); otherwise the rounds alternate between an unguided
// start-to-goal attempt (its own planner, continued across rounds) and a fresh planner
// (new seed) on the failing segment; the budgets of both grow with the rounds.
// True when the unguided attempt solved the whole problem.
bool GuidedRun::recover(std::size_t failing) {
  ++recovery_rounds_;
  for (const std::size_t end : {failing + 1, failing}) {
    const Waypoint &w = wps_[end];
    if (w.id >= 0 && moved_[w.id]) {
      result_.skipped.push_back({w.demo_index, "dropped in recovery: the segment " +
                                                   label(wps_[failing]) + " -> " +
                                                   label(wps_[failing + 1]) + " kept failing"});
      wps_.erase(wps_.begin() + static_cast<std::ptrdiff_t>(end));
      forget_split_segments();
      ++dropped_in_recovery_;
      return false;
    }
  }
  if (recovery_rounds_ % 2 == 0) {
    if (wps_.size() <= 2) return false;  // unguided: continue the same trees this round
    ++fallback_attempts_;
    attempt(fallback_, wps_.front(), wps_.back(), recovery_budget());
    if (!fallback_.solved) return false;
    wps_ = {wps_.front(), wps_.back()};
    segments_.clear();
    segments_[{kStart, kGoal}] = std::move(fallback_);
    fallback_ = Segment();
    return true;
  }
  Segment &s = segment(wps_[failing], wps_[failing + 1]);
  if (s.planner) s.planner->clear();
  s.planner.reset();
  s.pdef.reset();
  ++fresh_planners_;
  return false;
}

double GuidedRun::recovery_budget() const {
  const double k = static_cast<double>(std::min(recovery_rounds_, 30));
  return req_.segment_time * std::pow(std::max(req_.budget_growth, 2.0), k / 2.0);
}

GuidedResult GuidedRun::finish_solved(GuidedResult &r) {
  Path raw;
  for (std::size_t i = 0; i + 1 < wps_.size(); ++i) {
    const Path &p = segment(wps_[i], wps_[i + 1]).path;
    raw.insert(raw.end(), p.begin() + (raw.empty() ? 0 : 1), p.end());
  }
  r.raw_path = raw;
  r.path = raw;
  if (req_.postprocess) {
    const SteadyClock::time_point pp0 = SteadyClock::now();
    const PostprocessOptions &po = req_.postprocess_options;
    // Its budget: time_factor x the planning so far, in seconds, or in validity checks
    // when budgets are counted (reproducible). Cut short by it, post-processing keeps its
    // best certified path; only the call's stop (time limit, cancel) discards it.
    const bool by_checks = req_.checks_per_second > 0;
    const std::uint64_t calls0 = setup_.validity_calls();
    const double planned =
        by_checks ? static_cast<double>(calls0 - checks0_) / req_.checks_per_second : since(t0_);
    const double pp_seconds = std::max(po.min_time, po.time_factor * planned);
    const SteadyClock::time_point pp_deadline =
        po.time_factor > 0 && !by_checks ? std::min(stop_.deadline(), after(pp0, pp_seconds))
                                         : stop_.deadline();
    std::function<bool()> pp_work;
    if (po.time_factor > 0 && by_checks) {
      const std::uint64_t max_calls = checks_for(pp_seconds, req_.checks_per_second);
      pp_work = [this, calls0, max_calls] { return setup_.validity_calls() - calls0 >= max_calls; };
    }
    const StopCheck pp_budget(
        pp_deadline, [this] { return stop_(); }, std::chrono::microseconds(100), pp_work);
    PostprocessResult pp =
        postprocess_path(setup_, raw, mix_seed(req_.seed, kPostStream), stop_, po, &pp_budget);
    r.postprocess_time = since(pp0);
    r.postprocessed = pp.simplified;
    r.postprocess_note = pp.note;
    r.path = std::move(pp.path);
  }
  const auto keys =
      std::count_if(wps_.begin(), wps_.end(), [](const Waypoint &w) { return w.id >= 0; });
  std::ostringstream m;
  m << "solved with " << keys << " key pose(s) of " << req_.candidates.size() << " candidate(s)";
  if (wps_.size() - 2 > static_cast<std::size_t>(keys)) m << " and the approach slide(s)";
  finish(r, PlanStatus::solved, m.str());
  return r;
}

GuidedResult GuidedRun::run() {
  GuidedResult &r = result_;
  r.seed = req_.seed;
  r.planner = canonical_planner_name(req_.planner);
  used_.assign(req_.candidates.size(), false);
  moved_.assign(req_.candidates.size(), false);
  const double inf = std::numeric_limits<double>::infinity();
  wps_ = {Waypoint{kStart, -inf, 0, req_.start}, Waypoint{kGoal, inf, 0, req_.goal}};
  const double first_budget =
      std::min({req_.first_try_time, req_.segment_time, req_.first_try_fraction * req_.time_limit});
  // A segment with an unused candidate inside is split (after split_try_time); one with
  // nothing inside gets first_budget, then budget_growth times its last budget per
  // failed attempt up to t_e (escalate_budgets = false: t_e at once), then recovery budgets.
  auto budget = [&](std::size_t i) {
    const Segment &s = segment(wps_[i], wps_[i + 1]);
    if (recovery_rounds_ > 0) return recovery_budget();
    if (r.candidates_inserted > 0 && best_inside(i) < used_.size())
      return std::min(req_.split_try_time, req_.segment_time);
    if (s.escalations == 0) return first_budget;
    if (!req_.escalate_budgets) return req_.segment_time;
    const double k = static_cast<double>(std::min(s.escalations, 60));
    return std::min(req_.segment_time, first_budget * std::pow(req_.budget_growth, k));
  };

  std::string failing_label;
  while (!stop_()) {
    std::size_t failing = wps_.size();
    for (std::size_t i = 0; i + 1 < wps_.size(); ++i) {
      Segment &s = segment(wps_[i], wps_[i + 1]);
      if (s.solved) continue;
      attempt(s, wps_[i], wps_[i + 1], budget(i));
      if (!s.solved) {
        failing = i;
        break;
      }
    }
    if (stop_()) break;

    if (failing == wps_.size()) return finish_solved(r);

    const Segment &s = segment(wps_[failing], wps_[failing + 1]);
    failing_label = label(wps_[failing]) + " -> " + label(wps_[failing + 1]);
    if (insert_next(failing)) continue;  // a candidate inside it, or a dropped pocket pose
    if (stop_()) break;
    if (offer_approach(failing)) continue;
    if (stop_()) break;
    // Nothing to insert into this segment: its budget escalates (see budget()); once an
    // attempt of t_e failed too, recovery rounds run. Nothing proves the problem
    // infeasible (start and goal were checked): keep trying until the time limit.
    if (s.last_budget >= req_.segment_time || recovery_rounds_ > 0) {
      if (recover(failing)) return finish_solved(r);
    }
  }

  std::ostringstream m;
  if (stop_.cancelled()) {
    m << "cancelled by should_stop";
  } else if (stop_.out_of_work()) {
    m << "work limit of " << req_.max_checks << " collision checks reached";
  } else {
    m << "time limit of " << req_.time_limit << " s reached";
  }
  m << " after inserting " << r.candidates_inserted << " of " << req_.candidates.size()
    << " candidate(s)";
  if (!failing_label.empty()) m << "; last failing segment " << failing_label;
  if (recovery_rounds_ > 0)
    m << "; then " << recovery_rounds_ << " recovery round(s): " << fresh_planners_
      << " fresh planner(s) with growing budgets, " << dropped_in_recovery_
      << " replaced key pose(s) dropped, " << fallback_attempts_
      << " unguided start-to-goal attempt(s)";
  finish(r, stop_.cancelled() ? PlanStatus::cancelled : PlanStatus::timeout, m.str());
  return r;
}

void validate_request(const Se3Setup &setup, const GuidedRequest &q) {
  canonical_planner_name(q.planner);
  require_time(q.time_limit, "time_limit", "the whole call's budget");
  require_time(q.segment_time, "segment_time", "t_e, the budget of one segment attempt");
  // The tuning parameters' ranges are plan_params.cpp's (the named call checks the same).
  check_plan_param("first_try_time", q.first_try_time);
  check_plan_param("split_try_time", q.split_try_time);
  check_plan_param("checks_per_second", q.checks_per_second);
  require(q.checks_per_second * q.segment_time < 1e15, DP_ERR_OUT_OF_RANGE,
          "checks_per_second * segment_time must be < 1e15 (a budget's count of checks)");
  check_plan_param("range", q.range);
  require(
      std::isfinite(q.first_try_fraction) && q.first_try_fraction > 0 && q.first_try_fraction <= 1,
      DP_ERR_OUT_OF_RANGE, "first_try_fraction must be in (0, 1]");
  check_plan_param("budget_growth", q.budget_growth);
  validate_options(q.free_pose);
  require_pose(q.start, "start");
  require_pose(q.goal, "goal");
  for (std::size_t i = 0; i < q.candidates.size(); ++i) {
    const std::string what = "candidates[" + std::to_string(i) + "]";
    require_pose(q.candidates[i].pose, what + ".pose");
    require(std::isfinite(q.candidates[i].time), DP_ERR_NOT_FINITE, what + ".time must be finite");
  }
  for (const auto &[name, T] : {std::make_pair("start", q.start), std::make_pair("goal", q.goal)}) {
    require(setup.in_bounds(T), DP_ERR_OUT_OF_BOUNDS,
            std::string(name) + " " + describe_position(T.translation(), setup.options()));
    if (const auto &c = setup.options().constraints) {
      const std::string why = c->violation(T);
      require(why.empty(), DP_ERR_OUT_OF_BOUNDS,
              std::string(name) + " pose violates the task constraints: " + why);
    }
    require(setup.is_valid(T), DP_ERR_IN_COLLISION,
            std::string(name) + " pose is in collision; move it clear of the obstacles");
  }
}

}  // namespace

GuidedResult plan_guided(Se3Setup &setup, const GuidedRequest &request) {
  const SteadyClock::time_point t0 = SteadyClock::now();
  const std::uint64_t checks0 = setup.validity_calls();
  route_ompl_log_once();
  validate_request(setup, request);
  GuidedRun run(setup, request, t0, checks0);
  return run.run();
}

}  // namespace dp::plan
