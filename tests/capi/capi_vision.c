/* C API of the vision module as a C99 caller uses it: defaults, bad images and
 * arguments, marker detection, dp_capture and pushed frames on the example recording
 * that the vision tests render (DEMOPLAN_RECORDING_DIR, fixture vision_recording), and
 * the argument checks of the rig calibration. */
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <sys/stat.h>

#include "check.h"

static int stop_after_five(void *user) {
  int *calls = (int *)user;
  return ++*calls > 5;
}

static void remember_progress(int64_t done, int64_t total, void *user) {
  int64_t *last = (int64_t *)user;
  CHECK(done == last[0] + 1); /* once per frame, in order */
  last[0] = done;
  last[1] = total;
}

static double norm4(const double *q) {
  return sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
}

static void defaults_and_bad_images(void) {
  static uint8_t pixels[64 * 48 * 3];
  dp_detect_def dd;
  dp_tracker_def td;
  dp_calibration_def cd;
  dp_marker markers[4];
  dp_image img;
  size_t count = 99;

  dp_detect_def_init(NULL);
  dp_detect_def_init(&dd);
  CHECK(dd.struct_size == sizeof dd);
  CHECK(strcmp(dd.dictionary, "DICT_6X6_250") == 0);
  CHECK(dd.refinement == DP_CORNERS_EDGES && dd.camera_file == NULL && dd.marker_side == 0);
  dp_tracker_def_init(&td);
  CHECK(td.struct_size == sizeof td && td.refinement == DP_CORNERS_EDGES && td.tracking == 1);
  CHECK(td.sync_tolerance_s == 0.008 && td.huber_px == 1.5 && td.outlier_marker_px == 4.0);
  CHECK(td.reprojection_gate_px == 4.0 && td.max_marker_distance_m == 10.0);
  CHECK(td.moving == NULL && td.fixed == NULL);
  CHECK_STATUS(dp_tracker_check(NULL), DP_ERR_NULL_POINTER);
  {
    dp_camera_report rep;
    CHECK_STATUS(dp_tracker_camera_report(NULL, 0, &rep), DP_ERR_NULL_POINTER);
  }
  dp_calibration_def_init(&cd);
  CHECK(cd.struct_size == sizeof cd && cd.squares_x == 5 && cd.squares_y == 7);
  CHECK(cd.square_m == 0.04 && cd.marker_m == 0.02 && cd.min_corners == 8);
  CHECK(strcmp(cd.dictionary, "DICT_6X6_250") == 0);

  /* A plain grey image has no markers: count 0, not an error. */
  memset(pixels, 200, sizeof pixels);
  img.data = pixels;
  img.width = 64;
  img.height = 48;
  img.stride = 64;
  img.format = DP_PIXEL_GRAY8;
  CHECK_STATUS(dp_detect_markers(&img, &dd, markers, 4, &count), DP_OK);
  CHECK(count == 0);
  CHECK_STATUS(dp_detect_markers(&img, NULL, NULL, 0, &count), DP_OK);
  CHECK_STATUS(dp_detect_markers(NULL, &dd, markers, 4, &count), DP_ERR_NULL_POINTER);
  CHECK_STATUS(dp_detect_markers(&img, &dd, markers, 4, NULL), DP_ERR_NULL_POINTER);
  img.format = 7;
  CHECK_STATUS(dp_detect_markers(&img, &dd, markers, 4, &count), DP_ERR_UNKNOWN_NAME);
  CHECK_MESSAGE("format");
  img.format = DP_PIXEL_BGR8; /* 3 bytes a pixel: a stride of 64 is too short */
  CHECK_STATUS(dp_detect_markers(&img, &dd, markers, 4, &count), DP_ERR_OUT_OF_RANGE);
  CHECK_MESSAGE("stride");
  img.stride = 192;
  CHECK_STATUS(dp_detect_markers(&img, &dd, markers, 4, &count), DP_OK);
  img.format = DP_PIXEL_RGB8;
  CHECK_STATUS(dp_detect_markers(&img, &dd, markers, 4, &count), DP_OK);
  img.width = 0;
  CHECK_STATUS(dp_detect_markers(&img, &dd, markers, 4, &count), DP_ERR_OUT_OF_RANGE);
  img.width = 64;
  img.data = NULL;
  CHECK_STATUS(dp_detect_markers(&img, &dd, markers, 4, &count), DP_ERR_NULL_POINTER);
  img.data = pixels;

  dd.dictionary = "DICT_NO_SUCH";
  CHECK_STATUS(dp_detect_markers(&img, &dd, markers, 4, &count), DP_ERR_UNKNOWN_NAME);
  CHECK_MESSAGE("DICT_NO_SUCH");
  dd.dictionary = NULL;
  CHECK_STATUS(dp_detect_markers(&img, &dd, markers, 4, &count), DP_ERR_NULL_POINTER);
  dp_detect_def_init(&dd);
  dd.refinement = 9;
  CHECK_STATUS(dp_detect_markers(&img, &dd, markers, 4, &count), DP_ERR_UNKNOWN_NAME);
  dp_detect_def_init(&dd);
  dd.marker_side = -0.01;
  CHECK_STATUS(dp_detect_markers(&img, &dd, markers, 4, &count), DP_ERR_OUT_OF_RANGE);
  dd.marker_side = NAN;
  CHECK_STATUS(dp_detect_markers(&img, &dd, markers, 4, &count), DP_ERR_OUT_OF_RANGE);
  dp_detect_def_init(&dd);
  dd.struct_size = 2;
  CHECK_STATUS(dp_detect_markers(&img, &dd, markers, 4, &count), DP_ERR_BAD_STRUCT_SIZE);
  dp_detect_def_init(&dd);
  dd.camera_file = "/nonexistent/camera.yml";
  CHECK_STATUS(dp_detect_markers(&img, &dd, markers, 4, &count), DP_ERR_IO);
  dp_detect_def_init(&dd);
  CHECK_STATUS(dp_detect_markers_file("/nonexistent/image.png", &dd, markers, 4, &count),
               DP_ERR_IO);
  CHECK_MESSAGE("/nonexistent/image.png");
  CHECK_STATUS(dp_detect_markers_file(NULL, &dd, markers, 4, &count), DP_ERR_NULL_POINTER);
}

