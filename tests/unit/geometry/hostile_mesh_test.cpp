// Issue 15: mesh files that crashed, hung or exhausted the process through assimp.
// Each is in tests/data/hostile/ (or written here when large) and must come back as
// DP_ERR_PARSE with a message naming the file and what happened, in well under a second,
// with this process still running. The STL and PLY ones are now read by demoplan's own
// readers (exact messages), as are the glTF framing checks; the COLLADA ones reach
// assimp in the isolated loader, whose crash is reported.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "core/error.hpp"
#include "core/sanitizers.hpp"
#include "geometry/mesh.hpp"
#include "geometry/mesh_files.hpp"

namespace {

const std::string hostile = std::string(DEMOPLAN_SOURCE_DIR) + "/tests/data/hostile/";
// ASan catches a segfault itself and reports it; the helper then ends with its code.
const char *const segfault = dp::built_with_asan ? "the loader was stopped by AddressSanitizer"
                                                 : "the loader crashed with SIGSEGV";

struct Outcome {
  dp_status status = DP_OK;
  std::string message;
};

Outcome load(const std::string &path) {
  Outcome o;
  try {
    dp::load_mesh(path, 1.0, DP_UP_AXIS_KEEP);
  } catch (const dp::Error &e) {
    o.status = e.status();
    o.message = e.what();
  }
  return o;
}

void expect_parse_error(const std::string &name, const std::string &says) {
  const Outcome o = load(hostile + name);
  EXPECT_EQ(o.status, DP_ERR_PARSE) << name << ": " << o.message;
  EXPECT_NE(o.message.find(name), std::string::npos) << o.message;
  EXPECT_NE(o.message.find(says), std::string::npos) << name << ": " << o.message;
}

TEST(HostileMesh, AssimpCrashesAreContainedInTheLoader) {
  expect_parse_error("dae_float_array_without_count.dae", segfault);
}

TEST(HostileMesh, APlyFaceWithoutIndicesIsAParseErrorOfTheOwnReader) {
  // assimp aborted in an ai_assert (its triangulation) on this one.
  expect_parse_error("ply_empty_face.ply", "PLY face 0 has no vertex indices");
}

TEST(HostileMesh, UnboundedAllocationsStopAtTheLoadersLimit) {
  // 4e9 as an input offset: assimp sizes its index tables from it. Under ASan the
  // helper has no address-space limit and ASan's allocator reports instead.
  const Outcome o = load(hostile + "dae_bad_polylist_index.dae");
  EXPECT_EQ(o.status, DP_ERR_PARSE) << o.message;
  EXPECT_NE(o.message.find("dae_bad_polylist_index.dae': the loader "), std::string::npos)
      << o.message;
}

TEST(HostileMesh, TenThousandNestedColladaNodesCrashTheLoaderNotUs) {
  testfiles::TempDir dir("hostile");
  std::string nodes;
  for (int i = 0; i < 10000; ++i) nodes += "<node>";
  for (int i = 0; i < 10000; ++i) nodes += "</node>";
  const std::string path = dir.path("nested.dae");
  testfiles::write_file(
      path,
      "<?xml version=\"1.0\"?>\n<COLLADA xmlns=\"http://www.collada.org/2005/11/COLLADASchema\" "
      "version=\"1.4.1\"><library_visual_scenes><visual_scene id=\"s\">" +
          nodes +
          "</visual_scene></library_visual_scenes><scene><instance_visual_scene "
          "url=\"#s\"/></scene></COLLADA>\n");
  const Outcome o = load(path);
  EXPECT_EQ(o.status, DP_ERR_PARSE) << o.message;
  EXPECT_NE(o.message.find("nested.dae"), std::string::npos) << o.message;
}

TEST(HostileMesh, PlyHeadersThatMadeAssimpSpinAreParseErrors) {
  // assimp spun on these (a face count without properties; 3e9 property-less vertices;
  // data glued to end_header).
  expect_parse_error("ply_face_count_without_properties.ply",
                     "PLY element 'face' declares 5 items but no properties");
  expect_parse_error("ply_binary_3e9_vertices.ply",
                     "PLY element 'vertex' declares 3000000000 items but no properties");
  expect_parse_error("ply_glued_end_header.ply",
                     "PLY header line 7: 'end_header' must be alone on its line");
}

TEST(HostileMesh, GltfOffsetsAndGlbChunkLengthsAreCheckedBeforeAssimp) {
  // A negative byteOffset made assimp read before its buffer and return garbage.
  expect_parse_error("gltf_negative_byte_offset.gltf",
                     "glTF bufferViews[0].byteOffset is -4096, not a non-negative integer");
  // A chunk length of 0xffffffff made assimp allocate 4 GB.
  expect_parse_error("glb_chunk_length_ffffffff.glb",
                     "GLB chunk 0 declares 4294967295 bytes but 32 are left");
}

TEST(HostileMesh, AnAsciiStlFacetWithTwoVerticesIsAParseError) {
  // assimp leaked on this error path.
  expect_parse_error("stl_facet_with_two_vertices.stl",
                     "ASCII STL line 6: a facet with 2 vertices");
}

TEST(HostileMesh, IsolationOffReadsTrustedFilesInProcessWithTheSameResult) {
  testfiles::TempDir dir("trusted");
  const std::string path = dir.path("box.dae");
  testfiles::write_file(path, testfiles::collada(testfiles::make_box(1, 2, 3), "Z_UP"));
  const dp::Mesh isolated = dp::load_mesh(path, 0.5, DP_UP_AXIS_KEEP);
  setenv("DEMOPLAN_ISOLATION", "off", 1);
  const dp::Mesh in_process = dp::load_mesh(path, 0.5, DP_UP_AXIS_KEEP);
  unsetenv("DEMOPLAN_ISOLATION");
  ASSERT_EQ(isolated.vertices.size(), in_process.vertices.size());
  ASSERT_EQ(isolated.triangles, in_process.triangles);
  for (size_t i = 0; i < isolated.vertices.size(); ++i)
    EXPECT_EQ(isolated.vertices[i], in_process.vertices[i]) << i;  // bit for bit
  EXPECT_EQ(isolated.max, Eigen::Vector3d(6, 2, 3));  // node translation 10 and scale 2, then 0.5
}

TEST(HostileMesh, ALoaderTimeLimitFromTheEnvironmentIsKept) {
  // The 3e9-vertex PLY is rejected by the PLY reader; this one reaches the loader and a
  // limit far too short for any start: the loader is killed, not waited for.
  setenv("DEMOPLAN_LOADER_TIME_LIMIT_S", "0.001", 1);
  const Outcome o = load(hostile + "dae_float_array_without_count.dae");
  unsetenv("DEMOPLAN_LOADER_TIME_LIMIT_S");
  EXPECT_EQ(o.status, DP_ERR_PARSE) << o.message;
  EXPECT_NE(o.message.find("the loader was killed after 0.001 s"), std::string::npos) << o.message;
}

}  // namespace
