// Path post-processing: shorter paths whose every edge is still valid (re-checked
// independently), exact endpoints, determinism, and the fall-back to the input.
#include "plan/path_postprocess.hpp"

#include <gtest/gtest.h>

#include "path_check.hpp"
#include "slot_world.hpp"

namespace {

using namespace dp;
using dp::test::pose;

dp::StopCheck never() { return dp::StopCheck(dp::SteadyClock::now() + std::chrono::hours(1), {}); }

// Around the cube obstacle of the registry test, with detours.
test::SlotWorld cube_world() {
  test::SlotWorld w;
  w.blocks = {{{-0.05, -0.05, -0.05}, {0.05, 0.05, 0.05}}};
  return w;
}

plan::Path detour() {
  return {pose(-0.15, 0, 0, 0, 0, 0),
          pose(-0.15, 0.12, 0.05, 0.5, 0, 0),
          pose(-0.05, 0.13, -0.08, 1.0, 0.5, 0),
          pose(0.02, 0.12, 0.1, 0.2, 0.2, 0.3),
          pose(0.1, 0.12, 0.0, 0, 1.0, 0),
          pose(0.15, 0.0, -0.02, 0, 0, 0.4)};
}

TEST(PathPostprocess, ValidatePathFindsTheBadEdge) {
  const test::SlotWorld world = cube_world();
  plan::Se3Setup setup(world.options(), world.validity());
  plan::Path p = detour();
  bool complete = false;
  EXPECT_TRUE(plan::validate_path(setup, p, never(), &complete));
  EXPECT_TRUE(complete);
  p.insert(p.begin() + 1, pose(0.15, 0, 0, 0, 0, 0));  // straight through the cube
  std::size_t bad = 99;
  EXPECT_FALSE(plan::validate_path(setup, p, never(), &complete, &bad));
  EXPECT_TRUE(complete);
  EXPECT_EQ(bad, 0u);
}

TEST(PathPostprocess, ShortensWithValidEdgesAndExactEnds) {
  const test::SlotWorld world = cube_world();
  plan::Se3Setup setup(world.options(), world.validity());
  const plan::Path raw = detour();
  auto valid = [&](const Eigen::Isometry3d &T) { return world.valid(T); };
  ASSERT_EQ(test::recheck(raw, valid, 0.5e-3, 0.5 * M_PI / 180), "");
  const plan::PostprocessResult r = plan::postprocess_path(setup, raw, 5, never());
  ASSERT_TRUE(r.simplified) << r.note;
  EXPECT_LT(r.length_after, 0.9 * r.length_before);
  EXPECT_NEAR(r.length_after, plan::path_length(setup, r.path), 1e-12);
  EXPECT_TRUE(test::same_bits({r.path.front()}, {raw.front()}));
  EXPECT_TRUE(test::same_bits({r.path.back()}, {raw.back()}));
  EXPECT_EQ(test::recheck(r.path, valid, 0.5e-3, 0.5 * M_PI / 180), "");
  // Same seed, same result; another seed, another shortcut sequence.
  const plan::PostprocessResult again = plan::postprocess_path(setup, raw, 5, never());
  EXPECT_TRUE(test::same_bits(r.path, again.path));
}

TEST(PathPostprocess, KeepsTheSlotPathValid) {
  const test::SlotWorld world;
  plan::Se3Setup setup(world.options(), world.validity());
  // The demonstration itself is a valid path through the slot (start, demo, goal).
  plan::Path raw = {world.start()};
  for (const auto &c : world.demonstration()) raw.push_back(c.pose);
  raw.push_back(world.goal());
  auto valid = [&](const Eigen::Isometry3d &T) { return world.valid(T); };
  ASSERT_EQ(test::recheck(raw, valid, 0.5e-3, 0.5 * M_PI / 180), "");
  const plan::PostprocessResult r = plan::postprocess_path(setup, raw, 1, never());
  ASSERT_TRUE(r.simplified) << r.note;
  EXPECT_LE(r.length_after, r.length_before + 1e-12);
  EXPECT_LT(r.path.size(), raw.size());
  EXPECT_EQ(test::recheck(r.path, valid, 0.5e-3, 0.5 * M_PI / 180), "");
}

TEST(PathPostprocess, ReturnsTheInputWhenTimeIsUp) {
  const test::SlotWorld world = cube_world();
  plan::Se3Setup setup(world.options(), world.validity());
  const plan::Path raw = detour();
  const dp::StopCheck expired(dp::SteadyClock::now(), {});
  const plan::PostprocessResult r = plan::postprocess_path(setup, raw, 5, expired);
  EXPECT_FALSE(r.simplified);
  EXPECT_FALSE(r.note.empty());
  EXPECT_TRUE(test::same_bits(r.path, raw));
}

}  // namespace
