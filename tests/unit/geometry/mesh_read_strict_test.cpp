// The own STL, OBJ and PLY readers on what assimp cannot be asked about: counts forged
// past the file's end (rejected before anything is allocated for them), indices out of
// range, non-finite coordinates, malformed lines named by number, the call's time limit
// and cancel, and the forms only they define (vertex joining, fan triangulation).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <functional>

#include "core/deadline.hpp"
#include "core/error.hpp"
#include "geometry/mesh.hpp"
#include "geometry/mesh_files.hpp"

using namespace testfiles;

namespace {

class OwnReaders : public ::testing::Test {
 protected:
  TempDir dir{"own_readers"};
  std::string put(const std::string &name, const std::string &bytes) {
    write_file(dir.path(name), bytes);
    return dir.path(name);
  }
  // The status of loading `bytes` as `name`, with the message in *message.
  dp_status status(const std::string &name, const std::string &bytes, std::string *message,
                   dp::CallLimits *limits = nullptr) {
    try {
      dp::load_mesh(put(name, bytes), 1.0, DP_UP_AXIS_KEEP, limits);
      *message = "";
      return DP_OK;
    } catch (const dp::Error &e) {
      *message = e.what();
      return e.status();
    }
  }
  void expect_error(const std::string &name, const std::string &bytes, dp_status want,
                    const std::string &says) {
    SCOPED_TRACE(name);
    std::string message;
    EXPECT_EQ(status(name, bytes, &message), want) << message;
    EXPECT_NE(message.find(says), std::string::npos) << message;
    EXPECT_NE(message.find(name), std::string::npos) << message;
  }
};

const std::string ply_xyz = "property float x\nproperty float y\nproperty float z\n";

std::string u32(uint32_t v) { return std::string(reinterpret_cast<const char *>(&v), 4); }
std::string f32(float v) { return std::string(reinterpret_cast<const char *>(&v), 4); }

TEST_F(OwnReaders, ForgedCountsAreCheckedAgainstTheBytesLeft) {
  std::string stl = stl_binary(make_box(1, 1, 1));
  stl.replace(80, 4, u32(4000000000u));
  expect_error("forged.stl", stl, DP_ERR_PARSE, "declares 4000000000 triangles");
  const std::string head = "ply\nformat binary_little_endian 1.0\nelement vertex 4000000000\n" +
                           ply_xyz +
                           "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
  expect_error("vertices.ply", head + std::string(36, '\0'), DP_ERR_PARSE,
               "declares 4000000000 'vertex' elements but the data ends at element 3");
  expect_error(
      "ascii_vertices.ply",
      "ply\nformat ascii 1.0\nelement vertex 3000000000\n" + ply_xyz + "end_header\n0 0 0\n",
      DP_ERR_PARSE, "declares 3000000000 'vertex' elements, more than the 6 bytes left can hold");
  // A face list of 2^32-1 indices in a file of a few bytes.
  std::string face = "ply\nformat binary_little_endian 1.0\nelement vertex 3\n" + ply_xyz +
                     "element face 1\nproperty list uint int vertex_indices\nend_header\n";
  for (int i = 0; i < 9; ++i) face += f32(float(i % 2));
  face += u32(0xFFFFFFFFu) + u32(0) + u32(1) + u32(2);
  expect_error("list.ply", face, DP_ERR_PARSE, "truncated PLY");
}

TEST_F(OwnReaders, IndicesAndCoordinatesAreChecked) {
  const std::string tri = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  expect_error("zero.obj", tri + "f 0 1 2\n", DP_ERR_PARSE,
               "line 4: vertex index 0 (OBJ indices start at 1)");
  expect_error("back.obj", tri + "f -1 -2 -4\n", DP_ERR_BAD_MESH,
               "line 4: vertex index -4 is out of range (3 so far)");
  expect_error("texture.obj", tri + "vt 0 0\nf 1/1 2/2 3/1\n", DP_ERR_BAD_MESH,
               "line 5: texture coordinate index 2 is out of range (the file has 1)");
  expect_error("normal.obj", tri + "f 1//1 2//1 3//1\n", DP_ERR_BAD_MESH,
               "normal index 1 is out of range");
  expect_error("nan.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n", DP_ERR_BAD_MESH,
               "line 2: vertex 2 is NaN");
  expect_error("huge.obj", "v 0 0 0\nv 1e999 0 0\nv 0 1 0\nf 1 2 3\n", DP_ERR_BAD_MESH,
               "vertex 2 is infinite");
  const std::string head = "ply\nformat ascii 1.0\nelement vertex 3\n" + ply_xyz +
                           "element face 1\nproperty list uchar short vertex_indices\nend_header\n";
  expect_error("negative.ply", head + "0 0 0\n1 0 0\n0 1 0\n3 0 1 -1\n", DP_ERR_BAD_MESH,
               "PLY face 0 uses vertex -1, but the file has only 3 vertices");
  expect_error("range.ply", head + "0 0 0\n1 0 0\n0 1 0\n300 0 1 2\n", DP_ERR_PARSE,
               "PLY line 13: PLY face 0: '300' is out of the range of its type");
  std::string bin = "ply\nformat binary_big_endian 1.0\nelement vertex 3\n" + ply_xyz +
                    "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
  const unsigned char inf_be[4] = {0x7f, 0x80, 0, 0};
  bin += std::string(12, '\0') + std::string(reinterpret_cast<const char *>(inf_be), 4) +
         std::string(20, '\0');
  bin += std::string(1, '\3') + std::string(12, '\0');
  expect_error("inf.ply", bin, DP_ERR_BAD_MESH, "PLY vertex 1 is infinite");
  expect_error("nan.stl",
               "solid n\nfacet normal 0 0 0\nouter loop\nvertex 0 0 0\nvertex -nan 0 0\n"
               "vertex 0 1 0\nendloop\nendfacet\nendsolid n\n",
               DP_ERR_BAD_MESH, "ASCII STL line 5: the vertex is NaN");
}

TEST_F(OwnReaders, MalformedFilesNameTheLine) {
  expect_error("word.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nfoo 1 2 3\n", DP_ERR_PARSE,
               "OBJ line 4: unknown statement 'foo'");
  expect_error("short.obj", "v 0 0\n", DP_ERR_PARSE, "OBJ line 1: a vertex has 2 numbers");
  expect_error("corner.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/ 2 3\n", DP_ERR_PARSE,
               "line 4: corner '1/' is not v, v/vt, v//vn or v/vt/vn");
  expect_error("empty_face.obj", "v 0 0 0\nf\n", DP_ERR_PARSE,
               "OBJ line 2: a face without corners");
  expect_error("four.stl",
               "solid q\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n"
               "vertex 1 1 0\nendloop\nendfacet\nendsolid q\n",
               DP_ERR_PARSE, "ASCII STL line 7: a facet with more than 3 vertices");
  expect_error(
      "after.stl", "solid a\nendsolid a\ngarbage\n", DP_ERR_PARSE,
      "line 3: expected another 'solid' or the end of the file after 'endsolid', found 'garbage'");
  expect_error("word.stl", "solid w\nfacet normal 0 0 1\nouter lop\nvertex 0 0 0\nendsolid w\n",
               DP_ERR_PARSE, "ASCII STL line 3: expected 'loop', found 'lop'");
  const std::string v3 = "element vertex 3\n" + ply_xyz;
  expect_error("format.ply", "ply\nformat ascii 1.0\nformat ascii 1.0\n" + v3 + "end_header\n",
               DP_ERR_PARSE, "PLY header line 3: a second 'format' line");
  expect_error("version.ply", "ply\nformat ascii 2.0\n" + v3 + "end_header\n", DP_ERR_PARSE,
               "PLY header line 2: PLY version '2.0'");
  expect_error("noz.ply",
               "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float "
               "y\nend_header\n0 0\n",
               DP_ERR_PARSE,
               "PLY header line 3: the 'vertex' element has no x, y and z properties");
  expect_error("float_index.ply",
               "ply\nformat ascii 1.0\n" + v3 +
                   "element face 1\nproperty list uchar float vertex_indices\nend_header\n",
               DP_ERR_PARSE, "'vertex_indices' must have an integer item type, not 'float'");
  expect_error("trailing.ply",
               "ply\nformat ascii 1.0\n" + v3 + "end_header\n0 0 0\n1 0 0\n0 1 0\n7\n",
               DP_ERR_PARSE, "PLY line 11: data after the last element: '7'");
  expect_error("word.ply", "ply\nformat ascii 1.0\n" + v3 + "end_header\n0 0 0\n1 x 0\n0 1 0\n",
               DP_ERR_PARSE, "PLY line 9: PLY vertex 1: 'x' is not a number");
}

TEST_F(OwnReaders, TheCallsLimitsStopTheReaders) {
  const Box box = make_box(1, 2, 3);
  for (const auto &[name, bytes] : {std::pair<std::string, std::string>{"l.stl", stl_binary(box)},
                                    {"l.obj", obj_quads_and_line(box)},
                                    {"l.ply", ply_binary_triangles(box)}}) {
    SCOPED_TRACE(name);
    std::string message;
    dp::CallLimits expired(dp::SteadyClock::now(), nullptr);
    EXPECT_EQ(status(name, bytes, &message, &expired), DP_ERR_TIMEOUT) << message;
    EXPECT_NE(message.find("the time limit ran out while reading the"), std::string::npos)
        << message;
    dp::CallLimits cancelled(dp::SteadyClock::time_point::max(), [] { return true; });
    EXPECT_EQ(status(name, bytes, &message, &cancelled), DP_ERR_CANCELLED) << message;
  }
}

TEST_F(OwnReaders, VerticesJoinByExactPosition) {
  // -0 and +0 are one position; a coordinate one double step away is another.
  const std::string a =
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nv -0 0 -0\nv 1.0000000000000002 0 0\nf 1 2 3\nf 4 5 3\n";
  const dp::Mesh m = dp::load_mesh(put("join.obj", a), 1.0, DP_UP_AXIS_KEEP);
  EXPECT_EQ(m.vertices.size(), 4u);
  EXPECT_EQ(m.triangles[1][0], m.triangles[0][0]);
  EXPECT_NE(m.triangles[1][1], m.triangles[0][1]);
  // An unwelded binary STL box becomes 8 corners; corners are numbered as first used.
  const dp::Mesh box =
      dp::load_mesh(put("box.stl", stl_binary(make_box(1, 2, 3))), 1.0, DP_UP_AXIS_KEEP);
  EXPECT_EQ(box.vertices.size(), 8u);
  EXPECT_EQ(box.triangles[0], (std::array<uint32_t, 3>{0, 1, 2}));
}

TEST_F(OwnReaders, PolygonsAreFannedAndFacesMayComeFirst) {
  // A convex hexagon: four triangles from its first corner.
  std::string obj = "f 1 2 3 4 5 6\n";
  for (int i = 0; i < 6; ++i)
    obj += "v " + std::to_string(std::cos(i * M_PI / 3)) + " " +
           std::to_string(std::sin(i * M_PI / 3)) + " 0\n";
  const dp::Mesh hex = dp::load_mesh(put("hex.obj", obj), 1.0, DP_UP_AXIS_KEEP);
  ASSERT_EQ(hex.triangles.size(), 4u);
  for (const auto &t : hex.triangles) EXPECT_EQ(t[0], hex.triangles[0][0]);
  // PLY faces before the vertex element: indices are checked against its declared count.
  const std::string ply =
      "ply\nformat ascii 1.0\nelement face 1\nproperty list uchar int vertex_indices\n"
      "element vertex 3\n" +
      ply_xyz + "end_header\n3 0 1 2\n0 0 0\n1 0 0\n0 1 0\n";
  const dp::Mesh first = dp::load_mesh(put("first.ply", ply), 1.0, DP_UP_AXIS_KEEP);
  EXPECT_EQ(first.triangles.size(), 1u);
  EXPECT_EQ(first.max, Eigen::Vector3d(1, 1, 0));
}

TEST_F(OwnReaders, MaterialLibrariesAreNotOpened) {
  // assimp opened the .mtl (a FIFO blocked it); the own reader reads the OBJ alone.
  std::filesystem::create_directory(dir.path("dir.mtl"));
  const dp::Mesh m = dp::load_mesh(
      put("m.obj", "mtllib dir.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"), 1.0, DP_UP_AXIS_KEEP);
  EXPECT_EQ(m.triangles.size(), 1u);
}

}  // namespace
