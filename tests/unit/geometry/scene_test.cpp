// The scene model: edits, commit rules, validation of start and goal.
#include "geometry/scene.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"

namespace {

using dp::Isometry;

std::shared_ptr<const dp::Mesh> unit_cube() {
  // [-0.5, 0.5]^3 as 12 triangles.
  std::vector<double> v;
  for (int i = 0; i < 8; ++i)
    for (int k = 0; k < 3; ++k) v.push_back(((i >> k) & 1) - 0.5);
  const uint32_t q[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                            {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
  std::vector<uint32_t> idx;
  for (const auto &f : q) idx.insert(idx.end(), {f[0], f[1], f[2], f[0], f[2], f[3]});
  return std::make_shared<const dp::Mesh>(dp::mesh_from_arrays(v.data(), 8, idx.data(), 12));
}

Isometry at(double x, double y = 0, double z = 0) {
  Isometry T = Isometry::Identity();
  T.translation() = Eigen::Vector3d(x, y, z);
  return T;
}

template <class F>
dp_status status_of(F &&f, std::string *msg = nullptr) {
  try {
    f();
    return DP_OK;
  } catch (const dp::Error &e) {
    if (msg) *msg = e.what();
    return e.status();
  }
}

dp::Scene complete_scene() {
  dp::Scene s;
  s.add_obstacle("table", unit_cube(), at(0));
  s.add_obstacle("post", unit_cube(), at(3));
  s.set_object("peg", unit_cube(), Isometry::Identity());
  s.set_start(at(0, 0, 2));
  s.set_goal(at(1.5, 0, 0));
  s.set_bounds({-5, -5, -5}, {5, 5, 5});
  return s;
}

TEST(Scene, CommitNeedsEverythingAndNamesWhatIsMissing) {
  dp::Scene s;
  std::string msg;
  EXPECT_EQ(status_of([&] { s.commit(); }, &msg), DP_ERR_INVALID_STATE);
  EXPECT_NE(msg.find("object, start, goal, bounds"), std::string::npos) << msg;
  s.set_object("peg", unit_cube(), Isometry::Identity());
  s.set_start(at(0));
  EXPECT_EQ(status_of([&] { s.commit(); }, &msg), DP_ERR_INVALID_STATE);
  EXPECT_NE(msg.find("no goal, bounds"), std::string::npos) << msg;
  EXPECT_FALSE(s.committed());
  // A failed commit leaves the scene editable.
  s.set_goal(at(1));
  s.set_bounds({-1, -1, -1}, {1, 1, 1});
  s.commit();  // no obstacles is allowed
  EXPECT_TRUE(s.committed());
  EXPECT_EQ(s.world().obstacle_count(), 0u);
}

TEST(Scene, CommittedSceneRefusesEdits) {
  dp::Scene s = complete_scene();
  EXPECT_EQ(status_of([&] { s.world(); }), DP_ERR_INVALID_STATE);
  EXPECT_EQ(status_of([&] { s.validate(); }), DP_ERR_INVALID_STATE);
  s.commit();
  EXPECT_EQ(status_of([&] { s.commit(); }), DP_ERR_INVALID_STATE);
  EXPECT_EQ(status_of([&] { s.add_obstacle("x", unit_cube(), at(0)); }), DP_ERR_INVALID_STATE);
  EXPECT_EQ(status_of([&] { s.set_object("x", unit_cube(), at(0)); }), DP_ERR_INVALID_STATE);
  EXPECT_EQ(status_of([&] { s.set_start(at(0)); }), DP_ERR_INVALID_STATE);
  EXPECT_EQ(status_of([&] { s.set_goal(at(0)); }), DP_ERR_INVALID_STATE);
  EXPECT_EQ(status_of([&] { s.set_bounds({0, 0, 0}, {1, 1, 1}); }), DP_ERR_INVALID_STATE);
  EXPECT_EQ(s.obstacles().size(), 2u);
}

TEST(Scene, Names) {
  dp::Scene s;
  std::string msg;
  s.add_obstacle(std::string(63, 'a'), unit_cube(), at(0));
  EXPECT_EQ(status_of([&] { s.add_obstacle(std::string(64, 'b'), unit_cube(), at(0)); }, &msg),
            DP_ERR_INVALID_ARGUMENT);
  EXPECT_NE(msg.find("1..63"), std::string::npos);
  EXPECT_EQ(status_of([&] { s.add_obstacle("", unit_cube(), at(0)); }), DP_ERR_INVALID_ARGUMENT);
  EXPECT_EQ(status_of([&] { s.add_obstacle("a\nb", unit_cube(), at(0)); }),
            DP_ERR_INVALID_ARGUMENT);
  s.add_obstacle("G", unit_cube(), at(0));
  EXPECT_EQ(status_of([&] { s.add_obstacle("G", unit_cube(), at(1)); }, &msg),
            DP_ERR_INVALID_ARGUMENT);
  EXPECT_NE(msg.find("'G' already exists"), std::string::npos);
  EXPECT_EQ(status_of([&] { s.set_object("", unit_cube(), at(0)); }), DP_ERR_INVALID_ARGUMENT);
  EXPECT_EQ(s.obstacles().size(), 2u);  // failures changed nothing
}

TEST(Scene, Bounds) {
  dp::Scene s;
  std::string msg;
  EXPECT_EQ(status_of([&] { s.set_bounds({0, 0, 0}, {1, 0, 1}); }, &msg), DP_ERR_OUT_OF_RANGE);
  EXPECT_NE(msg.find("bounds on y"), std::string::npos) << msg;
  EXPECT_EQ(status_of([&] { s.set_bounds({0, 0, 2}, {1, 1, 1}); }, &msg), DP_ERR_OUT_OF_RANGE);
  EXPECT_NE(msg.find("bounds on z"), std::string::npos) << msg;
  EXPECT_EQ(status_of([&] { s.set_bounds({0, NAN, 0}, {1, 1, 1}); }), DP_ERR_NOT_FINITE);
  EXPECT_FALSE(s.bounds().has_value());
}

TEST(Scene, ValidateStartAndGoal) {
  {
    dp::Scene s = complete_scene();
    s.commit();
    EXPECT_EQ(status_of([&] { s.validate(); }), DP_OK);
  }
  struct Case {
    Isometry start, goal;
    dp_status status;
    std::string part;
  };
  const Case cases[] = {
      {at(0, 0, 6), at(1.5), DP_ERR_OUT_OF_BOUNDS,
       "start pose at (0, 0, 6) is outside the bounds: z = 6 is above the maximum 5"},
      {at(0, 0, 2), at(-5.5), DP_ERR_OUT_OF_BOUNDS,
       "goal pose at (-5.5, 0, 0) is outside the bounds: x = -5.5 is below the minimum -5"},
      {at(0.2, 0, 0.5), at(1.5), DP_ERR_IN_COLLISION,
       "start pose at (0.2, 0, 0.5): object 'peg' collides with obstacle 'table'"},
      {at(0, 0, 2), at(2.5), DP_ERR_IN_COLLISION,
       "goal pose at (2.5, 0, 0): object 'peg' collides with obstacle 'post'"},
      {at(0, 0, 5), at(-5), DP_OK, ""},  // on the bounds is inside
  };
  for (const Case &c : cases) {
    SCOPED_TRACE(c.part);
    dp::Scene s = complete_scene();
    s.set_start(c.start);
    s.set_goal(c.goal);
    s.commit();
    std::string msg;
    EXPECT_EQ(status_of([&] { s.validate(); }, &msg), c.status);
    EXPECT_NE(msg.find(c.part), std::string::npos) << msg;
  }
}

}  // namespace