static void calibration_arguments(const char *folder_without_board) {
  dp_calibration_def cd;
  dp_camera_calibration out[2];
  const char *missing[1] = {"/nonexistent/folder"};
  const char *one[1];
  one[0] = folder_without_board;
  dp_calibration_def_init(&cd);
  CHECK_STATUS(dp_calibrate_rig(NULL, 1, &cd, NULL, NULL, NULL, out), DP_ERR_NULL_POINTER);
  CHECK_STATUS(dp_calibrate_rig(missing, 1, &cd, NULL, NULL, NULL, NULL), DP_ERR_NULL_POINTER);
  CHECK_STATUS(dp_calibrate_rig(missing, 0, &cd, NULL, NULL, NULL, out), DP_ERR_OUT_OF_RANGE);
  CHECK_STATUS(dp_calibrate_rig(missing, 1, &cd, NULL, NULL, NULL, out), DP_ERR_IO);
  CHECK_MESSAGE("/nonexistent/folder");
  cd.marker_m = 0.05;
  CHECK_STATUS(dp_calibrate_rig(missing, 1, &cd, NULL, NULL, NULL, out), DP_ERR_OUT_OF_RANGE);
  dp_calibration_def_init(&cd);
  cd.square_m = INFINITY;
  CHECK_STATUS(dp_calibrate_rig(missing, 1, &cd, NULL, NULL, NULL, out), DP_ERR_NOT_FINITE);
  dp_calibration_def_init(&cd);
  cd.squares_x = 1;
  CHECK_STATUS(dp_calibrate_rig(missing, 1, &cd, NULL, NULL, NULL, out), DP_ERR_OUT_OF_RANGE);
  dp_calibration_def_init(&cd);
  cd.min_corners = 3;
  CHECK_STATUS(dp_calibrate_rig(missing, 1, &cd, NULL, NULL, NULL, out), DP_ERR_OUT_OF_RANGE);
  dp_calibration_def_init(&cd);
  cd.dictionary = "no such dictionary";
  CHECK_STATUS(dp_calibrate_rig(missing, 1, &cd, NULL, NULL, NULL, out), DP_ERR_UNKNOWN_NAME);
  dp_calibration_def_init(&cd);
  if (folder_without_board) {
    /* Marker images, but no ChArUco board of DICT_6X6_250 in them. */
    CHECK_STATUS(dp_calibrate_rig(one, 1, &cd, NULL, NULL, NULL, out), DP_ERR_TOO_FEW_POSES);
    CHECK_MESSAGE("camera 0");
    /* Issue 16: time limit and should_stop. With either, the calibration runs on a
     * worker while should_stop is polled on this thread every half millisecond; the
     * 88 frames take far longer than its six calls. Progress still counts every image
     * once, in order. Nothing is written after a stop. */
    {
      int calls = 0;
      int64_t progress[2] = {0, 0};
      struct stat st;
      CHECK(cd.time_limit_s == DP_NO_TIME_LIMIT && cd.should_stop == NULL);
      cd.should_stop = stop_after_five;
      cd.user = &calls;
      CHECK_STATUS(
          dp_calibrate_rig(one, 1, &cd, "calibration_cancelled", remember_progress, progress, out),
          DP_ERR_CANCELLED);
      CHECK_MESSAGE("should_stop");
      CHECK(calls == 6 && progress[0] < 88);
      CHECK(stat("calibration_cancelled", &st) != 0);
      cd.should_stop = NULL;
      cd.time_limit_s = 1e-9;
      CHECK_STATUS(dp_calibrate_rig(one, 1, &cd, NULL, NULL, NULL, out), DP_ERR_TIMEOUT);
      CHECK_MESSAGE("time limit");
      cd.time_limit_s = -1;
      CHECK_STATUS(dp_calibrate_rig(one, 1, &cd, NULL, NULL, NULL, out), DP_ERR_OUT_OF_RANGE);
      CHECK_MESSAGE("time_limit_s");
      /* A def from before the fields: no limit (the garbage -1 is not read). */
      cd.struct_size = (uint32_t)offsetof(dp_calibration_def, time_limit_s);
      CHECK_STATUS(dp_calibrate_rig(one, 1, &cd, NULL, NULL, NULL, out), DP_ERR_TOO_FEW_POSES);
      dp_calibration_def_init(&cd);
    }
  }
}

