// DDRRTConnect as an OMPL planner: declared parameters, solving in our SE(3) setup and
// in plain OMPL setups, validity of every returned edge, determinism, the dynamic
// domain at work, and the termination condition.
#include "plan/dd_rrt_connect.hpp"

#include <gtest/gtest.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/SimpleSetup.h>

#include <chrono>

#include "core/error.hpp"
#include "path_check.hpp"
#include "plan/se3_setup.hpp"
#include "retry_timing.hpp"
#include "slot_world.hpp"

namespace {

using namespace dp;
namespace ob = ompl::base;

struct Outcome {
  ob::PlannerStatus status;
  test::Path path;
  plan::DDRRTConnect::Stats stats;
  double seconds = 0;
};

Outcome solve(plan::Se3Setup &setup, plan::DDRRTConnect &planner, const Eigen::Isometry3d &a,
              const Eigen::Isometry3d &b, double budget) {
  auto pdef = std::make_shared<ob::ProblemDefinition>(setup.si());
  ob::ScopedState<> s(setup.space()), g(setup.space());
  plan::write_pose(a, s.get());
  plan::write_pose(b, g.get());
  pdef->setStartAndGoalStates(s, g);
  planner.setProblemDefinition(pdef);
  planner.setup();
  Outcome r;
  const auto t0 = std::chrono::steady_clock::now();
  r.status = planner.solve(ob::timedPlannerTerminationCondition(budget));
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (r.status == ob::PlannerStatus::EXACT_SOLUTION)
    for (const auto *st :
         pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>()->getStates())
      r.path.push_back(plan::pose_of(st));
  r.stats = planner.stats();
  return r;
}

// The wall-clock budget of a solve that must succeed: a safety net only. Released builds
// solve these in milliseconds; sanitizer builds on a loaded machine took up to 4 s, and
// a budget near that failed correct code.
constexpr double kSafetyBudget = 120.0;

Outcome solve_slot(std::uint64_t seed, double budget = kSafetyBudget) {
  const test::SlotWorld world;
  plan::Se3Setup setup(world.options(), world.validity());
  plan::DDRRTConnect planner(setup.si());
  planner.setSeed(seed);
  planner.setRange(0.05);
  return solve(setup, planner, world.start(), world.demonstration()[19].pose, budget);
}

TEST(DDRRTConnect, DeclaresItsParametersWithRanges) {
  plan::Se3Setup setup(plan::Se3Options(), [](const Eigen::Isometry3d &) { return true; });
  plan::DDRRTConnect p(setup.si());
  const std::vector<std::pair<std::string, std::string>> expected = {
      {"range", "0.:1.:10000."},
      {"domain_radius", "0.:1.:10000."},
      {"goal_bias", "0.:.05:1."},
      {"alpha", "0.:.05:.95"},
      {"seed", "0:1:4294967295"}};
  for (const auto &[name, range] : expected) {
    ASSERT_TRUE(p.params().hasParam(name)) << name;
    EXPECT_EQ(p.params()[name].getRangeSuggestion(), range) << name;
  }
  EXPECT_TRUE(p.params().setParam("goal_bias", "0.2"));
  EXPECT_DOUBLE_EQ(p.getGoalBias(), 0.2);
  EXPECT_TRUE(p.params().setParam("domain_radius", "0.3"));
  EXPECT_DOUBLE_EQ(p.getDomainRadius(), 0.3);
  EXPECT_TRUE(p.params().setParam("seed", "12345678901"));
  EXPECT_EQ(p.getSeed(), 12345678901ul);
  for (const auto &[name, bad] : std::vector<std::pair<std::string, std::string>>{
           {"goal_bias", "1.5"}, {"alpha", "1"}, {"range", "-1"}, {"domain_radius", "-0.1"}}) {
    try {
      p.params().setParam(name, bad);
      FAIL() << name << " = " << bad << " was accepted";
    } catch (const Error &e) {
      EXPECT_EQ(e.status(), DP_ERR_OUT_OF_RANGE) << name;
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    }
  }
  EXPECT_EQ(p.getName(), "DDRRTConnect");
}

TEST(DDRRTConnect, SolvesTheSlotSegmentWithValidEdges) {
  const test::SlotWorld world;
  auto valid = [&](const Eigen::Isometry3d &T) { return world.valid(T); };
  for (std::uint64_t seed = 0; seed < 10; ++seed) {
    const Outcome r = solve_slot(seed);
    ASSERT_EQ(r.status, ob::PlannerStatus::EXACT_SOLUTION) << seed;
    EXPECT_TRUE(r.path.front().isApprox(world.start(), 1e-12));
    EXPECT_TRUE(r.path.back().isApprox(world.demonstration()[19].pose, 1e-12));
    EXPECT_EQ(test::recheck(r.path, valid, 0.5e-3, 0.5 * M_PI / 180), "") << seed;
    // Between checked poses no point of the bar moves more than 0.5 mm + 0.05 m x 0.5 deg
    // < 1 mm, so nowhere on the path can it reach 1 mm into the wall: checked 5 times
    // more densely against the wall shrunk by 1 mm.
    auto shrunk = [&](const Eigen::Isometry3d &T) { return world.valid_with_margin(T, 1e-3); };
    EXPECT_EQ(test::recheck(r.path, shrunk, 0.1e-3, 0.1 * M_PI / 180), "") << seed;
  }
}

TEST(DDRRTConnect, SameSeedSamePathBitForBit) {
  const Outcome a = solve_slot(7), b = solve_slot(7), c = solve_slot(8);
  ASSERT_EQ(a.status, ob::PlannerStatus::EXACT_SOLUTION);
  ASSERT_EQ(c.status, ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_TRUE(test::same_bits(a.path, b.path));
  EXPECT_EQ(a.stats.iterations, b.stats.iterations);
  EXPECT_FALSE(test::same_bits(a.path, c.path));
}

TEST(DDRRTConnect, ClearRestartsTheRandomStream) {
  const test::SlotWorld world;
  plan::Se3Setup setup(world.options(), world.validity());
  plan::DDRRTConnect planner(setup.si());
  planner.setSeed(3);
  planner.setRange(0.05);
  const Outcome a =
      solve(setup, planner, world.start(), world.demonstration()[19].pose, kSafetyBudget);
  planner.clear();
  const Outcome b =
      solve(setup, planner, world.start(), world.demonstration()[19].pose, kSafetyBudget);
  ASSERT_EQ(a.status, ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_TRUE(test::same_bits(a.path, b.path));
}

TEST(DDRRTConnect, DynamicDomainBoundsNodesNearObstacles) {
  const Outcome r = solve_slot(1);
  ASSERT_EQ(r.status, ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_GT(r.stats.bounded_nodes, 0u);
  EXPECT_GT(r.stats.rejected_samples, 0u);
  EXPECT_GT(r.stats.failed_extensions, 0u);
  // In free space no extension fails, so no node gets a finite radius.
  plan::Se3Setup setup(test::SlotWorld().options(), [](const Eigen::Isometry3d &) { return true; });
  plan::DDRRTConnect planner(setup.si());
  const Outcome free = solve(setup, planner, test::pose(-0.1, 0, 0, 0, 0, 0),
                             test::pose(0.1, 0.1, 0, 1, 2, 3), kSafetyBudget);
  ASSERT_EQ(free.status, ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_EQ(free.stats.bounded_nodes, 0u);
  EXPECT_EQ(free.stats.rejected_samples, 0u);
}

TEST(DDRRTConnect, PlannerDataHoldsBothTrees) {
  const test::SlotWorld world;
  plan::Se3Setup setup(world.options(), world.validity());
  plan::DDRRTConnect planner(setup.si());
  planner.setRange(0.05);
  const Outcome r =
      solve(setup, planner, world.start(), world.demonstration()[19].pose, kSafetyBudget);
  ASSERT_EQ(r.status, ob::PlannerStatus::EXACT_SOLUTION);
  ob::PlannerData data(setup.si());
  planner.getPlannerData(data);
  EXPECT_EQ(data.numVertices(), r.stats.start_nodes + r.stats.goal_nodes);
  EXPECT_EQ(data.numStartVertices(), 1u);
  EXPECT_EQ(data.numGoalVertices(), 1u);
}

TEST(DDRRTConnect, HonoursTheTerminationCondition) {
  test::SlotWorld closed;
  const double w = closed.wall_half_thickness;
  closed.blocks = {{{-w, -1, -1}, {w, 1, 1}}};  // no slot: no solution
  const auto overshoots = test::measure_until_within(0.05, 3, [&] {
    plan::Se3Setup setup(closed.options(), closed.validity());
    plan::DDRRTConnect planner(setup.si());
    const Outcome r = solve(setup, planner, closed.start(), closed.goal(), 0.2);
    EXPECT_EQ(r.status, ob::PlannerStatus::TIMEOUT);
    EXPECT_GE(r.seconds, 0.2);
    std::printf("[ measured ] DDRRTConnect 0.2 s termination overshoot: %.2f ms\n",
                (r.seconds - 0.2) * 1e3);
    return r.seconds - 0.2;
  });
  EXPECT_LE(test::best(overshoots), 0.05);
}

// Any OMPL setup: a plain R^2 space with OMPL's own motion validator.
TEST(DDRRTConnect, WorksInAPlainOmplSetup) {
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  space->setBounds(0.0, 1.0);
  ompl::geometric::SimpleSetup ss(space);
  ss.setStateValidityChecker([](const ob::State *s) {
    const auto *v = s->as<ob::RealVectorStateSpace::StateType>()->values;
    return std::hypot(v[0] - 0.5, v[1] - 0.5) > 0.3;  // a disc in the middle
  });
  ob::ScopedState<> a(space), b(space);
  a[0] = 0.1;
  a[1] = 0.1;
  b[0] = 0.9;
  b[1] = 0.9;
  ss.setStartAndGoalStates(a, b);
  auto planner = std::make_shared<plan::DDRRTConnect>(ss.getSpaceInformation());
  planner->setSeed(5);
  ss.setPlanner(planner);
  ASSERT_EQ(ss.solve(kSafetyBudget), ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_TRUE(ss.getSolutionPath().check());
  // And SE(2), a compound space.
  auto se2 = std::make_shared<ob::SE2StateSpace>();
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0);
  bounds.setHigh(1);
  se2->setBounds(bounds);
  ompl::geometric::SimpleSetup ss2(se2);
  ss2.setStateValidityChecker([](const ob::State *s) {
    const auto *p = s->as<ob::SE2StateSpace::StateType>();
    return std::hypot(p->getX() - 0.5, p->getY() - 0.5) > 0.3;
  });
  ob::ScopedState<ob::SE2StateSpace> c(se2), d(se2);
  c->setXY(0.1, 0.1);
  c->setYaw(0);
  d->setXY(0.9, 0.9);
  d->setYaw(2.0);
  ss2.setStartAndGoalStates(c, d);
  ss2.setPlanner(std::make_shared<plan::DDRRTConnect>(ss2.getSpaceInformation()));
  ASSERT_EQ(ss2.solve(kSafetyBudget), ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_TRUE(ss2.getSolutionPath().check());
}

}  // namespace
