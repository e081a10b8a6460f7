// The demonstration-guided loop on the slot world: solved with valid paths, key poses
// used in demonstration order, reproducible from the seed, time limit and cancel
// honoured, colliding candidates replaced or skipped, bad requests rejected.
#include "plan/guided_planner.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <limits>
#include <map>

#include "core/error.hpp"
#include "path_check.hpp"
#include "retry_timing.hpp"
#include "slot_world.hpp"

namespace {

using namespace dp;
using dp::test::pose;
using Seconds = std::chrono::duration<double>;

constexpr double kStepM = 0.5e-3, kStepRad = 0.5 * M_PI / 180;

plan::GuidedRequest slot_request(const test::SlotWorld &world, std::uint64_t seed) {
  plan::GuidedRequest q;
  q.start = world.start();
  q.goal = world.goal();
  q.candidates = world.ranked_candidates();
  q.seed = seed;
  q.segment_time = 1.0;
  q.time_limit = 10.0;
  return q;
}

// Budgets in validity checks: reproducible on any machine, whatever its load.
plan::GuidedRequest counted(plan::GuidedRequest q) {
  q.checks_per_second = 1e5;
  q.time_limit = 60.0;  // a safety net only
  return q;
}

test::SlotWorld closed_world() {
  test::SlotWorld w;
  const double t = w.wall_half_thickness;
  w.blocks = {{{-t, -1, -1}, {t, 1, 1}}};
  return w;
}

void expect_valid_path(const test::SlotWorld &world, const plan::GuidedRequest &q,
                       const plan::GuidedResult &r) {
  ASSERT_EQ(r.status, plan::PlanStatus::solved) << r.message;
  ASSERT_GE(r.path.size(), 2u);
  EXPECT_TRUE(test::same_bits({r.path.front()}, {q.start}));
  EXPECT_TRUE(test::same_bits({r.path.back()}, {q.goal}));
  auto valid = [&](const Eigen::Isometry3d &T) { return world.valid_with_margin(T, 0); };
  EXPECT_EQ(test::recheck(r.path, valid, kStepM, kStepRad), "");
  EXPECT_EQ(test::recheck(r.raw_path, valid, kStepM, kStepRad), "");
  // No point of the bar gets 1 mm into the wall anywhere along the path.
  auto shrunk = [&](const Eigen::Isometry3d &T) { return world.valid_with_margin(T, 1e-3); };
  EXPECT_EQ(test::recheck(r.path, shrunk, kStepM / 5, kStepRad / 5), "");
}

TEST(GuidedPlanner, SolvesTheSlotWithKeyPoses) {
  const test::SlotWorld world;
  for (std::uint64_t seed = 0; seed < 10; ++seed) {
    plan::Se3Setup setup(world.options(), world.validity());
    const plan::GuidedRequest q = slot_request(world, seed);
    const long calls0 = world.calls;
    const plan::GuidedResult r = plan::plan_guided(setup, q);
    expect_valid_path(world, q, r);
    EXPECT_EQ(r.seed, seed);
    EXPECT_EQ(r.planner, "DDRRTConnect");
    EXPECT_EQ(r.validity_checks, static_cast<std::uint64_t>(world.calls - calls0));
    ASSERT_FALSE(r.used_key_poses.empty());
    EXPECT_TRUE(std::is_sorted(r.used_key_poses.begin(), r.used_key_poses.end()));  // demo order
    for (std::size_t k : r.used_key_poses) EXPECT_LT(k, world.demonstration().size());
    ASSERT_EQ(r.segments.size(), r.used_key_poses.size() + 1);
    EXPECT_EQ(r.segments.front().from, "start");
    EXPECT_EQ(r.segments.back().to, "goal");
    double segment_time = 0;
    for (const auto &s : r.segments) {
      EXPECT_TRUE(s.solved);
      EXPECT_FALSE(s.planner.empty());
      segment_time += s.time;
    }
    EXPECT_LE(segment_time, r.total_time);
    ASSERT_FALSE(r.attempts.empty());
    EXPECT_EQ(r.attempts.front().from, "start");
    EXPECT_EQ(r.attempts.front().to, "goal");
    EXPECT_DOUBLE_EQ(r.attempts.front().budget, 0.005);  // the short unguided try
    EXPECT_TRUE(r.replaced.empty());
    EXPECT_TRUE(r.skipped.empty());
    std::printf("[ measured ] seed %llu: %.1f ms, %zu key poses, %llu checks, %zu poses\n",
                static_cast<unsigned long long>(seed), r.total_time * 1e3, r.used_key_poses.size(),
                static_cast<unsigned long long>(r.validity_checks), r.path.size());
  }
}

TEST(GuidedPlanner, EveryPlannerCanBeGuided) {
  const test::SlotWorld world;
  for (const char *planner :
       {"RRTConnect", "BiTRRT", "KPIECE1", "LBKPIECE1", "PRM", "LazyPRM", "RRT", "EST", "STRIDE"}) {
    plan::Se3Setup setup(world.options(), world.validity());
    plan::GuidedRequest q = slot_request(world, 2);
    q.planner = planner;
    const plan::GuidedResult r = plan::plan_guided(setup, q);
    SCOPED_TRACE(planner);
    expect_valid_path(world, q, r);
    std::printf("[ measured ] guided %-10s %.1f ms, %zu key poses\n", planner, r.total_time * 1e3,
                r.used_key_poses.size());
  }
}

TEST(GuidedPlanner, KeyPosesBeatNoKeyPosesForTheSameWork) {
  // Work budgets (validity checks), so the comparison does not depend on machine speed.
  const test::SlotWorld world;
  int unguided = 0, guided = 0;
  for (std::uint64_t seed = 0; seed < 5; ++seed) {
    for (bool with_keys : {false, true}) {
      plan::Se3Setup setup(world.options(), world.validity());
      plan::GuidedRequest q = counted(slot_request(world, seed));
      q.planner = "RRTConnect";
      q.segment_time = 2.0;   // 200 000 checks
      q.max_checks = 400000;  // the same work for both: two attempts' worth
      if (!with_keys) q.candidates.clear();
      const plan::GuidedResult r = plan::plan_guided(setup, q);
      (with_keys ? guided : unguided) += r.status == plan::PlanStatus::solved;
      if (!with_keys) {
        EXPECT_TRUE(r.status == plan::PlanStatus::solved || r.status == plan::PlanStatus::timeout);
      }
    }
  }
  EXPECT_EQ(guided, 5);
  EXPECT_LE(unguided, 1);
  std::printf("[ measured ] with 200k checks per attempt: guided %d/5, unguided %d/5\n", guided,
              unguided);
}

TEST(GuidedPlanner, SameSeedSamePathBitForBit) {
  const test::SlotWorld world;
  auto run = [&](std::uint64_t seed) {
    plan::Se3Setup setup(world.options(), world.validity());
    return plan::plan_guided(setup, counted(slot_request(world, seed)));
  };
  const plan::GuidedResult a = run(11), b = run(11);
  ASSERT_EQ(a.status, plan::PlanStatus::solved) << a.message;
  EXPECT_TRUE(test::same_bits(a.path, b.path));
  EXPECT_TRUE(test::same_bits(a.raw_path, b.raw_path));
  EXPECT_EQ(a.used_key_poses, b.used_key_poses);
  EXPECT_EQ(a.validity_checks, b.validity_checks);
  // The guided plan can be all straight edges (nothing random left), so whether the seed
  // matters is shown where the planner samples: unguided, around a block in the open.
  test::SlotWorld open;
  open.blocks = {{{-0.05, -0.05, -0.05}, {0.05, 0.05, 0.05}}};
  auto around = [&](std::uint64_t seed) {
    plan::Se3Setup setup(open.options(), open.validity(), open.clearance_fn());
    plan::GuidedRequest q = counted(slot_request(open, seed));
    q.candidates.clear();
    q.planner = "RRTConnect";
    q.postprocess = false;
    return plan::plan_guided(setup, q);
  };
  const plan::GuidedResult u = around(11), v = around(11), w = around(12);
  ASSERT_EQ(u.status, plan::PlanStatus::solved) << u.message;
  ASSERT_EQ(w.status, plan::PlanStatus::solved) << w.message;
  EXPECT_TRUE(test::same_bits(u.path, v.path));
  EXPECT_FALSE(test::same_bits(u.path, w.path));
}

TEST(GuidedPlanner, AHugeTimeLimitMeansNoLimit) {
  // 1e300 s used to overflow the seconds-to-clock conversion (undefined behaviour; in
  // practice an immediate timeout). Counted budgets near the checks limit saturate too.
  const test::SlotWorld world;
  for (const double limit : {1e10, 1e300, std::numeric_limits<double>::max()}) {
    plan::Se3Setup setup(world.options(), world.validity());
    plan::GuidedRequest q = slot_request(world, 5);
    q.time_limit = limit;
    const plan::GuidedResult r = plan::plan_guided(setup, q);
    EXPECT_EQ(r.status, plan::PlanStatus::solved) << limit << ": " << r.message;
  }
  plan::Se3Setup setup(world.options(), world.validity());
  plan::GuidedRequest q = counted(slot_request(world, 5));
  // segment_time 1 s: just inside the validated range. Recovery budgets grow past 2^64
  // checks; with every attempt that large, the first try runs into the work limit.
  q.checks_per_second = 9.9e14;
  q.time_limit = 60;
  q.max_checks = 200000;
  const plan::GuidedResult r = plan::plan_guided(setup, q);
  EXPECT_EQ(r.status, plan::PlanStatus::timeout);
  EXPECT_NE(r.message.find("work limit"), std::string::npos) << r.message;
}

TEST(GuidedPlanner, HonoursTheTimeLimitWhenThereIsNoPath) {
  const test::SlotWorld world = closed_world();
  for (const char *planner : {"DDRRTConnect", "RRTConnect"}) {
    for (double limit : {0.05, 0.3, 1.0}) {
      const auto overshoots = test::measure_until_within(0.05, 3, [&] {
        plan::Se3Setup setup(world.options(), world.validity());
        plan::GuidedRequest q;
        q.start = world.start();
        q.goal = world.goal();
        q.planner = planner;
        q.time_limit = limit;
        q.segment_time = 5.0;
        const auto t0 = dp::SteadyClock::now();
        const plan::GuidedResult r = plan::plan_guided(setup, q);
        const double t = Seconds(dp::SteadyClock::now() - t0).count();
        EXPECT_EQ(r.status, plan::PlanStatus::timeout) << r.message;
        std::printf("[ measured ] %s, limit %.2f s: returned after %.4f s (overshoot %+.2f ms)\n",
                    planner, limit, t, (t - limit) * 1e3);
        return t - limit;
      });
      EXPECT_LE(test::best(overshoots), 0.05) << planner << " " << limit;
    }
  }
}

TEST(GuidedPlanner, KeepsTryingUntilTheLimitWhenEveryCandidateIsUsed) {
  // A closed wall: no path exists, but nothing proves it, so the loop must not give up
  // after the final attempts (it used to say "infeasible" with most of the time left).
  const test::SlotWorld world = closed_world();
  plan::Se3Setup setup(world.options(), world.validity());
  plan::GuidedRequest q;
  q.start = world.start();
  q.goal = world.goal();
  q.candidates = {{pose(-0.1, 0.05, 0, 0, 0, 0), 0.1, 3}, {pose(-0.1, -0.05, 0, 0, 1, 0), 0.2, 4}};
  q.segment_time = 0.01;
  q.checks_per_second = 1e5;
  q.max_checks = 300000;  // the work limit ends it, reproducibly
  const plan::GuidedResult r = plan::plan_guided(setup, q);
  EXPECT_EQ(r.status, plan::PlanStatus::timeout) << r.message;
  EXPECT_EQ(r.candidates_inserted, 2u);
  EXPECT_GE(r.validity_checks, 300000u);
  EXPECT_NE(r.message.find("work limit"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("recovery round"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("unguided start-to-goal"), std::string::npos) << r.message;
}

TEST(GuidedPlanner, RecoveryRoundsSolveWhatTheFinalAttemptCouldNot) {
  // Every candidate unusable and budgets far too small: before the no-early-stop rule
  // this ended "infeasible" after the final attempt; the recovery rounds' growing
  // budgets find the path. A wider slot (7 cm for the 10 cm bar) keeps the search short.
  test::SlotWorld world;
  const double w = world.wall_half_thickness, sw = world.slot_half_width, sh = 0.035;
  world.blocks = {{{-w, -1, sh}, {w, 1, 1}},
                  {{-w, -1, -1}, {w, 1, -sh}},
                  {{-w, -1, -sh}, {w, -sw, sh}},
                  {{-w, sw, -sh}, {w, 1, sh}}};
  plan::Se3Setup setup(world.options(), world.validity());
  plan::GuidedRequest q = counted(slot_request(world, 3));
  q.candidates = {{pose(0, 0, 0.08, 0, 0, 0), 0.5, 7}};  // inside the wall
  q.first_try_time = 0.001;
  q.segment_time = 0.002;  // 200 checks per attempt
  q.max_checks = 20000000;
  const plan::GuidedResult r = plan::plan_guided(setup, q);
  ASSERT_EQ(r.status, plan::PlanStatus::solved) << r.message;
  EXPECT_EQ(r.skipped.size(), 1u);
  EXPECT_GT(r.attempts.size(), 3u);
  const auto valid = [&](const Eigen::Isometry3d &T) { return world.valid_with_margin(T, 0); };
  EXPECT_EQ(test::recheck(r.path, valid, kStepM / 5, kStepRad / 5), "");
}

TEST(GuidedPlanner, ShouldStopCancelsWithinAFewMilliseconds) {
  const test::SlotWorld world = closed_world();
  for (const char *planner : {"DDRRTConnect", "RRTConnect", "PRM"}) {
    const auto latencies = test::measure_until_within(0.05, 3, [&] {
      plan::Se3Setup setup(world.options(), world.validity());
      plan::GuidedRequest q;
      q.start = world.start();
      q.goal = world.goal();
      q.planner = planner;
      q.time_limit = 10;
      const auto t0 = dp::SteadyClock::now();
      dp::SteadyClock::time_point first_true{};
      q.should_stop = [&] {
        if (dp::SteadyClock::now() - t0 < std::chrono::milliseconds(100)) return false;
        if (first_true == dp::SteadyClock::time_point{}) first_true = dp::SteadyClock::now();
        return true;
      };
      const plan::GuidedResult r = plan::plan_guided(setup, q);
      const double latency = Seconds(dp::SteadyClock::now() - first_true).count();
      EXPECT_EQ(r.status, plan::PlanStatus::cancelled) << r.message;
      std::printf("[ measured ] %s: cancel honoured %.2f ms after should_stop said so\n", planner,
                  latency * 1e3);
      return latency;
    });
    EXPECT_LE(test::best(latencies), 0.05) << planner;
  }
}

TEST(GuidedPlanner, ReplacesACollidingCandidateByANearbyFreePose) {
  const test::SlotWorld world;
  plan::Se3Setup setup(world.options(), world.validity());
  plan::GuidedRequest q = counted(slot_request(world, 4));
  // The best-ranked key pose touches the top of the slot (2 mm too high).
  Eigen::Isometry3d bad = q.candidates.front().pose;
  bad.translation().z() += 0.006;
  ASSERT_FALSE(world.valid(bad));
  q.candidates.front().pose = bad;
  const plan::GuidedResult r = plan::plan_guided(setup, q);
  expect_valid_path(world, q, r);
  ASSERT_EQ(r.replaced.size(), 1u);
  const auto &rep = r.replaced.front();
  EXPECT_EQ(rep.index, 19u);
  EXPECT_TRUE(world.valid(rep.replacement));
  EXPECT_NEAR(rep.distance, setup.distance(bad, rep.replacement), 1e-9);
  EXPECT_GE(rep.distance, 0.002 - 1e-9);
  EXPECT_LE(rep.distance, 0.006);
  // The replacement, not the colliding pose, is a waypoint of the planned path.
  EXPECT_NE(std::find(r.used_key_poses.begin(), r.used_key_poses.end(), 19u),
            r.used_key_poses.end());
  bool visited = false;
  for (const auto &T : r.raw_path) visited |= test::same_bits({T}, {rep.replacement});
  EXPECT_TRUE(visited);
  std::printf("[ measured ] colliding key pose moved %.2f mm + %.2f deg (distance %.2f mm)\n",
              rep.translation_m * 1e3, rep.rotation_rad * 180 / M_PI, rep.distance * 1e3);
}

TEST(GuidedPlanner, SkipsACandidateWithNoFreePoseNearby) {
  const test::SlotWorld world;
  plan::Se3Setup setup(world.options(), world.validity());
  plan::GuidedRequest q = counted(slot_request(world, 5));
  q.candidates.insert(q.candidates.begin(),
                      {pose(0, 0, 0.08, 0, 0, 0), 0.6, 100});  // inside the wall
  const plan::GuidedResult r = plan::plan_guided(setup, q);
  expect_valid_path(world, q, r);
  ASSERT_EQ(r.skipped.size(), 1u);
  EXPECT_EQ(r.skipped.front().index, 100u);
  EXPECT_NE(r.skipped.front().reason.find("in collision"), std::string::npos)
      << r.skipped.front().reason;
  EXPECT_EQ(std::find(r.used_key_poses.begin(), r.used_key_poses.end(), 100u),
            r.used_key_poses.end());
}

TEST(GuidedPlanner, UnusableCandidatesAreReportedAndPlanningGoesOn) {
  const test::SlotWorld world = closed_world();
  plan::Se3Setup setup(world.options(), world.validity());
  plan::GuidedRequest q = counted(slot_request(world, 6));
  q.segment_time = 0.2;
  q.max_checks = 200000;
  q.candidates = {{pose(0, 0, 0.08, 0, 0, 0), 0.5, 7}, {pose(0, 0.1, 0, 0, 0, 0), 0.6, 8}};
  const plan::GuidedResult r = plan::plan_guided(setup, q);
  EXPECT_EQ(r.status, plan::PlanStatus::timeout) << r.message;
  ASSERT_EQ(r.skipped.size(), 2u);
  for (const auto &k : r.skipped)
    EXPECT_NE(k.reason.find("no free pose"), std::string::npos) << k.reason;
}

// A demonstration dwells: a candidate next to one whose repair failed is skipped without
// repeating the search; one elsewhere still gets its own.
TEST(GuidedPlanner, ACandidateNextToAnUnrepairableOneIsSkippedWithoutASearch) {
  const test::SlotWorld world = closed_world();
  plan::Se3Setup setup(world.options(), world.validity());
  plan::GuidedRequest q = counted(slot_request(world, 6));
  q.segment_time = 0.2;
  q.max_checks = 200000;
  q.candidates = {{pose(0, 0, 0.08, 0, 0, 0), 0.5, 7},
                  {pose(0.0005, 0, 0.08, 0, 0, 0), 0.55, 8},
                  {pose(0, 0.1, 0, 0, 0, 0), 0.6, 9}};
  const plan::GuidedResult r = plan::plan_guided(setup, q);
  EXPECT_EQ(r.status, plan::PlanStatus::timeout) << r.message;
  std::map<std::size_t, std::string> why;
  for (const auto &k : r.skipped) why[k.index] = k.reason;
  ASSERT_EQ(why.size(), 3u);
  EXPECT_NE(why[7].find("no free pose"), std::string::npos) << why[7];
  EXPECT_NE(why[8].find("of a candidate for which no free pose was found"), std::string::npos)
      << why[8];
  EXPECT_NE(why[9].find("no free pose found by projection"), std::string::npos) << why[9];
}

TEST(GuidedPlanner, ReportsStraightSegmentsAndEscalatingBudgets) {
  const test::SlotWorld world;
  plan::Se3Setup setup(world.options(), world.validity());
  plan::GuidedRequest q = counted(slot_request(world, 7));
  q.split_try_time = 0.005;  // every attempt may sample (the default 0 splits at once)
  const plan::GuidedResult r = plan::plan_guided(setup, q);
  ASSERT_EQ(r.status, plan::PlanStatus::solved) << r.message;
  bool straight = false;
  for (const auto &s : r.segments) straight |= s.planner == "straight edge";
  EXPECT_TRUE(straight);
  // Attempt budgets: 5 ms first, then 5 ms x 2^k after the k-th insertion, at most t_e.
  for (const auto &a : r.attempts) {
    EXPECT_GE(a.budget, 0.005);
    EXPECT_LE(a.budget, 1.0);
  }
  // The paper's rule: every attempt after the first gets t_e.
  plan::GuidedRequest flat = q;
  flat.escalate_budgets = false;
  flat.split_try_time = flat.segment_time;
  plan::Se3Setup setup2(world.options(), world.validity());
  const plan::GuidedResult f = plan::plan_guided(setup2, flat);
  ASSERT_EQ(f.status, plan::PlanStatus::solved) << f.message;
  for (std::size_t i = 1; i < f.attempts.size(); ++i) EXPECT_DOUBLE_EQ(f.attempts[i].budget, 1.0);
}

TEST(GuidedPlanner, SplitsAtOnceWhereACandidateLiesInsideTheFailingSegment) {
  const test::SlotWorld world;
  plan::Se3Setup setup(world.options(), world.validity());
  const plan::GuidedRequest q = counted(slot_request(world, 3));
  ASSERT_EQ(q.split_try_time, 0.0);  // the default
  const plan::GuidedResult r = plan::plan_guided(setup, q);
  expect_valid_path(world, q, r);
  // The first try samples; later attempts either split without sampling (budget 0) or
  // sample a segment that has no unused candidate inside.
  ASSERT_FALSE(r.attempts.empty());
  EXPECT_GT(r.attempts.front().budget, 0);
  int splits = 0;
  for (std::size_t i = 1; i < r.attempts.size(); ++i) {
    const plan::AttemptReport &a = r.attempts[i];
    if (a.budget > 0) continue;
    ++splits;
    // A split attempt only checks the straight edge.
    if (a.solved)
      EXPECT_EQ(a.planner, "straight edge");
    else
      EXPECT_NE(a.outcome.find("candidate lies inside"), std::string::npos) << a.outcome;
  }
  EXPECT_GT(splits, 0);
  // A negative split budget is rejected.
  plan::GuidedRequest bad = q;
  bad.split_try_time = -1e-3;
  EXPECT_THROW(plan::plan_guided(setup, bad), Error);
}

dp_status status_of(plan::Se3Setup &setup, const plan::GuidedRequest &q,
                    std::string *msg = nullptr) {
  try {
    plan::plan_guided(setup, q);
  } catch (const Error &e) {
    if (msg) *msg = e.what();
    return e.status();
  }
  return DP_OK;
}

TEST(GuidedPlanner, RejectsBadRequestsWithSpecificStatuses) {
  const test::SlotWorld world;
  plan::Se3Setup setup(world.options(), world.validity());
  const plan::GuidedRequest good = slot_request(world, 1);
  std::string msg;

  plan::GuidedRequest q = good;
  q.start = pose(0, 0, 0, 0, 0, 0);  // upright in the wall
  EXPECT_EQ(status_of(setup, q, &msg), DP_ERR_IN_COLLISION);
  EXPECT_NE(msg.find("start"), std::string::npos) << msg;
  q = good;
  q.goal = pose(0.5, 0, 0, 0, 0, 0);
  EXPECT_EQ(status_of(setup, q, &msg), DP_ERR_OUT_OF_BOUNDS);
  EXPECT_NE(msg.find("goal"), std::string::npos) << msg;
  for (double bad : {0.0, -1.0}) {
    q = good;
    q.time_limit = bad;
    EXPECT_EQ(status_of(setup, q, &msg), DP_ERR_OUT_OF_RANGE);
    EXPECT_NE(msg.find("time_limit"), std::string::npos) << msg;
    q = good;
    q.segment_time = bad;
    EXPECT_EQ(status_of(setup, q), DP_ERR_OUT_OF_RANGE);
  }
  q = good;
  q.time_limit = std::nan("");
  EXPECT_EQ(status_of(setup, q), DP_ERR_NOT_FINITE);
  q = good;
  q.candidates[3].pose.translation().x() = INFINITY;
  EXPECT_EQ(status_of(setup, q, &msg), DP_ERR_NOT_FINITE);
  EXPECT_NE(msg.find("candidates[3]"), std::string::npos) << msg;
  q = good;
  q.candidates[2].pose.linear() *= 2.0;
  EXPECT_EQ(status_of(setup, q, &msg), DP_ERR_BAD_QUATERNION);
  EXPECT_NE(msg.find("candidates[2]"), std::string::npos) << msg;
  q = good;
  q.candidates[0].time = std::nan("");
  EXPECT_EQ(status_of(setup, q), DP_ERR_NOT_FINITE);
  q = good;
  q.first_try_fraction = 0;
  EXPECT_EQ(status_of(setup, q), DP_ERR_OUT_OF_RANGE);
  q = good;
  q.range = -0.1;
  EXPECT_EQ(status_of(setup, q), DP_ERR_OUT_OF_RANGE);
  q = good;
  q.free_pose.growth = 0.5;
  EXPECT_EQ(status_of(setup, q), DP_ERR_OUT_OF_RANGE);
  // The setup stays usable after every rejection.
  EXPECT_EQ(plan::plan_guided(setup, good).status, plan::PlanStatus::solved);
}

}  // namespace