#ifdef DEMOPLAN_RECORDING_DIR
static void recording(const char *dir) {
  char rig[1024], objects[1024], frame[1024], calib[1024], folder[1024];
  dp_detect_def dd;
  dp_marker markers[64];
  dp_tracker *capture = NULL, *single = NULL, *limited = NULL, *none = (dp_tracker *)1;
  dp_tracker_def td;
  dp_demo *demo = NULL;
  dp_object_pose pose, other;
  dp_rank_def rank_def;
  dp_ranking *ranking = NULL;
  const char *cams[1];
  int64_t progress[2] = {0, 0};
  size_t count = 0, n = 0, frames, i, seen;
  double t = -1, rel_capture[7], rel_single[7], pg[7], pl[7];
  int calls = 0, k;
  static uint8_t small[64 * 48];
  dp_image img;

  snprintf(rig, sizeof rig, "%s/rig.json", dir);
  snprintf(objects, sizeof objects, "%s/objects.json", dir);
  snprintf(frame, sizeof frame, "%s/camera1/frame_0000.jpg", dir);
  snprintf(calib, sizeof calib, "%s/camera1.yml", dir);
  snprintf(folder, sizeof folder, "%s/camera1", dir);

  /* Detection with the buffer rule; ids are those of L (10-14) and G (0-5). */
  dp_detect_def_init(&dd);
  dd.dictionary = "DICT_5X5_100";
  CHECK_STATUS(dp_detect_markers_file(frame, &dd, NULL, 0, &count), DP_OK);
  CHECK(count >= 4);
  n = count;
  CHECK_STATUS(dp_detect_markers_file(frame, &dd, markers, 1, &count), DP_ERR_BUFFER_TOO_SMALL);
  CHECK(count == n);
  dd.camera_file = calib;
  dd.marker_side = 0.03;
  CHECK_STATUS(dp_detect_markers_file(frame, &dd, markers, 64, &count), DP_OK);
  CHECK(count == n);
  for (i = 0; i < count; ++i) {
    CHECK((markers[i].id >= 0 && markers[i].id <= 5) ||
          (markers[i].id >= 10 && markers[i].id <= 14));
    for (k = 0; k < 4; ++k) {
      CHECK(markers[i].corners[2 * k] >= 0 && markers[i].corners[2 * k] <= 1279);
      CHECK(markers[i].corners[2 * k + 1] >= 0 && markers[i].corners[2 * k + 1] <= 719);
    }
    CHECK(markers[i].has_pose == 1);
    CHECK(markers[i].pose[2] > 0.2 && markers[i].pose[2] < 1.0); /* in front, ~0.5 m */
    CHECK_NEAR(norm4(markers[i].pose + 3), 1.0, 1e-9);
    CHECK(markers[i].rms_px < 1.0 && markers[i].rms_px <= markers[i].alternative_rms_px);
  }

  /* The whole recording through dp_capture. */
  CHECK_STATUS(dp_capture(rig, objects, NULL, remember_progress, NULL, progress, &capture), DP_OK);
  frames = dp_tracker_frame_count(capture);
  CHECK(frames >= 20 && (int64_t)frames == progress[0] && progress[0] == progress[1]);
  CHECK(dp_tracker_camera_count(capture) == 3 && dp_tracker_object_count(capture) == 2);
  CHECK(strcmp(dp_tracker_object_name(capture, 0), "L") == 0);
  CHECK(strcmp(dp_tracker_object_name(capture, 1), "G") == 0);
  CHECK(dp_tracker_object_name(capture, 2) == NULL && dp_tracker_object_name(NULL, 0) == NULL);
  CHECK(dp_tracker_frame_count(NULL) == 0);
  CHECK_STATUS(dp_tracker_object_pose(capture, 3, 1, &t, &pose), DP_OK);
  CHECK_NEAR(t, 0.3, 1e-9); /* 10 Hz */
  CHECK(pose.found == 1 && pose.cameras >= 2 && pose.markers >= 3 &&
        pose.corners == 4 * pose.markers);
  CHECK(pose.rms_px < 1.0 && pose.confidence > 0.5 && pose.sigma_position_m < 0.001);
  CHECK_NEAR(norm4(pose.pose + 3), 1.0, 1e-9);
  CHECK_STATUS(dp_tracker_object_pose(capture, frames, 0, &t, &pose), DP_ERR_OUT_OF_RANGE);
  CHECK_STATUS(dp_tracker_object_pose(capture, 0, 2, &t, &pose), DP_ERR_OUT_OF_RANGE);
  CHECK_STATUS(dp_tracker_object_pose(capture, 0, 0, NULL, NULL), DP_ERR_NULL_POINTER);
  CHECK_STATUS(dp_tracker_sightings(capture, 0, 1, &seen), DP_OK);
  CHECK(seen == frames); /* every camera sees G in every frame */
  CHECK_STATUS(dp_tracker_sightings(capture, 3, 0, &seen), DP_ERR_OUT_OF_RANGE);

  /* The demonstration, and the ranking accepts it. */
  CHECK_STATUS(dp_tracker_demo(capture, "L", "G", 0.0, &demo), DP_OK);
  CHECK(dp_demo_count(demo) >= frames * 9 / 10 && dp_demo_has_times(demo) == 1);
  /* Each pose's confidence is the lower of both objects' in its frame. */
  CHECK(dp_demo_has_confidence(demo) == 1);
  {
    double *confidence = malloc(dp_demo_count(demo) * sizeof *confidence);
    size_t n_conf = 0, f, k = 0;
    CHECK_STATUS(dp_demo_confidences(demo, confidence, dp_demo_count(demo), &n_conf), DP_OK);
    for (f = 0; f < frames && k < n_conf; ++f) {
      dp_object_pose l, g;
      CHECK_STATUS(dp_tracker_object_pose(capture, f, 0, NULL, &l), DP_OK);
      CHECK_STATUS(dp_tracker_object_pose(capture, f, 1, NULL, &g), DP_OK);
      if (!l.found || !g.found) continue;
      CHECK(confidence[k] == (l.confidence < g.confidence ? l.confidence : g.confidence));
      CHECK(confidence[k] > 0.0 && confidence[k] <= 1.0);
      ++k;
    }
    CHECK(k == n_conf);
    free(confidence);
  }
  dp_rank_def_init(&rank_def);
  CHECK_STATUS(dp_demo_rank(demo, &rank_def, &ranking), DP_OK);
  CHECK(dp_ranking_count(ranking) == dp_demo_count(demo));
  dp_ranking_destroy(ranking);
  dp_demo_destroy(demo);
  demo = (dp_demo *)1;
  CHECK_STATUS(dp_tracker_demo(capture, "X", "G", 0.0, &demo), DP_ERR_UNKNOWN_NAME);
  CHECK(demo == NULL);
  CHECK_STATUS(dp_tracker_demo(capture, "L", "G", -1.0, &demo), DP_ERR_OUT_OF_RANGE);
  CHECK_STATUS(dp_tracker_demo(capture, "L", "G", NAN, &demo), DP_ERR_NOT_FINITE);
  CHECK_STATUS(dp_tracker_demo(capture, NULL, "G", 0.0, &demo), DP_ERR_NULL_POINTER);

  /* Under a limit the capture runs on a worker: the same frames and poses, progress
   * still once per frame and in order, on this thread. */
  dp_tracker_def_init(&td);
  CHECK(td.time_limit_s == DP_NO_TIME_LIMIT);
  td.time_limit_s = 3600;
  progress[0] = progress[1] = 0;
  CHECK_STATUS(dp_capture(rig, objects, &td, remember_progress, NULL, progress, &limited), DP_OK);
  CHECK(dp_tracker_frame_count(limited) == frames && progress[0] == (int64_t)frames);
  CHECK_STATUS(dp_tracker_object_pose(limited, 3, 0, &t, &other), DP_OK);
  CHECK_STATUS(dp_tracker_object_pose(capture, 3, 0, &t, &pose), DP_OK);
  CHECK(memcmp(pose.pose, other.pose, sizeof pose.pose) == 0);
  dp_tracker_destroy(limited);
  /* A limit that runs out (decoding one camera's frame alone takes longer), and bad
   * limits before any file is read. */
  td.time_limit_s = 1e-3;
  CHECK_STATUS(dp_capture(rig, objects, &td, NULL, NULL, NULL, &none), DP_ERR_TIMEOUT);
  CHECK(none == NULL);
  CHECK_MESSAGE("capturing the recording");
  td.time_limit_s = 0;
  CHECK_STATUS(dp_capture(rig, objects, &td, NULL, NULL, NULL, &none), DP_ERR_OUT_OF_RANGE);
  CHECK_MESSAGE("time_limit_s");
  td.time_limit_s = NAN;
  CHECK_STATUS(dp_capture(rig, objects, &td, NULL, NULL, NULL, &none), DP_ERR_NOT_FINITE);
  /* A def from before the field: no limit (the NaN is not read). */
  td.struct_size = (uint32_t)offsetof(dp_tracker_def, time_limit_s);
  CHECK_STATUS(dp_capture(rig, objects, &td, NULL, stop_after_five, &calls, &none),
               DP_ERR_CANCELLED);
  CHECK(calls == 6);

  /* Cancellation and bad files. */
  calls = 0;
  CHECK_STATUS(dp_capture(rig, objects, NULL, NULL, stop_after_five, &calls, &none),
               DP_ERR_CANCELLED);
  CHECK(none == NULL && calls == 6);
  CHECK_MESSAGE("should_stop");
  CHECK_STATUS(dp_capture("/nonexistent/rig.json", objects, NULL, NULL, NULL, NULL, &none),
               DP_ERR_IO);
  CHECK_STATUS(dp_capture(rig, "/nonexistent/objects.json", NULL, NULL, NULL, NULL, &none),
               DP_ERR_IO);
  CHECK_STATUS(dp_capture(NULL, objects, NULL, NULL, NULL, NULL, &none), DP_ERR_NULL_POINTER);
  CHECK_STATUS(dp_capture(rig, rig, NULL, NULL, NULL, NULL, &none),
               DP_ERR_PARSE); /* not a layout */

  /* One camera, frames pushed as files: G_T_L as the three-camera capture has it
   * (world frames differ, relative poses do not), within a single view's accuracy. */
  cams[0] = calib;
  CHECK_STATUS(dp_tracker_create(cams, NULL, 1, objects, NULL, &single), DP_OK);
  for (i = 0; i < 5; ++i) {
    snprintf(frame, sizeof frame, "%s/camera1/frame_%04u.jpg", dir, (unsigned)i);
    CHECK_STATUS(dp_tracker_push_file(single, 0, 0.1 * (double)i, frame), DP_OK);
  }
  CHECK_STATUS(dp_tracker_push_file(single, 0, 0.4, frame),
               DP_ERR_BAD_TIMESTAMPS); /* twice in a frame */
  CHECK_STATUS(dp_tracker_push_file(single, 0, 0.2, frame), DP_ERR_BAD_TIMESTAMPS); /* backwards */
  CHECK_STATUS(dp_tracker_push_file(single, 1, 0.5, frame), DP_ERR_OUT_OF_RANGE);
  CHECK_STATUS(dp_tracker_push_file(single, 0, NAN, frame), DP_ERR_NOT_FINITE);
  CHECK_STATUS(dp_tracker_push_file(single, 0, 0.5, "/nonexistent.jpg"), DP_ERR_IO);
  memset(small, 128, sizeof small);
  img.data = small;
  img.width = 64;
  img.height = 48;
  img.stride = 64;
  img.format = DP_PIXEL_GRAY8;
  CHECK_STATUS(dp_tracker_push_frame(single, 0, 0.5, &img), DP_ERR_INVALID_ARGUMENT);
  CHECK_MESSAGE("1280x720");
  CHECK(dp_tracker_frame_count(single) == 4); /* the fifth is still open */
  CHECK_STATUS(dp_tracker_flush(single), DP_OK);
  CHECK_STATUS(dp_tracker_flush(NULL), DP_ERR_NULL_POINTER);
  CHECK(dp_tracker_frame_count(single) == 5);
  for (i = 0; i < 5; ++i) {
    CHECK_STATUS(dp_tracker_object_pose(single, i, 0, NULL, &pose), DP_OK);
    CHECK_STATUS(dp_tracker_object_pose(single, i, 1, NULL, &other), DP_OK);
    CHECK(pose.found == 1 && other.found == 1 && pose.cameras == 1);
    if (!pose.found || !other.found) continue;
    CHECK_STATUS(dp_pose_relative(other.pose, pose.pose, rel_single), DP_OK);
    CHECK_STATUS(dp_tracker_object_pose(capture, i, 0, NULL, &pose), DP_OK);
    CHECK_STATUS(dp_tracker_object_pose(capture, i, 1, NULL, &other), DP_OK);
    memcpy(pl, pose.pose, sizeof pl);
    memcpy(pg, other.pose, sizeof pg);
    CHECK_STATUS(dp_pose_relative(pg, pl, rel_capture), DP_OK);
    for (k = 0; k < 3; ++k) CHECK_NEAR(rel_single[k], rel_capture[k], 0.003);
  }
  dp_tracker_destroy(single);
  dp_tracker_destroy(capture);
  dp_tracker_destroy(NULL);

  calibration_arguments(folder);
}
#endif

int main(void) {
  defaults_and_bad_images();
#ifdef DEMOPLAN_RECORDING_DIR
  recording(DEMOPLAN_RECORDING_DIR);
#else
  calibration_arguments(NULL);
  printf(
      "capi_vision: no example recording in this build (vision tests off): its checks skipped\n");
#endif
  return dp_test_finish("capi_vision");
}
