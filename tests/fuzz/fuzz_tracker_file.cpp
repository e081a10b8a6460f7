// The files dp_tracker_create reads: a marker-object layout (FUZZ_OBJECTS) with the
// shipped camera, or a camera calibration file (FUZZ_CALIBRATION) with the shipped
// layout. Calibration files go through cv::FileStorage in the isolated helper by
// default; FUZZ_INPROCESS parses them in this process (DEMOPLAN_ISOLATION=off), where
// libFuzzer sees OpenCV's coverage and a crash is OpenCV's own.
#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerInitialize(int *, char ***) {
#ifdef FUZZ_INPROCESS
  fuzz::set_isolation(false);
#else
  fuzz::set_isolation(true);
#endif
  fuzz::copy_project_file("examples/recordings/l_insertion/camera0.yml", "camera.yml");
  fuzz::copy_project_file("examples/recordings/l_insertion/objects.json", "objects.json");
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  std::string camera = fuzz::dir() + "/camera.yml";
  std::string objects = fuzz::dir() + "/objects.json";
#if defined(FUZZ_OBJECTS)
  objects = fuzz::write_file("objects_fuzz.json", data, size);
#elif defined(FUZZ_CALIBRATION)
  // The first byte picks the form cv::FileStorage reads: by the name's extension.
  if (size == 0) return 0;
  static const char *const names[] = {"fuzz.yml", "fuzz.xml", "fuzz.json", "fuzz.yaml"};
  camera = fuzz::write_file(names[data[0] % 4], data + 1, size - 1);
#else
#error "define FUZZ_OBJECTS or FUZZ_CALIBRATION"
#endif
  const char *cameras[] = {camera.c_str()};
  dp_tracker *tracker = nullptr;
  const dp_status s = dp_tracker_create(cameras, nullptr, 1, objects.c_str(), nullptr, &tracker);
  fuzz::require_expected(s, "dp_tracker_create");
  fuzz::require((s == DP_OK) == (tracker != nullptr), "handle and status disagree");
  if (tracker) {
    fuzz::require(dp_tracker_camera_count(tracker) == 1, "one camera given, another count made");
    dp_tracker_destroy(tracker);
  }
  return 0;
}
