// Task files (dp_task_load_json): keys, types, ranges and the files they name. The
// files named are read by dp_task_run, which the other targets cover; it is not run.
#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerInitialize(int *, char ***) {
  // Files the shipped CSV task names, so that seeds get past the existence checks.
  fuzz::copy_project_file("examples/scenes/l_insertion/scene.json", "scene.json");
  fuzz::copy_project_file("examples/scenes/l_insertion/demo.csv", "demo.csv");
  fuzz::copy_project_file("examples/robots/nextage_like.urdf", "robot.urdf");
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  const std::string file = fuzz::write_file("task.json", data, size);
  dp_task *task = nullptr;
  const dp_status s = dp_task_load_json(file.c_str(), &task);
  fuzz::require_expected(s, "dp_task_load_json");
  fuzz::require((s == DP_OK) == (task != nullptr), "handle and status disagree");
  dp_task_destroy(task);
  return 0;
}
