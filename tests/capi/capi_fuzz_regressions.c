/* Inputs the fuzzers of tests/fuzz found (docs/reliability.md), each with the status and
 * message it must now get, isolated and in-process. (fuzz_path_json's is in
 * capi_path_load.) */
#define _POSIX_C_SOURCE 200809L /* setenv */
#include <stdlib.h>

#include "check.h"

#define REGRESSIONS DEMOPLAN_SOURCE_DIR "/tests/fuzz/regressions/"

/* fuzz_mesh_ply: a header line with an unknown keyword ('pr]operty') made assimp spin
 * forever: in the helper until its 30 s limit, in-process for ever. demoplan's PLY
 * reader (which replaced assimp for PLY) rejects the line. The isolation switch no
 * longer matters for PLY; both settings are kept to show it. */
static void ply_unknown_header_keyword(void) {
  const char *isolation[] = {"on", "off"};
  int k;
  for (k = 0; k < 2; ++k) {
    dp_mesh *mesh = NULL;
    setenv("DEMOPLAN_ISOLATION", isolation[k], 1);
    CHECK_STATUS(dp_mesh_load(REGRESSIONS "ply_unknown_header_keyword.ply", NULL, &mesh),
                 DP_ERR_PARSE);
    CHECK_MESSAGE("PLY header line 4: unknown header keyword 'pr]operty'");
    CHECK(mesh == NULL);
  }
  unsetenv("DEMOPLAN_ISOLATION");
}

/* fuzz_mesh_ply again: 'end_header' glued to the end of a property line (after a name of
 * binary bytes) made assimp spin the same way. It must start a line. */
static void ply_end_header_inside_a_line(void) {
  const char *isolation[] = {"on", "off"};
  int k;
  for (k = 0; k < 2; ++k) {
    dp_mesh *mesh = NULL;
    setenv("DEMOPLAN_ISOLATION", isolation[k], 1);
    CHECK_STATUS(dp_mesh_load(REGRESSIONS "ply_end_header_inside_property_line.ply", NULL, &mesh),
                 DP_ERR_PARSE);
    CHECK_MESSAGE("PLY header without 'end_header' at the start of a line");
    CHECK(mesh == NULL);
  }
  unsetenv("DEMOPLAN_ISOLATION");
}

/* And NUL bytes inside a property line of the header. */
static void ply_nul_bytes_in_header(void) {
  const char *isolation[] = {"on", "off"};
  int k;
  for (k = 0; k < 2; ++k) {
    dp_mesh *mesh = NULL;
    setenv("DEMOPLAN_ISOLATION", isolation[k], 1);
    CHECK_STATUS(dp_mesh_load(REGRESSIONS "ply_nul_bytes_in_header.ply", NULL, &mesh),
                 DP_ERR_PARSE);
    CHECK_MESSAGE("PLY header line 4: control byte 0x00 in the header");
    CHECK(mesh == NULL);
  }
  unsetenv("DEMOPLAN_ISOLATION");
}

/* The fourth form (it was kept in tests/fuzz/open/ while assimp read PLY): a second
 * 'ply' / 'format' line glued to the first ('format ascii 1.0ply') and data glued to
 * 'end_header', with a control byte in that line. Isolated it was DP_ERR_TIMEOUT at the
 * call's limit, in-process it hung. */
static void ply_format_line_glued_to_ply(void) {
  const char *isolation[] = {"on", "off"};
  int k;
  for (k = 0; k < 2; ++k) {
    dp_mesh *mesh = NULL;
    setenv("DEMOPLAN_ISOLATION", isolation[k], 1);
    CHECK_STATUS(dp_mesh_load(REGRESSIONS "ply_format_line_glued_to_ply.ply", NULL, &mesh),
                 DP_ERR_PARSE);
    CHECK_MESSAGE("PLY header line 8: control byte 0x1A in the header");
    CHECK(mesh == NULL);
  }
  unsetenv("DEMOPLAN_ISOLATION");
}

int main(void) {
  ply_unknown_header_keyword();
  ply_end_header_inside_a_line();
  ply_nul_bytes_in_header();
  ply_format_line_glued_to_ply();
  return dp_test_finish("capi_fuzz_regressions");
}
