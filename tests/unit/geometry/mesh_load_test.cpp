// Mesh loading: every format from files the test writes, exact counts and bounds, and
// every kind of bad file with its specific status.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <mutex>

#include "core/error.hpp"
#include "core/log.hpp"
#include "geometry/mesh.hpp"
#include "geometry/mesh_files.hpp"

using namespace testfiles;

namespace {

const Box box = make_box(1, 2, 3);

void expect_bounds(const dp::Mesh &m, Eigen::Vector3d lo, Eigen::Vector3d hi) {
  EXPECT_EQ(m.min, lo) << m.min.transpose();
  EXPECT_EQ(m.max, hi) << m.max.transpose();
}

dp_status status_of(const std::string &path, double scale = 1.0, int32_t up = DP_UP_AXIS_KEEP,
                    std::string *message = nullptr) {
  try {
    dp::load_mesh(path, scale, up);
    return DP_OK;
  } catch (const dp::Error &e) {
    if (message) *message = e.what();
    return e.status();
  }
}

// Collects warnings sent to the log sink during a test.
struct LogCapture {
  static std::mutex mutex;
  static std::vector<std::string> lines;
  LogCapture() {
    lines.clear();
    dp::set_log_sink(&LogCapture::sink, nullptr, DP_LOG_WARNING);
  }
  ~LogCapture() { dp::set_log_sink(nullptr, nullptr, DP_LOG_WARNING); }
  static void sink(int32_t, const char *msg, void *) {
    std::lock_guard<std::mutex> lock(mutex);
    lines.emplace_back(msg);
  }
};
std::mutex LogCapture::mutex;
std::vector<std::string> LogCapture::lines;

class MeshFormats : public ::testing::Test {
 protected:
  TempDir dir{"mesh"};
  std::string put(const std::string &name, const std::string &bytes) {
    write_file(dir.path(name), bytes);
    return dir.path(name);
  }
};

TEST_F(MeshFormats, BinaryStl) {
  const dp::Mesh m = dp::load_mesh(put("box.stl", stl_binary(box)), 1.0, DP_UP_AXIS_KEEP);
  EXPECT_EQ(m.triangles.size(), 12u);
  EXPECT_EQ(m.vertices.size(), 8u);  // joined by position
  EXPECT_EQ(m.dropped_primitives, 0u);
  expect_bounds(m, {0, 0, 0}, {1, 2, 3});
}

TEST_F(MeshFormats, AsciiStlWithScale) {
  const dp::Mesh m = dp::load_mesh(put("box.STL", stl_ascii(box)), 0.5, DP_UP_AXIS_KEEP);
  EXPECT_EQ(m.triangles.size(), 12u);
  EXPECT_EQ(m.vertices.size(), 8u);
  expect_bounds(m, {0, 0, 0}, {0.5, 1, 1.5});
}

TEST_F(MeshFormats, BinaryStlWhoseHeaderStartsWithSolid) {
  std::string bytes = stl_binary(box);
  bytes.replace(0, 6, "solid ");  // some exporters do this; the size says binary
  const dp::Mesh m = dp::load_mesh(put("solid.stl", bytes), 1.0, DP_UP_AXIS_KEEP);
  EXPECT_EQ(m.triangles.size(), 12u);
}

TEST_F(MeshFormats, ObjQuadsTriangulatedAndLineDropped) {
  LogCapture log;
  const dp::Mesh m = dp::load_mesh(put("box.obj", obj_quads_and_line(box)), 1.0, DP_UP_AXIS_KEEP);
  EXPECT_EQ(m.triangles.size(), 12u);
  EXPECT_EQ(m.vertices.size(), 8u);  // the line's far vertex is not kept
  EXPECT_EQ(m.dropped_primitives, 1u);
  expect_bounds(m, {0, 0, 0}, {1, 2, 3});
  ASSERT_EQ(LogCapture::lines.size(), 1u);
  EXPECT_NE(LogCapture::lines[0].find("dropped 1 line/point"), std::string::npos);
}

TEST_F(MeshFormats, PlyAsciiQuadsAndBinaryTriangles) {
  const dp::Mesh a = dp::load_mesh(put("a.ply", ply_ascii_quads(box)), 1.0, DP_UP_AXIS_KEEP);
  EXPECT_EQ(a.triangles.size(), 12u);
  EXPECT_EQ(a.vertices.size(), 8u);
  expect_bounds(a, {0, 0, 0}, {1, 2, 3});
  const dp::Mesh b = dp::load_mesh(put("b.ply", ply_binary_triangles(box)), 2.0, DP_UP_AXIS_KEEP);
  EXPECT_EQ(b.triangles.size(), 12u);
  expect_bounds(b, {0, 0, 0}, {2, 4, 6});
}

TEST_F(MeshFormats, ColladaNodeTransformsAndUpAxis) {
  const std::string y_up = put("y.dae", collada(box, "Y_UP"));
  // Nodes: translate (10, 0, 0) then scale 2, so [10,12] x [0,4] x [0,6] as stored.
  const dp::Mesh keep = dp::load_mesh(y_up, 1.0, DP_UP_AXIS_KEEP);
  EXPECT_EQ(keep.triangles.size(), 12u);
  expect_bounds(keep, {10, 0, 0}, {12, 4, 6});
  // Converting Y-up to Z-up maps (x, y, z) to (x, -z, y).
  const dp::Mesh conv = dp::load_mesh(y_up, 1.0, DP_UP_AXIS_CONVERT);
  expect_bounds(conv, {10, -6, 0}, {12, 0, 4});
  // A Z_UP file is already what demoplan uses: both options agree.
  const std::string z_up = put("z.dae", collada(box, "Z_UP"));
  expect_bounds(dp::load_mesh(z_up, 1.0, DP_UP_AXIS_KEEP), {10, 0, 0}, {12, 4, 6});
  expect_bounds(dp::load_mesh(z_up, 1.0, DP_UP_AXIS_CONVERT), {10, 0, 0}, {12, 4, 6});
  // Scale applies after the node transforms.
  expect_bounds(dp::load_mesh(y_up, 0.001, DP_UP_AXIS_KEEP), {0.01, 0, 0}, {0.012, 0.004, 0.006});
}

TEST_F(MeshFormats, GltfEmbeddedAndGlb) {
  for (const auto &[name, bytes] :
       {std::pair<std::string, std::string>{"box.gltf", gltf_embedded(box)},
        {"box.glb", glb(box)}}) {
    SCOPED_TRACE(name);
    const dp::Mesh m = dp::load_mesh(put(name, bytes), 1.0, DP_UP_AXIS_KEEP);
    EXPECT_EQ(m.triangles.size(), 12u);
    EXPECT_EQ(m.vertices.size(), 8u);
    expect_bounds(m, {10, 0, 0}, {12, 4, 6});  // node translation 10, scale 2
    // up_axis concerns COLLADA only.
    expect_bounds(dp::load_mesh(dir.path(name), 1.0, DP_UP_AXIS_CONVERT), {10, 0, 0}, {12, 4, 6});
  }
}

TEST_F(MeshFormats, TrianglesMatchTheFile) {
  // Every loaded triangle is one of the box's faces: a wrong index map would break this.
  const dp::Mesh m = dp::load_mesh(put("box.stl", stl_binary(box)), 1.0, DP_UP_AXIS_KEEP);
  double area = 0;
  for (const auto &t : m.triangles)
    area += 0.5 *
            (m.vertices[t[1]] - m.vertices[t[0]]).cross(m.vertices[t[2]] - m.vertices[t[0]]).norm();
  EXPECT_NEAR(area, 2 * (1 * 2 + 2 * 3 + 1 * 3), 1e-12);
}

// ---- bad files -------------------------------------------------------------------

struct BadCase {
  std::string name;
  std::string bytes;
  dp_status status;
  std::string message_part;
};

std::string garbage(size_t n) {
  std::string s;
  uint32_t x = 12345;
  for (size_t i = 0; i < n; ++i) {
    x = x * 1103515245u + 12345u;
    s += static_cast<char>(x >> 16);
  }
  return s;
}

std::string cut(const std::string &s, double fraction) {
  return s.substr(0, static_cast<size_t>(s.size() * fraction));
}

std::vector<BadCase> bad_cases() {
  std::vector<BadCase> c;
  const std::pair<std::string, std::string> good[] = {{"stl", stl_binary(box)},
                                                      {"ascii.stl", stl_ascii(box)},
                                                      {"obj", obj_quads_and_line(box)},
                                                      {"ply", ply_ascii_quads(box)},
                                                      {"bin.ply", ply_binary_triangles(box)},
                                                      {"dae", collada(box, "Y_UP")},
                                                      {"gltf", gltf_embedded(box)},
                                                      {"glb", glb(box)}};
  for (const auto &[ext, bytes] : good) {
    c.push_back({"empty." + ext, "", DP_ERR_PARSE, "empty"});
    c.push_back({"garbage." + ext, garbage(3000), DP_ERR_PARSE, ""});
    c.push_back({"text." + ext, "hello\nworld 1 2 3\n", DP_ERR_PARSE, ""});
    if (ext != "obj")  // a cut OBJ is a shorter valid OBJ; see the cases below
      for (double f : {0.3, 0.9, 0.99})
        c.push_back(
            {"cut" + std::to_string(int(f * 100)) + "." + ext, cut(bytes, f), DP_ERR_PARSE, ""});
  }
  c.push_back(
      {"cut_stl_msg.stl", cut(stl_binary(box), 0.5), DP_ERR_PARSE, "declares 12 triangles"});
  c.push_back({"cut_ascii_msg.stl", cut(stl_ascii(box), 0.5), DP_ERR_PARSE, "endsolid"});
  c.push_back({"cut_ply_msg.ply", cut(ply_ascii_quads(box), 0.9), DP_ERR_PARSE, "truncated PLY"});
  c.push_back({"cut_header.ply", cut(ply_binary_triangles(box), 0.1), DP_ERR_PARSE, "end_header"});
  c.push_back({"cut_glb_msg.glb", cut(glb(box), 0.5), DP_ERR_PARSE, "truncated GLB"});
  c.push_back({"solid_garbage.stl", "solid x\nthis is not\nan stl\n", DP_ERR_PARSE, "endsolid"});
  c.push_back({"nul.obj", std::string("v 0 0 0\0v 1 1 1\n", 16), DP_ERR_PARSE, "binary data"});
  c.push_back(
      {"text.obj2.obj", "just some words\n", DP_ERR_PARSE, "line 1: unknown statement 'just'"});
  // Files that parse but hold no usable triangles.
  c.push_back({"empty_solid.stl", "solid x\nendsolid x\n", DP_ERR_BAD_MESH, "no triangles"});
  c.push_back({"lines.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\nl 2 3\np 1\n", DP_ERR_BAD_MESH,
               "only 3 line/point"});
  c.push_back(
      {"cut_faces.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2", DP_ERR_BAD_MESH, "no triangles"});
  c.push_back(
      {"badindex.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n", DP_ERR_BAD_MESH, "out of range"});
  c.push_back({"badindex.ply",
               "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
               "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
               "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n",
               DP_ERR_BAD_MESH, "uses vertex 7"});
  c.push_back({"nan.ply",
               "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
               "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
               "end_header\n0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n",
               DP_ERR_BAD_MESH, "vertex 1 is NaN"});
  std::string nan_stl = stl_binary(box);
  const float qnan = std::nanf("");
  std::memcpy(&nan_stl[84 + 12 + 4], &qnan, 4);  // y of the first vertex
  c.push_back({"nan.stl", nan_stl, DP_ERR_BAD_MESH, "is NaN"});
  std::string inf_stl = stl_binary(box);
  const float inf = INFINITY;
  std::memcpy(&inf_stl[84 + 12], &inf, 4);
  c.push_back({"inf.stl", inf_stl, DP_ERR_BAD_MESH, "infinite"});
  return c;
}

TEST_F(MeshFormats, BadFilesGetSpecificStatuses) {
  for (const BadCase &bc : bad_cases()) {
    SCOPED_TRACE(bc.name);
    std::string message;
    EXPECT_EQ(status_of(put(bc.name, bc.bytes), 1.0, DP_UP_AXIS_KEEP, &message), bc.status)
        << message;
    EXPECT_NE(message.find(bc.message_part), std::string::npos) << message;
    EXPECT_NE(message.find(bc.name), std::string::npos) << "message names the file: " << message;
  }
}

TEST_F(MeshFormats, MissingDirectoryAndUnknownExtension) {
  std::string msg;
  EXPECT_EQ(status_of(dir.path("nope.stl"), 1.0, DP_UP_AXIS_KEEP, &msg), DP_ERR_IO);
  EXPECT_NE(msg.find("not found"), std::string::npos);
  EXPECT_EQ(status_of(dir.path("nope.fbx")), DP_ERR_IO);  // missing wins over the extension
  std::filesystem::create_directory(dir.path("folder.stl"));
  EXPECT_EQ(status_of(dir.path("folder.stl"), 1.0, DP_UP_AXIS_KEEP, &msg), DP_ERR_IO);
  EXPECT_NE(msg.find("directory"), std::string::npos);
  EXPECT_EQ(status_of(put("box.fbx", stl_binary(box)), 1.0, DP_UP_AXIS_KEEP, &msg),
            DP_ERR_UNSUPPORTED);
  EXPECT_NE(msg.find(".stl .obj .ply .dae .gltf .glb"), std::string::npos);
  EXPECT_EQ(status_of(put("noext", stl_binary(box))), DP_ERR_UNSUPPORTED);
}

TEST_F(MeshFormats, BadOptions) {
  const std::string p = put("box.stl", stl_binary(box));
  for (double s : {0.0, -1.0, double(NAN), double(INFINITY)})
    EXPECT_EQ(status_of(p, s), DP_ERR_OUT_OF_RANGE) << s;
  EXPECT_EQ(status_of(p, 1.0, 2), DP_ERR_UNKNOWN_NAME);
  EXPECT_EQ(status_of(p, 1.0, -1), DP_ERR_UNKNOWN_NAME);
}

// ---- the Nextage meshes (COLLADA tagged Y_UP whose coordinates are z-up) ------------

TEST(NextageMeshes, LoadWithPlausibleBounds) {
  const std::filesystem::path dir =
      std::filesystem::path(DEMOPLAN_SHARED_DIR) / "robots/nextage/nextage_description/urdf/meshes";
  if (!std::filesystem::exists(dir)) {
    const char *ci = std::getenv("CI");
    if (ci && std::string(ci) == "true") FAIL() << "shared data missing under CI: " << dir;
    GTEST_SKIP() << "shared data not found: " << dir << " (set DEMOPLAN_SHARED_DIR)";
  }
  size_t files = 0;
  for (const auto &entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".dae") continue;
    SCOPED_TRACE(entry.path().filename().string());
    ++files;
    const dp::Mesh m = dp::load_mesh(entry.path().string(), 1.0, DP_UP_AXIS_KEEP);
    EXPECT_GT(m.triangles.size(), 100u);
    EXPECT_EQ(m.dropped_primitives, 0u);
    const Eigen::Vector3d size = m.max - m.min;
    // Robot links: centimetres to about a metre, within a couple of metres of the origin.
    EXPECT_GT(size.maxCoeff(), 0.03);
    EXPECT_LT(size.maxCoeff(), 1.5);
    EXPECT_LT(m.min.cwiseAbs().maxCoeff(), 2.5);
    EXPECT_LT(m.max.cwiseAbs().maxCoeff(), 2.5);
  }
  EXPECT_EQ(files, 16u);
  // Read as stored, the left and right arm links mirror each other across y = 0, the
  // lateral axis of a z-up robot frame (x forward): the files are z-up despite their
  // Y_UP tag. Converting the tag would make the arms mirror images across z instead.
  for (int j = 0; j <= 5; ++j) {
    SCOPED_TRACE(j);
    const std::string n = "ARM_JOINT" + std::to_string(j) + "_Link_mesh.dae";
    for (int32_t up : {DP_UP_AXIS_KEEP, DP_UP_AXIS_CONVERT}) {
      const dp::Mesh l = dp::load_mesh((dir / ("L" + n)).string(), 1.0, up);
      const dp::Mesh r = dp::load_mesh((dir / ("R" + n)).string(), 1.0, up);
      const int mirror = up == DP_UP_AXIS_KEEP ? 1 : 2;  // y as stored, z once converted
      EXPECT_NEAR(l.min[mirror], -r.max[mirror], 1e-5);
      EXPECT_NEAR(l.max[mirror], -r.min[mirror], 1e-5);
      EXPECT_NEAR(l.min[0], r.min[0], 1e-5);
      EXPECT_NEAR(l.max[0], r.max[0], 1e-5);
    }
  }
}

}  // namespace
