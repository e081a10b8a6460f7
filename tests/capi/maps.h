/* What the process has mapped: /proc/self/maps, for the tests of which shared objects a
 * call loads (Linux). */
#ifndef DP_TEST_MAPS_H
#define DP_TEST_MAPS_H

#include <stdio.h>
#include <string.h>

/* 1 when a mapped file's path contains `part`, 0 when none does, -1 without /proc. */
static int dp_mapped(const char *part) {
  char line[4096];
  int found = 0;
  FILE *f = fopen("/proc/self/maps", "r");
  if (!f) return -1;
  while (!found && fgets(line, sizeof line, f)) found = strstr(line, part) != NULL;
  fclose(f);
  return found;
}

#endif
