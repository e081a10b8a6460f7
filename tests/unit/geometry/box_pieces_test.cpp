// Box decomposition of meshes, and the box-box collision path agreeing with the triangle
// path (with its containment test) on the project's box-built scenes.
#include "geometry/box_pieces.hpp"

#include <gtest/gtest.h>

#include <random>

#include "core/pose.hpp"
#include "geometry/collision_world.hpp"
#include "geometry/mesh_files.hpp"

namespace {

using dp::Isometry;

struct BoxSpec {
  Isometry pose;         // mesh_T_box (centre)
  Eigen::Vector3d half;  // half extents
};

Isometry at(double x, double y, double z, double roll = 0, double pitch = 0, double yaw = 0) {
  Isometry T = Isometry::Identity();
  T.linear() = dp::rpy_to_matrix(roll, pitch, yaw);
  T.translation() = Eigen::Vector3d(x, y, z);
  return T;
}

// One mesh of the given boxes, every triangle with its own corners (as STL stores them).
dp::Mesh boxes_mesh(const std::vector<BoxSpec> &boxes) {
  std::vector<double> v;
  std::vector<uint32_t> idx;
  for (const BoxSpec &s : boxes) {
    const testfiles::Box b = testfiles::make_box(2 * s.half.x(), 2 * s.half.y(), 2 * s.half.z());
    for (const auto &t : b.triangles)
      for (uint32_t i : t) {
        idx.push_back(static_cast<uint32_t>(v.size() / 3));
        const Eigen::Vector3d x = s.pose * (b.corners[i] - s.half);
        v.insert(v.end(), {x.x(), x.y(), x.z()});
      }
  }
  return dp::mesh_from_arrays(v.data(), v.size() / 3, idx.data(), idx.size() / 3);
}

// Whether a piece is the box of a spec: same centre, extents matched to axes up to sign.
void expect_same_box(const dp::BoxPiece &p, const BoxSpec &s) {
  EXPECT_NEAR((p.pose.translation() - s.pose.translation()).norm(), 0, 1e-12);
  for (int i = 0; i < 3; ++i) {
    // Axis i of the piece is parallel to some axis j of the spec, with the same extent.
    bool matched = false;
    for (int j = 0; j < 3; ++j)
      if (std::abs(std::abs(p.pose.linear().col(i).dot(s.pose.linear().col(j))) - 1) < 1e-12) {
        EXPECT_NEAR(p.half[i], s.half[j], 1e-12);
        matched = true;
      }
    EXPECT_TRUE(matched) << "axis " << i;
  }
  EXPECT_NEAR(p.pose.linear().determinant(), 1, 1e-12);
}

TEST(BoxPieces, OneAxisAlignedBox) {
  const BoxSpec s{at(1, 2, 3), {0.5, 1, 1.5}};
  const auto pieces = dp::decompose_into_boxes(boxes_mesh({s}));
  ASSERT_TRUE(pieces.has_value());
  ASSERT_EQ(pieces->size(), 1u);
  expect_same_box(pieces->front(), s);
}

TEST(BoxPieces, RotatedBoxesTouchingAtFacesEdgesAndCornersStayApart) {
  const Isometry R = at(0.3, -0.2, 0.1, 0.4, -0.7, 1.1);
  // A foot and a leg standing on its end (they share a face patch and two corners), a
  // block touching the foot along an edge, one touching at a corner only, and one that
  // overlaps the foot.
  const std::vector<BoxSpec> specs = {{R * at(0, 0, 0), {0.05, 0.01, 0.0025}},
                                      {R * at(-0.045, 0, 0.0125), {0.005, 0.01, 0.01}},
                                      {R * at(0.06, 0.02, 0), {0.01, 0.01, 0.0025}},
                                      {R * at(0.06, -0.02, 0.005), {0.01, 0.01, 0.0025}},
                                      {R * at(0.02, 0, 0.002), {0.01, 0.005, 0.002}}};
  const auto pieces = dp::decompose_into_boxes(boxes_mesh(specs));
  ASSERT_TRUE(pieces.has_value());
  ASSERT_EQ(pieces->size(), specs.size());
  for (size_t i = 0; i < specs.size(); ++i) {
    SCOPED_TRACE(i);
    expect_same_box((*pieces)[i], specs[i]);
  }
}

TEST(BoxPieces, AnythingButBoxesFallsBackToTriangles) {
  const dp::Mesh box = boxes_mesh({{at(0, 0, 0), {1, 1, 1}}});
  auto changed = [&](auto edit) {
    dp::Mesh m = box;
    edit(m);
    dp::finish_mesh(m, "test mesh");
    return dp::decompose_into_boxes(m);
  };
  // A frustum: one corner moved along x (faces no longer on three axes).
  EXPECT_FALSE(changed([](dp::Mesh &m) {
    for (auto &v : m.vertices)
      if (v.isApprox(Eigen::Vector3d(1, 1, 1))) v.x() = 1.5;
  }));
  // An open box: one triangle missing.
  EXPECT_FALSE(changed([](dp::Mesh &m) { m.triangles.pop_back(); }));
  // A flat box (zero height) is a sheet, not a solid.
  EXPECT_FALSE(dp::decompose_into_boxes(boxes_mesh({{at(0, 0, 0), {1, 1, 0}}})));
  // One box among other shapes is not enough: the whole mesh falls back.
  EXPECT_FALSE(changed([](dp::Mesh &m) {
    const size_t n = m.vertices.size();
    m.vertices.insert(m.vertices.end(), {{5, 0, 0}, {6, 0, 0}, {5, 1, 0}, {5, 0, 1}});
    const uint32_t a = static_cast<uint32_t>(n);
    m.triangles.insert(
        m.triangles.end(),
        {{a, a + 2, a + 1}, {a, a + 1, a + 3}, {a, a + 3, a + 2}, {a + 1, a + 2, a + 3}});
  }));
  // A face split into four triangles around a centre vertex.
  EXPECT_FALSE(changed([](dp::Mesh &m) {
    // Replace the two triangles of the +z face (the corners with z = 1) by a fan.
    std::vector<std::array<uint32_t, 3>> kept;
    std::vector<uint32_t> top;
    for (const auto &t : m.triangles) {
      const bool up =
          m.vertices[t[0]].z() > 0.5 && m.vertices[t[1]].z() > 0.5 && m.vertices[t[2]].z() > 0.5;
      if (!up) kept.push_back(t);
    }
    m.triangles = kept;
    const Eigen::Vector3d c[4] = {{-1, -1, 1}, {1, -1, 1}, {1, 1, 1}, {-1, 1, 1}};
    const uint32_t mid = static_cast<uint32_t>(m.vertices.size());
    m.vertices.push_back({0, 0, 1});
    for (int i = 0; i < 4; ++i) {
      m.vertices.push_back(c[i]);
      m.vertices.push_back(c[(i + 1) % 4]);
      const uint32_t a = static_cast<uint32_t>(m.vertices.size()) - 2;
      m.triangles.push_back({mid, a, a + 1});
    }
  }));
}

// The path the world takes must not change answers: on random poses around the project's
// L insertion and tenon insertion scenes (all boxes), box-box equals triangle-triangle.
void expect_same_answers(const std::string &scene_dir, const std::vector<std::string> &obstacles,
                         const std::string &object, const Eigen::Vector3d &lo,
                         const Eigen::Vector3d &hi,
                         const Isometry &mesh_pose = Isometry::Identity()) {
  const std::string dir = std::string(DEMOPLAN_SOURCE_DIR) + "/examples/scenes/" + scene_dir + "/";
  std::vector<dp::WorldObstacle> world;
  for (const std::string &name : obstacles) {
    auto mesh = std::make_shared<const dp::Mesh>(dp::load_mesh(dir + name, 1.0, 0));
    ASSERT_TRUE(dp::decompose_into_boxes(*mesh).has_value()) << name;
    world.push_back({name, mesh, Isometry::Identity()});
  }
  auto part = std::make_shared<const dp::Mesh>(dp::load_mesh(dir + object, 1.0, 0));
  ASSERT_TRUE(dp::decompose_into_boxes(*part).has_value()) << object;
  const dp::CollisionWorld boxes(world, part, mesh_pose, true);
  const dp::CollisionWorld triangles(world, part, mesh_pose, false);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  int colliding = 0;
  const int n = 4000;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d p = lo + (hi - lo).cwiseProduct(Eigen::Vector3d(u(rng), u(rng), u(rng)));
    // Mostly small tilts, as in an insertion, and some large ones.
    const double s = i % 4 == 0 ? 3.0 : 0.3;
    const Isometry T =
        at(p.x(), p.y(), p.z(), s * (u(rng) - 0.5), s * (u(rng) - 0.5), s * (u(rng) - 0.5));
    const int a = boxes.first_collision(T), b = triangles.first_collision(T);
    ASSERT_EQ(a >= 0, b >= 0) << "pose " << i << " at " << p.transpose();
    colliding += a >= 0;
    // The clearance bound of both paths lies between distance / (1 + rel_err) and the
    // exact distance (which certified edge checks rely on).
    if (i % 8 == 0) {
      const double exact = triangles.distance(T).distance;
      for (const dp::CollisionWorld *w : {&boxes, &triangles}) {
        const double c = w->clearance(T);
        ASSERT_LE(c, exact + 1e-9) << "pose " << i;
        ASSERT_GE(c, exact / (1 + dp::CollisionWorld::kClearanceRelErr) - 1e-7) << "pose " << i;
      }
    }
  }
  // Both outcomes well represented, or the comparison means little.
  EXPECT_GT(colliding, n / 10);
  EXPECT_LT(colliding, 9 * n / 10);
}

TEST(BoxPieces, BoxPathAgreesWithTrianglesOnTheLInsertion) {
  expect_same_answers("l_insertion", {"G.stl"}, "L.stl", {-0.02, -0.012, -0.004},
                      {0.13, 0.012, 0.03});
}

TEST(BoxPieces, BoxPathAgreesWithTrianglesWithAMeshPose) {
  // The part's mesh placed in its frame by a rotation and a shift: the box path used to
  // apply the mesh pose twice.
  Isometry mesh_pose = at(0.004, -0.002, 0.003, 0.05, -0.1, 0.2);
  expect_same_answers("l_insertion", {"G.stl"}, "L.stl", {-0.02, -0.012, -0.004},
                      {0.13, 0.012, 0.03}, mesh_pose);
}

TEST(BoxPieces, BoxPathAgreesWithTrianglesOnTheTenonInsertion) {
  expect_same_answers("tenon_insertion",
                      {"base.stl", "mortise_a.stl", "mortise_b.stl", "backstop.stl"}, "tenon.stl",
                      {-0.05, -0.05, -0.01}, {0.15, 0.05, 0.08});
}

}  // namespace
