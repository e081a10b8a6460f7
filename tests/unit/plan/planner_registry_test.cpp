// Planners by name: the required baselines exist, names are forgiving, unknown names get
// a message that lists the known ones, and every registered planner solves an easy
// problem through the guided loop with a valid path.
#include "plan/planner_registry.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>

#include "core/error.hpp"
#include "path_check.hpp"
#include "plan/dd_rrt_connect.hpp"
#include "plan/guided_planner.hpp"
#include "retry_timing.hpp"
#include "slot_world.hpp"

namespace {

using namespace dp;

TEST(PlannerRegistry, HasTheIssuesBaselines) {
  const auto &names = plan::planner_names();
  EXPECT_EQ(names.front(), "DDRRTConnect");
  for (const char *n : {"RRTConnect", "BiTRRT", "KPIECE1", "LBKPIECE1", "BKPIECE1", "PRM",
                        "LazyPRM", "RRT", "EST", "BiEST", "STRIDE", "SBL", "RRTstar"})
    EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << n;
}

TEST(PlannerRegistry, NamesAreCaseAndPunctuationInsensitive) {
  EXPECT_EQ(plan::canonical_planner_name("dd-rrt-connect"), "DDRRTConnect");
  EXPECT_EQ(plan::canonical_planner_name("DD_RRT_Connect"), "DDRRTConnect");
  EXPECT_EQ(plan::canonical_planner_name("rrtconnect"), "RRTConnect");
  EXPECT_EQ(plan::canonical_planner_name("LazyPRM"), "LazyPRM");
}

TEST(PlannerRegistry, UnknownNameListsTheKnownOnes) {
  try {
    plan::canonical_planner_name("RRTConect");
    FAIL();
  } catch (const Error &e) {
    EXPECT_EQ(e.status(), DP_ERR_UNKNOWN_NAME);
    const std::string m = e.what();
    EXPECT_NE(m.find("'RRTConect'"), std::string::npos) << m;
    EXPECT_NE(m.find("RRTConnect"), std::string::npos) << m;
    EXPECT_NE(m.find("KPIECE1"), std::string::npos) << m;
  }
  // The guided planner rejects it before doing any work.
  const test::SlotWorld world;
  plan::Se3Setup setup(world.options(), world.validity());
  plan::GuidedRequest q;
  q.start = world.start();
  q.goal = world.goal();
  q.planner = "NoSuchPlanner";
  try {
    plan::plan_guided(setup, q);
    FAIL();
  } catch (const Error &e) {
    EXPECT_EQ(e.status(), DP_ERR_UNKNOWN_NAME);
  }
  EXPECT_EQ(setup.validity_calls(), 0u);
}

TEST(PlannerRegistry, DDRRTConnectGetsTheSeed) {
  plan::Se3Setup setup(plan::Se3Options(), [](const Eigen::Isometry3d &) { return true; });
  auto p = plan::make_planner("DDRRTConnect", setup.si(), 77);
  ASSERT_NE(dynamic_cast<plan::DDRRTConnect *>(p.get()), nullptr);
  EXPECT_EQ(p->params().getParam("seed")->getValue(), "77");
}

// A cube in the middle of the box: the straight edge is blocked, the way around is wide.
test::SlotWorld cube_world() {
  test::SlotWorld w;
  w.blocks = {{{-0.05, -0.05, -0.05}, {0.05, 0.05, 0.05}}};
  return w;
}

class EveryPlanner : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryPlanner, SolvesAnEasyProblemWithAValidPath) {
  const test::SlotWorld world = cube_world();
  plan::Se3Options o = world.options();
  o.position_min = {-0.25, -0.25, -0.25};
  o.position_max = {0.25, 0.25, 0.25};
  // Certified by clearance, as the object planner's edges are: the discrete rule at
  // 0.1 mm made batch planners (FMT, BFMT) overrun their limits under sanitizers.
  plan::Se3Setup setup(o, world.validity(), world.clearance_fn());
  plan::GuidedRequest q;
  q.start = test::pose(-0.15, 0, 0, 0, 0, 0);
  q.goal = test::pose(0.15, 0, 0, 0.5, 0, 0);
  q.planner = GetParam();
  q.seed = 1;
  // Batch planners (FMT, BFMT) need ~300k checks here, 3 s under sanitizers on an idle
  // machine; the limit leaves room for a loaded one (the others return in milliseconds).
  q.time_limit = 30.0;
  q.segment_time = 5.0;
  const plan::GuidedResult r = plan::plan_guided(setup, q);
  std::string attempts;
  for (const auto &a : r.attempts)
    attempts += "\n  " + a.planner + " " + std::to_string(a.time) + " s: " + a.outcome;
  ASSERT_EQ(r.status, plan::PlanStatus::solved) << GetParam() << ": " << r.message << attempts;
  EXPECT_EQ(r.planner, GetParam());
  EXPECT_TRUE(r.path.front().isApprox(q.start, 1e-12));
  EXPECT_TRUE(r.path.back().isApprox(q.goal, 1e-12));
  auto valid = [&](const Eigen::Isometry3d &T) { return world.valid(T); };
  EXPECT_EQ(test::recheck(r.path, valid, 0.5e-3, 0.5 * M_PI / 180), "") << GetParam();
  EXPECT_EQ(test::recheck(r.raw_path, valid, 0.5e-3, 0.5 * M_PI / 180), "") << GetParam();
  std::printf("[ measured ] %-16s %.4f s, %zu poses, %llu checks\n", GetParam().c_str(),
              r.total_time, r.path.size(), static_cast<unsigned long long>(r.validity_checks));
}

