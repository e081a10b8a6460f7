/* C API, issue 16: an undecodable video fails with DP_ERR_PARSE and nothing on stderr
 * or stdout:
 * FFmpeg (through OpenCV) is asked to be quiet and GStreamer is not tried. A value of
 * OPENCV_FFMPEG_LOGLEVEL the user sets wins, which the second half shows (and which
 * proves the stderr capture sees FFmpeg's messages at all). */
#define _POSIX_C_SOURCE 200809L
#include <fcntl.h>
#include <stdlib.h>
#include <unistd.h>

#include "check.h"

/* Runs dp_capture on the bad video with fds 1 and 2 sent to a file (OpenCV prints
 * FFmpeg's messages on stdout once OPENCV_FFMPEG_LOGLEVEL is set, FFmpeg itself on
 * stderr); returns the bytes written. */
static long output_bytes_of_capture(void) {
  dp_tracker *tracker = (dp_tracker *)1;
  const int saved_out = dup(1), saved_err = dup(2);
  const int fd = open("quiet_output.txt", O_WRONLY | O_CREAT | O_TRUNC, 0600);
  long bytes;
  CHECK(saved_out >= 0 && saved_err >= 0 && fd >= 0);
  fflush(stdout);
  fflush(stderr);
  dup2(fd, 1);
  dup2(fd, 2);
  CHECK_STATUS(dp_capture("quiet_rig.json", "quiet_objects.json", NULL, NULL, NULL, NULL, &tracker),
               DP_ERR_PARSE);
  fflush(stdout);
  fflush(stderr);
  dup2(saved_out, 1);
  dup2(saved_err, 2);
  close(saved_out);
  close(saved_err);
  CHECK_MESSAGE("quiet_bad.mp4");
  CHECK(tracker == NULL);
  bytes = (long)lseek(fd, 0, SEEK_END);
  close(fd);
  return bytes;
}

int main(void) {
  long bytes;
  write_text("quiet_cam.yml",
             "%YAML:1.0\n---\nimage_width: 640\nimage_height: 480\n"
             "camera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n"
             "   data: [ 500., 0., 320., 0., 510., 240., 0., 0., 1. ]\n"
             "distortion_coefficients: !!opencv-matrix\n   rows: 1\n   cols: 5\n   dt: d\n"
             "   data: [ 0., 0., 0., 0., 0. ]\n");
  write_text("quiet_objects.json",
             "{\"dictionary\": \"DICT_6X6_250\", \"objects\": [{\"name\": \"L\", \"markers\": "
             "[{\"id\": 1, \"side\": 0.04}]}]}");
  write_text("quiet_bad.mp4", "this is not a video, whatever its name says\n");
  write_text("quiet_rig.json",
             "{\"cameras\": [{\"calibration\": \"quiet_cam.yml\", \"video\": \"quiet_bad.mp4\", "
             "\"world_T_camera\": {\"xyz\": [0, 0, 0]}}]}");
  unsetenv("OPENCV_FFMPEG_LOGLEVEL");
  unsetenv("OPENCV_FFMPEG_DEBUG");
  bytes = output_bytes_of_capture();
  printf("output during a failed video open: %ld bytes\n", bytes);
  CHECK(bytes == 0);

  setenv("OPENCV_FFMPEG_LOGLEVEL", "16", 1); /* AV_LOG_ERROR: the user wants FFmpeg's errors */
  bytes = output_bytes_of_capture();
  printf("with OPENCV_FFMPEG_LOGLEVEL=16: %ld bytes\n", bytes);
  CHECK(bytes > 0);
  return dp_test_finish("capi_quiet");
}
