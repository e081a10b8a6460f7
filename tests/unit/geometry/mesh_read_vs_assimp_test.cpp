// demoplan's own STL, OBJ and PLY readers (load_mesh) against assimp's path in-process
// (import_mesh, then finish_mesh, as load_mesh did before), on every such mesh file of
// the project (examples, test seeds), the shared robots' meshes, and files written here in
// each form the readers accept: the same triangles (as corner positions, bit for bit,
// in any order and rotation), the same vertex count after joining, dropped primitives and
// bounds. The written files use coordinates that float holds exactly, since assimp reads
// text as float and the own readers as double.
#include <gtest/gtest.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>

#include "core/error.hpp"
#include "geometry/mesh.hpp"
#include "geometry/mesh_files.hpp"
#include "geometry/mesh_import.hpp"

using namespace testfiles;
namespace fs = std::filesystem;

namespace {

using Corner = std::array<double, 3>;
using Triangle = std::array<Corner, 3>;

// Each triangle as its corner positions, rotated to start at its smallest corner (the
// winding is kept), all sorted.
std::vector<Triangle> triangle_set(const dp::Mesh &m) {
  std::vector<Triangle> out;
  for (const auto &t : m.triangles) {
    Triangle tri;
    for (int k = 0; k < 3; ++k)
      for (int c = 0; c < 3; ++c) tri[k][c] = m.vertices[t[k]][c] + 0.0;
    std::rotate(tri.begin(), std::min_element(tri.begin(), tri.end()), tri.end());
    out.push_back(tri);
  }
  std::sort(out.begin(), out.end());
  return out;
}

dp::Mesh with_assimp(const std::string &path, double scale) {
  dp::Mesh m = dp::import_mesh(path, scale, DP_UP_AXIS_KEEP);
  dp::finish_mesh(m, path);
  return m;
}

// Binary files of floats are read exactly by both: `exact` compares bit for bit. Text
// (and PLY doubles) assimp reads as float, text with a fast parser that is not always
// correctly rounded, and the own readers as double: the same number then means within a
// few float steps.
enum class Coordinates { exact, text };

bool same_number(double own, double assimp, Coordinates coordinates) {
  const double steps = coordinates == Coordinates::text ? 4 * FLT_EPSILON : 0.0;
  return std::abs(own - assimp) <= steps * std::max(std::abs(own), std::abs(assimp));
}

void expect_same(const std::string &path, Coordinates coordinates, double scale = 1.0) {
  SCOPED_TRACE(path + " scale " + std::to_string(scale));
  const dp::Mesh own = dp::load_mesh(path, scale, DP_UP_AXIS_KEEP);
  const dp::Mesh ref = with_assimp(path, scale);
  ASSERT_EQ(own.triangles.size(), ref.triangles.size());
  EXPECT_EQ(own.vertices.size(), ref.vertices.size());
  EXPECT_EQ(own.dropped_primitives, ref.dropped_primitives);
  for (int k = 0; k < 3; ++k) {
    EXPECT_PRED3(same_number, own.min[k], ref.min[k], coordinates) << k;
    EXPECT_PRED3(same_number, own.max[k], ref.max[k], coordinates) << k;
  }
  const std::vector<Triangle> a = triangle_set(own), b = triangle_set(ref);
  size_t differ = 0;
  for (size_t t = 0; t < a.size(); ++t)
    for (int k = 0; k < 3; ++k)
      for (int c = 0; c < 3; ++c)
        if (!same_number(a[t][k][c], b[t][k][c], coordinates) && differ++ == 0)
          ADD_FAILURE() << "triangle " << t << " corner " << k << ": " << a[t][k][c]
                        << " vs assimp's " << b[t][k][c];
  EXPECT_EQ(differ, 0u);
  // A binary STL is a list of triangles in both: the same arrays, in the same order
  // (what the planner's collision structures are built from).
  if (coordinates == Coordinates::exact && path.size() > 4 &&
      (path.compare(path.size() - 4, 4, ".stl") == 0 ||
       path.compare(path.size() - 4, 4, ".STL") == 0)) {
    EXPECT_TRUE(own.triangles == ref.triangles);
    EXPECT_TRUE(own.vertices == ref.vertices);
  }
}

// Whether a file of the project holds its coordinates as text (or as PLY doubles).
Coordinates coordinates_of(const std::string &path) {
  const std::string head = read_file(path).substr(0, 512);
  const bool text = path.size() > 4 && (path.compare(path.size() - 4, 4, ".obj") == 0 ||
                                        head.compare(0, 5, "solid") == 0 ||
                                        head.find("format ascii") != std::string::npos ||
                                        head.find("property double") != std::string::npos);
  return text ? Coordinates::text : Coordinates::exact;
}

// Every .stl, .obj and .ply under `dir`, but the hostile inputs kept to break parsers.
std::vector<std::string> mesh_files_under(const fs::path &dir) {
  std::vector<std::string> out;
  if (!fs::exists(dir)) return out;
  for (const auto &e : fs::recursive_directory_iterator(dir)) {
    const std::string p = e.path().string();
    if (!e.is_regular_file() || p.find("/hostile/") != std::string::npos ||
        p.find("/fuzz/regressions/") != std::string::npos)
      continue;
    std::string ext = e.path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    if (ext == ".stl" || ext == ".obj" || ext == ".ply") out.push_back(p);
  }
  std::sort(out.begin(), out.end());
  return out;
}

bool loads(const std::string &path) {
  try {
    dp::load_mesh(path, 1.0, DP_UP_AXIS_KEEP);
    return true;
  } catch (const dp::Error &) {
    return false;
  }
}

TEST(MeshReadVsAssimp, EveryProjectMeshFile) {
  size_t compared = 0;
  for (const char *sub : {"examples", "tests"})
    for (const std::string &path : mesh_files_under(fs::path(DEMOPLAN_SOURCE_DIR) / sub)) {
      // Seeds the fuzzers keep broken on purpose are not meshes to compare; assimp
      // would crash on some of them in this process.
      if (!loads(path)) continue;
      expect_same(path, coordinates_of(path));
      ++compared;
    }
  EXPECT_GE(compared, 27u);  // 19 example parts, 8 well-formed fuzz seeds
}

TEST(MeshReadVsAssimp, SharedRobotMeshes) {
  const fs::path dir = fs::path(DEMOPLAN_SHARED_DIR) / "robots";
  if (!fs::exists(dir)) {
    const char *ci = std::getenv("CI");
    if (ci && std::string(ci) == "true") FAIL() << "shared data missing under CI: " << dir;
    GTEST_SKIP() << "shared data not found: " << dir;
  }
  const std::vector<std::string> files = mesh_files_under(dir);
  EXPECT_EQ(files.size(), 7u);  // the UR5e's collision STLs (the Nextage's are COLLADA)
  for (const std::string &path : files) {
    expect_same(path, Coordinates::exact);
    expect_same(path, Coordinates::exact, 0.001);
  }
}

// ---- files in every accepted form ---------------------------------------------

const Box box = make_box(1, 2, 3);

class WrittenForms : public ::testing::Test {
 protected:
  TempDir dir{"read_vs_assimp"};
  std::string put(const std::string &name, const std::string &bytes) {
    write_file(dir.path(name), bytes);
    return dir.path(name);
  }
};

void put_f32(std::string &s, float f, bool big) {
  char b[4];
  std::memcpy(b, &f, 4);
  if (big) std::reverse(b, b + 4);
  s.append(b, 4);
}
void put_f64(std::string &s, double v, bool big) {
  char b[8];
  std::memcpy(b, &v, 8);
  if (big) std::reverse(b, b + 8);
  s.append(b, 8);
}
void put_u16(std::string &s, uint16_t v, bool big) {
  const char b[2] = {char(big ? v >> 8 : v), char(big ? v : v >> 8)};
  s.append(b, 2);
}

TEST_F(WrittenForms, Stl) {
  expect_same(put("bin.stl", stl_binary(box)), Coordinates::exact, 0.5);
  std::string solid_header = stl_binary(box);
  solid_header.replace(0, 6, "solid ");
  expect_same(put("solid_header.stl", solid_header), Coordinates::exact);
  // Two solids, CRLF line ends, exponents and signs, upper-case extension. (assimp
  // joins vertices within each solid, the own reader across the file: the second box
  // shares no corner with the first, so that both count the same.)
  Box apart = make_box(0.5, 0.25, 0.125);
  for (Eigen::Vector3d &c : apart.corners) c.x() += 4;
  std::string two = stl_ascii(box) + stl_ascii(apart);
  std::string crlf;
  for (char c : two) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  expect_same(put("two_solids.STL", crlf), Coordinates::text);
  expect_same(put("exp.stl",
                  "solid e\nfacet normal 0 0 1\n outer loop\n  vertex 1.25e-1 -0 +0\n"
                  "  vertex 2.5E+0 0.0 0\n  vertex 0 1e0 -3.75\n endloop\nendfacet\nendsolid e\n"),
              Coordinates::text);
}

TEST_F(WrittenForms, Obj) {
  expect_same(put("quads.obj", obj_quads_and_line(box)), Coordinates::text, 2.0);
  // The corner forms, negative indices, statements that are ignored, a concave quad
  // (split at its reflex corner), a polyline and points, comments. (No polygon of five
  // or more corners: assimp clips ears, the own readers fan from the first corner, which
  // covers a convex polygon with other triangles: mesh_read_strict_test.cpp.)
  expect_same(put("forms.obj",
                  "# forms\nmtllib none.mtl\no part\ng side\nusemtl red\ns 1\n"
                  "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0.5 1.5 0 # a comment\n"
                  "vt 0 0\nvt 1 0\nvt 1 1\nvn 0 0 1\n"
                  "f 1/1 2/2 3/3\nf 1//1 3//1 4//1\nf 1/1/1 2/2/1 3/3/1 4/2/1\nf 3 5 4\n"
                  "v 0 0 1\nv 2 0 1\nv 0.5 0.5 1\nv 0 2 1\n"
                  "f -4 -3 -2 -1\nf -1 -2 -3 -4\n"
                  "l 1 2 3\np 1 2\nf 6 7\n"),
              Coordinates::text);
  expect_same(put("crlf.obj", "v 0 0 0\r\nv 1 0 0\r\nv 0 1 0\r\n\r\nf 1 2 3\r\n"),
              Coordinates::text);
  // A face before the vertices it names (positive indices count from the file's start).
  expect_same(put("forward.obj", "f 1 2 3\nv 0 0 0\nv 1 0 0\nv 0 1 0\n"), Coordinates::text);
}

TEST_F(WrittenForms, Ply) {
  expect_same(put("ascii.ply", ply_ascii_quads(box)), Coordinates::text);
  expect_same(put("bin.ply", ply_binary_triangles(box)), Coordinates::exact, 0.001);
  // Big-endian, double coordinates among other properties, ushort lengths and indices,
  // an element demoplan skips, comments.
  for (const bool big : {true, false}) {
    std::string s = std::string("ply\nformat ") +
                    (big ? "binary_big_endian" : "binary_little_endian") +
                    " 1.0\ncomment written by the test\nobj_info none\nelement vertex 8\n"
                    "property float nx\nproperty double x\nproperty double y\nproperty double z\n"
                    "property uchar red\nelement face 6\nproperty uchar flags\n"
                    "property list ushort ushort vertex_index\nelement edge 1\n"
                    "property int vertex1\nproperty int vertex2\nend_header\n";
    for (const auto &c : box.corners) {
      put_f32(s, 1.0f, big);
      for (int k = 0; k < 3; ++k) put_f64(s, c[k], big);
      s += char(200);
    }
    for (const auto &q : box.quads) {
      s += char(7);
      put_u16(s, 4, big);
      for (uint32_t i : q) put_u16(s, uint16_t(i), big);
    }
    s.append(8, '\0');
    expect_same(put(big ? "big.ply" : "little.ply", s), Coordinates::exact);
  }
  // Integer coordinates, signed char lengths, a concave quad, a line and a point.
  expect_same(
      put("int.ply",
          "ply\nformat ascii 1.0\nelement vertex 5\nproperty short x\nproperty short y\n"
          "property int z\nelement face 4\nproperty list char uint vertex_indices\nend_header\n"
          "0 0 0\n4 0 0\n4 4 0\n3 1 0\n0 4 0\n"
          "4 0 1 2 3\n3 0 2 4\n2 0 1\n1 4\n"),
      Coordinates::exact);
}

TEST_F(WrittenForms, TenThousandTriangleSpheresInEachFormat) {
  // A UV sphere: shared vertices, many of them equal as positions (the poles, the seam).
  // Those are exactly equal: assimp also joins positions within 1e-5 of each other,
  // the own readers only equal ones.
  const int rings = 50, segments = 100;
  std::vector<Eigen::Vector3d> v;
  for (int i = 0; i <= rings; ++i)
    for (int j = 0; j <= segments; ++j) {
      const double th = M_PI * i / rings, ph = 2 * M_PI * (j % segments) / segments;
      const double r = i == 0 || i == rings ? 0.0 : std::sin(th);
      v.emplace_back(float(r * std::cos(ph)), float(r * std::sin(ph)), float(std::cos(th)));
    }
  std::vector<std::array<uint32_t, 3>> t;
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const uint32_t a = i * (segments + 1) + j, b = a + 1, c = a + segments + 1, d = c + 1;
      t.push_back({a, c, b});
      t.push_back({b, c, d});
    }
  std::ostringstream obj;
  obj.precision(17);  // the float's value exactly, as double and as float
  for (const auto &p : v) obj << "v " << p.x() << " " << p.y() << " " << p.z() << "\n";
  for (const auto &f : t) obj << "f " << f[0] + 1 << " " << f[1] + 1 << " " << f[2] + 1 << "\n";
  expect_same(put("sphere.obj", obj.str()), Coordinates::text);
  std::string ply =
      "ply\nformat binary_little_endian 1.0\nelement vertex " + std::to_string(v.size()) +
      "\nproperty float x\nproperty float y\nproperty float z\nelement face " +
      std::to_string(t.size()) + "\nproperty list uchar int vertex_indices\nend_header\n";
  for (const auto &p : v)
    for (int k = 0; k < 3; ++k) put_f32(ply, float(p[k]), false);
  for (const auto &f : t) {
    ply += char(3);
    for (uint32_t i : f) ply.append(reinterpret_cast<const char *>(&i), 4);
  }
  expect_same(put("sphere.ply", ply), Coordinates::exact);
}

}  // namespace
