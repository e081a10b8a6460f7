// Scene JSON (dp_scene_load_v2) beside the L insertion's two meshes. The meshes are the
// project's own, so they are parsed in-process (no helper start per input): this
// target is about demoplan's JSON reader; fuzz_mesh_* cover the meshes.
#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerInitialize(int *, char ***) {
  fuzz::set_isolation(false);
  fuzz::copy_project_file("examples/scenes/l_insertion/G.stl", "G.stl");
  fuzz::copy_project_file("examples/scenes/l_insertion/L.stl", "L.stl");
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  const std::string path = fuzz::write_file("scene.json", data, size);
  dp_scene_load_def def;
  dp_scene_load_def_init(&def);
  def.time_limit_s = 5;  // a hang shows as libFuzzer's timeout, not as this
  dp_scene *scene = nullptr;
  const dp_status s = dp_scene_load_v2(path.c_str(), &def, &scene);
  fuzz::require_expected(s, "dp_scene_load_v2");
  fuzz::require((s == DP_OK) == (scene != nullptr), "handle and status disagree");
  if (scene) {
    double start[7];
    fuzz::require(dp_scene_start(scene, start) == DP_OK, "a loaded scene without a start");
    dp_contact contact;
    fuzz::require_expected(dp_scene_check_pose(scene, start, &contact), "dp_scene_check_pose");
    dp_scene_destroy(scene);
  }
  return 0;
}
