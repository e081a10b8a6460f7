// The point-in-solid cache against the exact ray test: the same answer everywhere, on CAD
// shells with holes and slanted faces, including points on and next to the surface.
#include "geometry/inside_grid.hpp"

#include <gtest/gtest.h>

#include <random>

#include "core/pose.hpp"
#include "geometry/solid.hpp"

namespace {

std::shared_ptr<const dp::Mesh> scene_mesh(const std::string &scene, const std::string &file) {
  const std::string path =
      std::string(DEMOPLAN_SOURCE_DIR) + "/examples/scenes/" + scene + "/" + file;
  return std::make_shared<const dp::Mesh>(dp::load_mesh(path, 1.0, 0));
}

// The mesh turned by an arbitrary rotation: every face slanted to the grid.
std::shared_ptr<const dp::Mesh> turned(const dp::Mesh &m) {
  const Eigen::Matrix3d R = dp::rpy_to_matrix(0.3, -0.7, 1.1);
  dp::Mesh out = m;
  for (auto &v : out.vertices) v = R * v;
  dp::finish_mesh(out, "turned");
  return std::make_shared<const dp::Mesh>(std::move(out));
}

// Disagreements with the exact test over random points in (and a little around) the box,
// twice each: the second query of a cell reads the cached answer.
int disagreements(const std::shared_ptr<const dp::Mesh> &mesh, int n, std::uint64_t seed) {
  const dp::InsideGrid grid(mesh);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-0.1, 1.1);
  int wrong = 0;
  for (int pass = 0; pass < 2; ++pass) {
    std::mt19937_64 r = rng;
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector3d f(u(r), u(r), u(r));
      const Eigen::Vector3d p = mesh->min + f.cwiseProduct(mesh->max - mesh->min);
      wrong += grid.inside(p) != dp::point_inside_closed_mesh(*mesh, p);
    }
  }
  return wrong;
}

TEST(InsideGrid, AgreesWithTheExactTestOnCadShells) {
  for (const auto &[scene, file] :
       {std::pair<std::string, std::string>{"tenon_rolled", "mortise_a.stl"},
        {"tenon_rolled", "mortise_b.stl"},
        {"tenon_rolled", "base.stl"},
        {"twisted_puzzle", "key.stl"},
        {"twisted_puzzle", "plate.stl"}}) {
    const auto mesh = scene_mesh(scene, file);
    ASSERT_TRUE(dp::mesh_is_closed(*mesh)) << file;
    EXPECT_EQ(disagreements(mesh, 20000, 1), 0) << scene << "/" << file;
    EXPECT_EQ(disagreements(turned(*mesh), 20000, 2), 0) << scene << "/" << file << " turned";
  }
}

TEST(InsideGrid, PointsOnTheSurfaceAndAHairAwayUseTheExactTest) {
  const auto mesh = scene_mesh("tenon_rolled", "mortise_a.stl");
  const dp::InsideGrid grid(mesh);
  // The board's through-mortise: y -5.35 .. 5.35 mm, z 24.65 .. 35.35 mm, x -3 .. 0.
  for (const double dy : {-1e-7, 0.0, 1e-7}) {
    const Eigen::Vector3d p(-1.5e-3, 5.35e-3 + dy, 30e-3);
    EXPECT_EQ(grid.inside(p), dp::point_inside_closed_mesh(*mesh, p)) << dy;
  }
  EXPECT_FALSE(grid.inside({-1.5e-3, 0, 30e-3}));  // in the hole
  EXPECT_TRUE(grid.inside({-1.5e-3, 0, 10e-3}));   // in the board below it
  EXPECT_FALSE(grid.inside({1, 1, 1}));            // far outside the box
  EXPECT_FALSE(grid.inside({std::nan(""), 0, 0}));
  const Eigen::Vector3i n = grid.cells();
  EXPECT_GT(n.minCoeff(), 0);
  // Only cells near faces are marked: most of the board's and the hole's volume is not.
  EXPECT_LT(grid.surface_cells(), static_cast<std::size_t>(n.x()) * n.y() * n.z());
  EXPECT_GT(grid.surface_cells(), 0u);
}

}  // namespace
