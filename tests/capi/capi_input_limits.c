/* C API, issue 16: the size cap of each input kind is the DP_MAX_* default until
 * dp_set_input_limit changes it, for files named inside other files and for the files
 * the isolated loader's helper reads itself (a calibration file). */
#include <stdint.h>
#include <stdlib.h>

#include "check.h"

static const char *const calibration_yaml =
    "%YAML:1.0\n---\nimage_width: 64\nimage_height: 48\n"
    "camera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n"
    "   data: [ 50., 0., 32., 0., 50., 24., 0., 0., 1. ]\n"
    "distortion_coefficients: !!opencv-matrix\n   rows: 1\n   cols: 5\n   dt: d\n"
    "   data: [ 0., 0., 0., 0., 0. ]\n";

static void test_defaults_and_kinds(void) {
  CHECK(dp_input_limit(DP_INPUT_CSV) == DP_MAX_CSV_BYTES);
  CHECK(dp_input_limit(DP_INPUT_JSON) == DP_MAX_JSON_BYTES);
  CHECK(dp_input_limit(DP_INPUT_XML) == DP_MAX_XML_BYTES);
  CHECK(dp_input_limit(DP_INPUT_MESH) == DP_MAX_MESH_BYTES);
  CHECK(dp_input_limit(DP_INPUT_CALIBRATION) == DP_MAX_CALIBRATION_BYTES);
  CHECK(dp_input_limit(DP_INPUT_IMAGE) == DP_MAX_IMAGE_BYTES);
  CHECK(dp_input_limit(0) == 0 && dp_input_limit(7) == 0);
  CHECK_STATUS(dp_set_input_limit(0, 10), DP_ERR_UNKNOWN_NAME);
  CHECK_MESSAGE("DP_INPUT_CSV");
  CHECK_STATUS(dp_set_input_limit(7, 10), DP_ERR_UNKNOWN_NAME);
}

static void test_csv_and_scene(void) {
  dp_demo *demo = NULL;
  dp_scene *scene = NULL;
  write_text("caps.csv", "t,x,y,z,qw,qx,qy,qz\n0,0,0,0,1,0,0,0\n1,1,0,0,1,0,0,0\n");
  CHECK_STATUS(dp_set_input_limit(DP_INPUT_CSV, 40), DP_OK);
  CHECK(dp_input_limit(DP_INPUT_CSV) == 40);
  CHECK_STATUS(dp_demo_load_csv("caps.csv", &demo), DP_ERR_IO);
  CHECK_MESSAGE("caps.csv");
  CHECK_MESSAGE("40-byte limit");
  CHECK(demo == NULL);
  CHECK_STATUS(dp_set_input_limit(DP_INPUT_CSV, 0), DP_OK); /* the default again */
  CHECK(dp_input_limit(DP_INPUT_CSV) == DP_MAX_CSV_BYTES);
  CHECK_STATUS(dp_demo_load_csv("caps.csv", &demo), DP_OK);
  dp_demo_destroy(demo);

  /* A mesh named in a scene file gets the mesh cap, the scene file the JSON cap. */
  CHECK_STATUS(dp_set_input_limit(DP_INPUT_MESH, 1000), DP_OK);
  CHECK_STATUS(dp_scene_load(DEMOPLAN_SOURCE_DIR "/examples/scenes/l_insertion/scene.json", &scene),
               DP_ERR_IO);
  CHECK_MESSAGE("1000-byte limit");
  CHECK_MESSAGE("G.stl");
  CHECK_STATUS(dp_set_input_limit(DP_INPUT_MESH, 0), DP_OK);
  CHECK_STATUS(dp_set_input_limit(DP_INPUT_JSON, 100), DP_OK);
  CHECK_STATUS(dp_scene_load(DEMOPLAN_SOURCE_DIR "/examples/scenes/l_insertion/scene.json", &scene),
               DP_ERR_IO);
  CHECK_MESSAGE("scene file");
  CHECK_STATUS(dp_set_input_limit(DP_INPUT_JSON, 0), DP_OK);
  CHECK_STATUS(dp_scene_load(DEMOPLAN_SOURCE_DIR "/examples/scenes/l_insertion/scene.json", &scene),
               DP_OK);
  dp_scene_destroy(scene);
}

/* A calibration file above the 16 MiB default (padded with a YAML comment) is refused,
 * then read once the cap is raised: also by the isolated helper, which reads the file
 * itself and so must have been handed the raised cap. */
static void test_calibration_through_the_helper(void) {
  const size_t pad = (size_t)DP_MAX_CALIBRATION_BYTES + 1000;
  static uint8_t pixels[64 * 48];
  dp_detect_def dd;
  dp_image img;
  dp_marker markers[4];
  size_t count = 0;
  FILE *f = fopen("caps_camera.yml", "wb");
  char *comment = malloc(pad);
  CHECK(f != NULL && comment != NULL);
  if (!f || !comment) return;
  memset(comment, 'x', pad);
  comment[0] = '#';
  comment[pad - 1] = '\n';
  CHECK(fputs(calibration_yaml, f) >= 0);
  CHECK(fwrite(comment, 1, pad, f) == pad);
  fclose(f);
  free(comment);

  memset(pixels, 200, sizeof pixels);
  img.data = pixels;
  img.width = 64;
  img.height = 48;
  img.stride = 64;
  img.format = DP_PIXEL_GRAY8;
  dp_detect_def_init(&dd);
  dd.camera_file = "caps_camera.yml";
  dd.marker_side = 0.02;
  CHECK_STATUS(dp_detect_markers(&img, &dd, markers, 4, &count), DP_ERR_IO);
  CHECK_MESSAGE("caps_camera.yml");
  CHECK_MESSAGE("limit");
  CHECK_STATUS(dp_set_input_limit(DP_INPUT_CALIBRATION, 32ull << 20), DP_OK);
  CHECK_STATUS(dp_detect_markers(&img, &dd, markers, 4, &count), DP_OK);
  CHECK(count == 0);
  CHECK_STATUS(dp_set_input_limit(DP_INPUT_CALIBRATION, 0), DP_OK);
}

int main(void) {
  test_defaults_and_kinds();
  test_csv_and_scene();
  test_calibration_through_the_helper();
  return dp_test_finish("capi_input_limits");
}
