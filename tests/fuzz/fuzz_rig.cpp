// Rig files (dp_capture): cameras with their calibration, pose and frame source. The
// folder holds the shipped camera, layout and a two-image folder of the recording, so a
// rig that parses runs a short capture; the call's time limit bounds a rig that names
// some large folder elsewhere.
#include <sys/stat.h>

#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerInitialize(int *, char ***) {
  fuzz::copy_project_file("examples/recordings/l_insertion/camera0.yml", "camera0.yml");
  fuzz::copy_project_file("examples/recordings/l_insertion/camera1.yml", "camera1.yml");
  fuzz::copy_project_file("examples/recordings/l_insertion/objects.json", "objects.json");
  for (const char *cam : {"camera0", "camera1"}) {
    mkdir((fuzz::dir() + "/" + cam).c_str(), 0700);
    for (const char *frame : {"frame_0000.jpg", "frame_0001.jpg"})
      fuzz::copy_project_file(std::string("examples/recordings/l_insertion/") + cam + "/" + frame,
                              std::string(cam) + "/" + frame);
  }
  const char times[] = "# one time per frame\n0.0\n0.1\n";
  fuzz::write_file("times.txt", reinterpret_cast<const uint8_t *>(times), sizeof times - 1);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  const std::string rig = fuzz::write_file("rig.json", data, size);
  const std::string objects = fuzz::dir() + "/objects.json";
  dp_tracker_def def;
  dp_tracker_def_init(&def);
  def.time_limit_s = 5;
  dp_tracker *tracker = nullptr;
  const dp_status s =
      dp_capture(rig.c_str(), objects.c_str(), &def, nullptr, nullptr, nullptr, &tracker);
  fuzz::require_expected(s, "dp_capture");
  fuzz::require((s == DP_OK) == (tracker != nullptr), "handle and status disagree");
  dp_tracker_destroy(tracker);
  return 0;
}
