/* Without a loadable vision module every vision call fails with DP_ERR_UNSUPPORTED and a
 * message naming the file and why (run with DEMOPLAN_VISION_MODULE pointing at a missing
 * file, or at a library that is not the module); the rest of the library works.
 * argv[1]: text the message must contain (the file, dlerror's reason). */
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "maps.h"
#include "pose_array_job.h"

#define CHECK_UNSUPPORTED(call)                          \
  do {                                                   \
    dp_clear_error();                                    \
    CHECK_STATUS(call, DP_ERR_UNSUPPORTED);              \
    CHECK_MESSAGE("the vision module is not available"); \
    CHECK_MESSAGE(expected);                             \
  } while (0)

int main(int argc, char **argv) {
  const char *expected = argc > 1 ? argv[1] : "libdemoplan-vision";
  const char *files[1] = {"camera.yml"};
  const double pose[7] = {0, 0, 0, 1, 0, 0, 0};
  uint8_t pixels[16] = {0};
  dp_image img;
  dp_marker marker;
  dp_marker_quality quality;
  dp_object_pose object;
  dp_camera_report report;
  dp_camera_calibration calibration;
  dp_tracker *tracker = (dp_tracker *)&img; /* never used: every call fails first */
  dp_tracker *made = (dp_tracker *)&img;
  dp_demo *demo = (dp_demo *)&img;
  dp_detect_def dd;
  size_t count = 0;
  uint64_t used = 0, dropped = 0;
  int32_t rejected = 0;
  double t = 0;
  img.data = pixels;
  img.width = img.height = 4;
  img.stride = 4;
  img.format = DP_PIXEL_GRAY8;
  dp_detect_def_init(&dd);
  CHECK(dd.struct_size == sizeof dd);

  /* The first call's reason, and its message names the call. */
  CHECK_UNSUPPORTED(dp_detect_markers(&img, NULL, &marker, 1, &count));
  CHECK_MESSAGE("dp_detect_markers: ");
  /* Every later call: the same answer (the outcome is kept for the process). */
  CHECK_UNSUPPORTED(dp_detect_markers_file("image.png", &dd, &marker, 1, &count));
  CHECK_UNSUPPORTED(dp_detect_markers_ex(&img, NULL, &dd, &marker, &quality, 1, &count));
  CHECK_UNSUPPORTED(dp_tracker_create(files, pose, 1, "objects.json", NULL, &made));
  CHECK(made == NULL);
  made = (dp_tracker *)&img;
  CHECK_UNSUPPORTED(dp_capture("rig.json", "objects.json", NULL, NULL, NULL, NULL, &made));
  CHECK(made == NULL);
  CHECK_UNSUPPORTED(dp_tracker_check(tracker));
  CHECK_UNSUPPORTED(dp_tracker_camera_report(tracker, 0, &report));
  CHECK_UNSUPPORTED(dp_tracker_push_frame(tracker, 0, 0.0, &img));
  CHECK_UNSUPPORTED(dp_tracker_push_file(tracker, 0, 0.0, "image.png"));
  CHECK_UNSUPPORTED(dp_tracker_flush(tracker));
  CHECK_UNSUPPORTED(dp_tracker_object_pose(tracker, 0, 0, &t, &object));
  CHECK_UNSUPPORTED(dp_tracker_object_cameras(tracker, 0, 0, &used, &dropped, &rejected));
  CHECK_UNSUPPORTED(dp_tracker_sightings(tracker, 0, 0, &count));
  CHECK_UNSUPPORTED(dp_tracker_demo(tracker, "a", "b", 0.0, &demo));
  CHECK(demo == NULL);
  CHECK_UNSUPPORTED(dp_calibrate_rig(files, 1, NULL, NULL, NULL, NULL, &calibration));
  CHECK(dp_tracker_camera_count(tracker) == 0);
  CHECK(dp_tracker_object_count(tracker) == 0);
  CHECK(dp_tracker_frame_count(tracker) == 0);
  CHECK(dp_tracker_object_name(tracker, 0) == NULL);
  dp_tracker_destroy(tracker); /* nothing to free without the module: a no-op */
  CHECK(dp_mapped("libopencv") == 0);

  /* The rest of the library is unaffected. */
  CHECK(dp_job_rank_and_plan() == 0);
  return dp_test_finish("capi_vision_missing");
}