INSTANTIATE_TEST_SUITE_P(All, EveryPlanner, ::testing::ValuesIn(plan::planner_names()),
                         [](const ::testing::TestParamInfo<std::string> &i) { return i.param; });

}  // namespace

namespace {

// With no way through the wall, every planner must give up by the time limit.
TEST_P(EveryPlanner, EndsWithinTheTimeLimitWhenThereIsNoPath) {
  test::SlotWorld closed;
  const double w = closed.wall_half_thickness;
  closed.blocks = {{{-w, -1, -1}, {w, 1, 1}}};
  // Planning itself stops in time for every planner. SBL and PDST build large grids
  // whose destruction (OMPL's code, after planning) takes about 80 ms here, so for them
  // the bound applies to the time before clean-up.
  const bool slow_cleanup = GetParam() == "SBL" || GetParam() == "PDST";
  const double limit = 0.3;
  // OMPL's FMT and BFMT compute the nearest neighbours of a node's whole neighbourhood
  // (GNAT k-nearest queries, 3/4 of FMT's time here) between two polls of their
  // termination condition: 50-100 ms over on this machine, more under sanitizers. Their
  // bound is the limit itself; every other planner gets 50 ms.
  const bool batch = GetParam() == "FMT" || GetParam() == "BFMT";
  const double bound = batch ? limit : 0.05;
  double before_cleanup = 0;
  const auto overshoots = test::measure_until_within(bound, 3, [&] {
    plan::Se3Setup setup(closed.options(), closed.validity(), closed.clearance_fn());
    plan::GuidedRequest q;
    q.start = closed.start();
    q.goal = closed.goal();
    q.planner = GetParam();
    q.time_limit = limit;
    q.segment_time = limit;
    const auto t0 = std::chrono::steady_clock::now();
    const plan::GuidedResult r = plan::plan_guided(setup, q);
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_TRUE(r.status == plan::PlanStatus::timeout || r.status == plan::PlanStatus::infeasible)
        << plan::to_string(r.status);
    before_cleanup = r.total_time - limit;
    std::printf(
        "[ measured ] %-16s limit 0.3 s, returned after %.4f s (overshoot %+.2f ms, %+.2f ms "
        "before clean-up)\n",
        GetParam().c_str(), t, (t - limit) * 1e3, before_cleanup * 1e3);
    return slow_cleanup ? before_cleanup : t - limit;
  });
  EXPECT_LE(test::best(overshoots), bound) << GetParam();
}

}  // namespace
