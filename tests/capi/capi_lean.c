/* A client that ranks and plans from pose arrays never loads OpenCV (issue 12): the
 * vision stage is the module libdemoplan-vision, which libdemoplan loads on the first
 * vision call. Checks the process's mappings before and after that call, and that a
 * vision call's errors, messages and input limits are the core's. */
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "maps.h"
#include "pose_array_job.h"

static void check_nothing_of_vision_mapped(const char *after) {
  static const char *const parts[] = {"libopencv", "libapriltag", "libdemoplan-vision", "libtbb",
                                      "libgdal"};
  size_t i;
  for (i = 0; i < sizeof parts / sizeof parts[0]; ++i) {
    const int m = dp_mapped(parts[i]);
    CHECK(m == 0);
    if (m != 0) fprintf(stderr, "after %s: %s is mapped\n", after, parts[i]);
  }
}

/* Calls that need no module: defaults, and the answers for a NULL tracker. */
static void calls_that_load_nothing(void) {
  dp_detect_def dd;
  dp_tracker_def td;
  dp_calibration_def cd;
  dp_detect_def_init(&dd);
  dp_tracker_def_init(&td);
  dp_calibration_def_init(&cd);
  CHECK(dd.struct_size == sizeof dd && strcmp(dd.dictionary, "DICT_6X6_250") == 0);
  CHECK(td.tracking == 1 && td.sync_tolerance_s == 0.008);
  CHECK(cd.squares_x == 5 && cd.min_corners == 8);
  dp_tracker_destroy(NULL);
  CHECK(dp_tracker_camera_count(NULL) == 0);
  CHECK(dp_tracker_frame_count(NULL) == 0);
  CHECK(dp_tracker_object_name(NULL, 0) == NULL);
}

/* The first vision call loads the module and OpenCV; its results and errors are those
 * of the calls as before. */
static void first_vision_call(void) {
  static uint8_t pixels[64 * 64];
  dp_image img;
  dp_detect_def dd;
  dp_marker markers[4];
  size_t count = 99;
  FILE *f;
  memset(pixels, 128, sizeof pixels);
  img.data = pixels;
  img.width = img.height = 64;
  img.stride = 64;
  img.format = DP_PIXEL_GRAY8;
  CHECK_STATUS(dp_detect_markers(&img, NULL, markers, 4, &count), DP_OK);
  CHECK(count == 0);
  CHECK(dp_mapped("libdemoplan-vision") == 1);
  CHECK(dp_mapped("libopencv_core") == 1);

  /* The module's failures reach this thread's dp_last_error. */
  dp_detect_def_init(&dd);
  dd.refinement = 99;
  dp_clear_error();
  CHECK_STATUS(dp_detect_markers(&img, &dd, markers, 4, &count), DP_ERR_UNKNOWN_NAME);
  CHECK_MESSAGE("dp_detect_markers: refinement 99");

  /* dp_set_input_limit, set in the core, holds for the module's file reads. */
  f = fopen("capi_lean_image.pgm", "wb");
  CHECK(f != NULL);
  if (!f) return;
  fprintf(f, "P5 8 8 255\n");
  fwrite(pixels, 1, 64, f);
  fclose(f);
  CHECK_STATUS(dp_detect_markers_file("capi_lean_image.pgm", NULL, markers, 4, &count), DP_OK);
  CHECK_STATUS(dp_set_input_limit(DP_INPUT_IMAGE, 32), DP_OK);
  CHECK_STATUS(dp_detect_markers_file("capi_lean_image.pgm", NULL, markers, 4, &count), DP_ERR_IO);
  CHECK_MESSAGE("32-byte limit");
  CHECK_STATUS(dp_set_input_limit(DP_INPUT_IMAGE, 0), DP_OK);
  remove("capi_lean_image.pgm");
}

int main(void) {
  if (dp_mapped("libdemoplan") != 1) {
    fprintf(stderr, "capi_lean: /proc/self/maps does not show libdemoplan\n");
    return 1;
  }
  CHECK(dp_mapped("libdemoplan-vision") == 0);
  CHECK(dp_job_rank_and_plan() == 0);
  check_nothing_of_vision_mapped("ranking and planning");
  calls_that_load_nothing();
  check_nothing_of_vision_mapped("the calls that need no vision module");
  first_vision_call();
  return dp_test_finish("capi_lean");
}
