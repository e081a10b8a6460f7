/* The pose-array-only C client of bench/startup.py (issue 12): a program linked with
 * libdemoplan that ranks and plans from pose arrays and never calls a vision function.
 *   startup_client version  load + dp_version_string, nothing else (its start time)
 *   startup_client plan     rank and plan (tests/capi/pose_array_job.h), then print what
 *                           is mapped as JSON
 *   startup_client vision   the same after one vision call, which loads the module */
#include <stdio.h>
#include <string.h>

#include "demoplan.h"
#include "pose_array_job.h"

/* Distinct mapped files whose name has ".so" (the shared objects), and whether any is
 * OpenCV's; the path of libdemoplan. */
static void print_mappings(void) {
  static char seen[1024][512];
  char line[4096], libdemoplan[512] = "";
  size_t n = 0, i;
  int opencv = 0;
  FILE *f = fopen("/proc/self/maps", "r");
  if (!f) return;
  while (fgets(line, sizeof line, f)) {
    char *path = strchr(line, '/');
    if (!path || !strstr(path, ".so")) continue;
    path[strcspn(path, "\n")] = 0;
    for (i = 0; i < n && strcmp(seen[i], path) != 0; ++i) {
    }
    if (i < n || n == 1024) continue;
    snprintf(seen[n++], sizeof seen[0], "%s", path);
    if (strstr(path, "libopencv")) opencv = 1;
    if (strstr(path, "/libdemoplan.so")) snprintf(libdemoplan, sizeof libdemoplan, "%s", path);
  }
  fclose(f);
  printf("{\"shared_objects\": %zu, \"opencv\": %s, \"libdemoplan\": \"%s\"}\n", n,
         opencv ? "true" : "false", libdemoplan);
}

int main(int argc, char **argv) {
  const char *mode = argc > 1 ? argv[1] : "version";
  if (strcmp(mode, "version") == 0) return puts(dp_version_string()) < 0;
  if (dp_job_rank_and_plan() != 0) return 1;
  if (strcmp(mode, "vision") == 0) {
    static unsigned char pixels[64 * 64];
    dp_image img = {pixels, 64, 64, 64, DP_PIXEL_GRAY8};
    size_t count = 0;
    if (dp_detect_markers(&img, NULL, NULL, 0, &count) != DP_OK) {
      fprintf(stderr, "dp_detect_markers: %s\n", dp_last_error());
      return 1;
    }
  }
  print_mappings();
  return 0;
}
