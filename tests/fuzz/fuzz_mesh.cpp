// One mesh format through dp_mesh_load (FUZZ_MESH_EXT: "stl", "obj", "ply", "dae",
// "gltf", "glb"). STL, OBJ and PLY are read by demoplan's own readers in this process,
// where libFuzzer sees their coverage. For the others assimp runs in the isolated helper
// by default, as for users; with FUZZ_INPROCESS (DEMOPLAN_ISOLATION=off) it runs here,
// where libFuzzer sees its coverage and any crash of assimp itself stops the run.
#include <vector>

#include "fuzz_common.hpp"

#ifndef FUZZ_MESH_EXT
#error "define FUZZ_MESH_EXT"
#endif

extern "C" int LLVMFuzzerInitialize(int *, char ***) {
#ifdef FUZZ_INPROCESS
  fuzz::set_isolation(false);
#else
  fuzz::set_isolation(true);
#endif
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  const std::string path = fuzz::write_file(std::string("mesh.") + FUZZ_MESH_EXT, data, size);
  dp_mesh_load_def def;
  dp_mesh_load_def_init(&def);
  def.time_limit_s = 10;  // isolated: the helper is killed then (in-process it is not polled)
  dp_mesh *mesh = nullptr;
  const dp_status s = dp_mesh_load(path.c_str(), &def, &mesh);
  fuzz::require_expected(s, "dp_mesh_load");
  fuzz::require((s == DP_OK) == (mesh != nullptr), "handle and status disagree");
  if (mesh) {
    // The documented invariants of a loaded mesh: triangles whose indices are vertices.
    const size_t nt = dp_mesh_triangle_count(mesh), nv = dp_mesh_vertex_count(mesh);
    fuzz::require(nt > 0 && nv > 0, "a loaded mesh without triangles");
    std::vector<uint32_t> tri(nt * 3);
    size_t n = 0;
    fuzz::require(dp_mesh_triangles(mesh, tri.data(), nt, &n) == DP_OK && n == nt,
                  "dp_mesh_triangles");
    for (uint32_t i : tri) fuzz::require(i < nv, "a triangle index beyond the vertices");
    dp_mesh_destroy(mesh);
  }
  return 0;
}
