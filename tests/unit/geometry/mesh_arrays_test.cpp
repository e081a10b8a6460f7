// Meshes from vertex and index arrays: copies, bounds, and every validation error.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "geometry/mesh.hpp"

namespace {

const double tri_vertices[] = {0, 0, 0, 2, 0, 0, 0, 3, -1};
const uint32_t tri_indices[] = {0, 1, 2};

dp_status status_of(const double *v, size_t nv, const uint32_t *idx, size_t nt,
                    std::string *msg = nullptr) {
  try {
    dp::mesh_from_arrays(v, nv, idx, nt);
    return DP_OK;
  } catch (const dp::Error &e) {
    if (msg) *msg = e.what();
    return e.status();
  }
}

TEST(MeshArrays, CopiesAndBounds) {
  const dp::Mesh m = dp::mesh_from_arrays(tri_vertices, 3, tri_indices, 1);
  ASSERT_EQ(m.vertices.size(), 3u);
  ASSERT_EQ(m.triangles.size(), 1u);
  EXPECT_EQ(m.vertices[2], Eigen::Vector3d(0, 3, -1));
  EXPECT_EQ(m.min, Eigen::Vector3d(0, 0, -1));
  EXPECT_EQ(m.max, Eigen::Vector3d(2, 3, 0));
  EXPECT_EQ(m.dropped_primitives, 0u);
}

TEST(MeshArrays, UnusedVerticesCountInBounds) {
  const double v[] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 5, 5, 5};
  const dp::Mesh m = dp::mesh_from_arrays(v, 4, tri_indices, 1);
  EXPECT_EQ(m.max, Eigen::Vector3d(5, 5, 5));
}

TEST(MeshArrays, Errors) {
  std::string msg;
  EXPECT_EQ(status_of(tri_vertices, 3, tri_indices, 0, &msg), DP_ERR_BAD_MESH);
  EXPECT_NE(msg.find("n_triangles is 0"), std::string::npos) << msg;

  const uint32_t out_of_range[] = {0, 1, 3};
  EXPECT_EQ(status_of(tri_vertices, 3, out_of_range, 1, &msg), DP_ERR_BAD_MESH);
  EXPECT_NE(msg.find("indices[2]"), std::string::npos) << msg;

  const uint32_t huge[] = {0, 4000000000u, 1};
  EXPECT_EQ(status_of(tri_vertices, 3, huge, 1, &msg), DP_ERR_BAD_MESH);
  EXPECT_NE(msg.find("indices[1]"), std::string::npos) << msg;

  for (double bad : {double(NAN), double(INFINITY), -double(INFINITY)}) {
    double v[9];
    std::copy(tri_vertices, tri_vertices + 9, v);
    v[7] = bad;
    EXPECT_EQ(status_of(v, 3, tri_indices, 1, &msg), DP_ERR_BAD_MESH);
    EXPECT_NE(msg.find("vertices[2]"), std::string::npos) << msg;
  }
  // Even an unused vertex must be finite: bounds include it.
  const double v4[] = {0, 0, 0, 1, 0, 0, 0, 1, 0, NAN, 0, 0};
  EXPECT_EQ(status_of(v4, 4, tri_indices, 1, &msg), DP_ERR_BAD_MESH);
  EXPECT_NE(msg.find("vertices[3]"), std::string::npos) << msg;

  EXPECT_EQ(status_of(tri_vertices, 3, tri_indices, SIZE_MAX, &msg), DP_ERR_BAD_MESH);
  EXPECT_EQ(status_of(tri_vertices, size_t(1) << 33, tri_indices, 1, &msg), DP_ERR_BAD_MESH);
}

TEST(MeshArrays, DegenerateTrianglesAreKept) {
  // A zero-area triangle is still geometry (an edge); FCL handles it.
  const double v[] = {0, 0, 0, 1, 0, 0, 2, 0, 0};
  const dp::Mesh m = dp::mesh_from_arrays(v, 3, tri_indices, 1);
  EXPECT_EQ(m.triangles.size(), 1u);
}

}  // namespace
