/* A user's program: links the installed demoplan through pkg-config or CMake, ranks a
 * small demonstration and prints the best key pose, then loads an STL file (demoplan's
 * own reader, issue 15), and searches an image for markers, which loads the installed
 * vision module (issue 12; linked in when built from libdemoplan.a). With the
 * argument --without-vision it expects that call to fail with DP_ERR_UNSUPPORTED and a
 * message naming the module (which run.sh has moved away). Exit status 0 means it
 * worked. */
#include <demoplan.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

/* Writes a one-triangle binary STL and loads it; 0 when it has one triangle. */
static int load_a_mesh(void) {
  const char *path = "consumer_triangle.stl";
  unsigned char stl[134] = {0};
  const float corners[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  dp_mesh *mesh = NULL;
  FILE *f = fopen(path, "wb");
  stl[80] = 1;
  memcpy(stl + 96, corners, sizeof corners);
  if (!f || fwrite(stl, 1, sizeof stl, f) != sizeof stl) return 1;
  fclose(f);
  if (dp_mesh_load(path, NULL, &mesh) != DP_OK) {
    fprintf(stderr, "dp_mesh_load failed: %s\n", dp_last_error());
    return 1;
  }
  printf("mesh: %zu triangle(s)\n", dp_mesh_triangle_count(mesh));
  dp_mesh_destroy(mesh);
  remove(path);
  return 0;
}

/* A blank image has no marker: 0 when the call's outcome is the expected one. */
static int detect_markers(int without_vision) {
  static unsigned char pixels[32 * 32];
  dp_image img;
  size_t count = 99;
  dp_status s;
  img.data = pixels;
  img.width = img.height = 32;
  img.stride = 32;
  img.format = DP_PIXEL_GRAY8;
  s = dp_detect_markers(&img, NULL, NULL, 0, &count);
  if (without_vision) {
    if (s != DP_ERR_UNSUPPORTED || !strstr(dp_last_error(), "libdemoplan-vision.so")) {
      fprintf(stderr, "without the vision module: %s, '%s'\n", dp_status_string(s),
              dp_last_error());
      return 1;
    }
    printf("markers: %s\n", dp_last_error());
    return 0;
  }
  if (s != DP_OK || count != 0) {
    fprintf(stderr, "dp_detect_markers failed: %s\n", dp_last_error());
    return 1;
  }
  printf("markers: %zu in a blank image\n", count);
  return 0;
}

int main(int argc, char **argv) {
  const int without_vision = argc > 1 && strcmp(argv[1], "--without-vision") == 0;
  double poses[40 * 7];
  dp_demo *demo = NULL;
  dp_ranking *ranking = NULL;
  dp_keypose best[40];
  dp_rank_def def;
  size_t count = 0;
  int i;
  for (i = 0; i < 40; ++i) {
    double yaw = atan((i - 25) / 3.0);
    double *p = poses + 7 * i;
    p[0] = 0.01 * i;
    p[1] = p[2] = 0.0;
    p[3] = cos(yaw / 2);
    p[4] = p[5] = 0.0;
    p[6] = sin(yaw / 2);
  }
  if (dp_version_number() / 10000 != DP_VERSION_MAJOR) {
    fprintf(stderr, "header/library major version mismatch\n");
    return 1;
  }
  /* The smoothing spline: a degree-7 polynomial fitted to this arctangent ranks the
   * last pose first (end effect), which is what the spline exists to avoid. */
  dp_rank_def_init(&def);
  def.fit = DP_FIT_SPLINE;
  if (dp_demo_from_poses(poses, NULL, 40, &demo) != DP_OK ||
      dp_demo_rank(demo, &def, &ranking) != DP_OK ||
      dp_ranking_keyposes(ranking, best, 40, &count) != DP_OK) {
    fprintf(stderr, "demoplan failed: %s\n", dp_last_error());
    return 1;
  }
  printf("demoplan %s: best key pose index %llu (%s), derivative %.3f\n", dp_version_string(),
         (unsigned long long)best[0].index, dp_coordinate_name(dp_ranking_coordinate(ranking)),
         best[0].derivative);
  dp_ranking_destroy(ranking);
  dp_demo_destroy(demo);
  /* The steepest yaw is at index 25. */
  if (best[0].index < 24 || best[0].index > 26) return 1;
  return load_a_mesh() || detect_markers(without_vision);
}
