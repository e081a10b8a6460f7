// Candidate choice and subdivision order of object planning, and the part radius, on
// the project's L insertion scene and demonstration.
#include "plan/object_planning.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "core/error.hpp"
#include "demo/ranking.hpp"
#include "io/pose_csv.hpp"
#include "io/scene_json.hpp"

namespace {

using namespace dp;

std::string scene_file(const std::string &file) {
  return std::string(DEMOPLAN_SOURCE_DIR) + "/examples/scenes/l_insertion/" + file;
}

TEST(ObjectPlanning, SubdivisionOrderVisitsEveryIndexOnceMiddleFirst) {
  for (std::size_t n : {1u, 2u, 3u, 7u, 262u, 1000u}) {
    const std::vector<std::size_t> taken =
        n >= 100 ? std::vector<std::size_t>{0, 5} : std::vector<std::size_t>{};
    const auto order = plan::subdivision_order(n, taken);
    std::set<std::size_t> all(order.begin(), order.end());
    all.insert(taken.begin(), taken.end());
    EXPECT_EQ(all.size(), n) << n;
    EXPECT_EQ(order.size() + taken.size(), n) << n;  // no duplicates
    if (n >= 7) {
      EXPECT_NEAR(static_cast<double>(order[0]), (n - 1) / 2.0, 0.51);
      EXPECT_NEAR(static_cast<double>(order[1]), (n - 1) / 4.0, 0.51);
      EXPECT_NEAR(static_cast<double>(order[2]), 3 * (n - 1) / 4.0, 0.51);
    }
  }
}

TEST(ObjectPlanning, CandidatesAreRankedAndSeparatedInTime) {
  const Demo demo = load_pose_csv(scene_file("demo.csv"));
  dp_rank_def rank;
  dp_rank_def_init(&rank);
  rank.fit = DP_FIT_SPLINE;
  int coordinate = 0;
  const auto c = plan::choose_candidates(demo, rank, 6, 0.2, &coordinate);
  EXPECT_EQ(coordinate, DP_COORD_PITCH);
  ASSERT_EQ(c.size(), 6u);
  const Ranking r = rank_demo(demo, rank);
  EXPECT_EQ(c[0], r.keyposes[0].index);  // the best pose is always taken
  for (std::size_t i = 0; i < c.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      EXPECT_GE(std::fabs(demo.times[c[i]] - demo.times[c[j]]), 0.2 - 1e-12);
  // In rank order: each kept pose ranks after the previous one.
  auto rank_of = [&](std::size_t index) {
    for (std::size_t k = 0; k < r.keyposes.size(); ++k)
      if (r.keyposes[k].index == index) return k;
    return r.keyposes.size();
  };
  for (std::size_t i = 1; i < c.size(); ++i) EXPECT_LT(rank_of(c[i - 1]), rank_of(c[i]));
  // No separation: the top ranks as they are.
  const auto top = plan::choose_candidates(demo, rank, 4, 0.0);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(top[i], r.keyposes[i].index);
}

TEST(ObjectPlanning, PartRadiusIsTheFarthestVertexOfL) {
  const auto scene = load_scene_json(scene_file("scene.json"));
  // L's leg top corner (-50, +-10, 50) mm is its farthest point from its frame origin.
  // STL stores floats: 1e-6 m covers their rounding.
  EXPECT_NEAR(plan::part_radius(*scene->object()), std::sqrt(0.05 * 0.05 * 2 + 0.01 * 0.01), 1e-6);
}

TEST(ObjectPlanning, RejectsADemonstrationOutsideTheScene) {
  const auto scene = load_scene_json(scene_file("scene.json"));
  Demo demo = load_pose_csv(scene_file("demo.csv"));
  for (std::size_t i = 0; i < demo.size(); ++i) demo.poses7[7 * i] += 10.0;  // 10 m away
  plan::ObjectPlanOptions o;
  try {
    plan::plan_object(*scene, &demo, o);
    FAIL() << "no error";
  } catch (const Error &e) {
    EXPECT_EQ(e.status(), DP_ERR_OUT_OF_BOUNDS);
    EXPECT_NE(std::string(e.what()).find("demo"), std::string::npos) << e.what();
  }
}

}  // namespace
