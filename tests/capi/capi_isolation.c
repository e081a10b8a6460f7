/* C API, issue 15: hostile mesh and calibration files cannot take the process down.
 * assimp (COLLADA, glTF) and cv::FileStorage run in the isolated loader's helpers: a crash there is
 * DP_ERR_PARSE naming the file and the signal, and this process carries on. The
 * environment switches: DEMOPLAN_ISOLATION=off, a helper folder that does not exist,
 * a malformed limit. */
#define _POSIX_C_SOURCE 200809L
#include <stdlib.h>

#include "check.h"

#define HOSTILE DEMOPLAN_SOURCE_DIR "/tests/data/hostile/"

/* ASan catches a segfault itself and reports it; the helper then ends with its code.
 * (gcc says ASan is on with __SANITIZE_ADDRESS__, clang 14 with __has_feature.) */
#if defined(__SANITIZE_ADDRESS__)
#define DP_TEST_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define DP_TEST_ASAN 1
#endif
#endif
#ifdef DP_TEST_ASAN
#define SEGFAULT "the loader was stopped by AddressSanitizer"
#else
#define SEGFAULT "the loader crashed with SIGSEGV"
#endif

/* A COLLADA triangle, in the working directory: COLLADA is read by assimp, so by the
 * helper (STL, OBJ and PLY have readers of their own, in this process). */
static const char *one_triangle_dae(void) {
  static const char *path = "capi_isolation_triangle.dae";
  write_text(
      path,
      "<?xml version=\"1.0\"?>\n<COLLADA xmlns=\"http://www.collada.org/2005/11/COLLADASchema\" "
      "version=\"1.4.1\"><library_geometries><geometry id=\"g\"><mesh><source id=\"p\">"
      "<float_array id=\"pa\" count=\"9\">0 0 0 1 0 0 0 1 0</float_array><technique_common>"
      "<accessor source=\"#pa\" count=\"3\" stride=\"3\"><param name=\"X\" type=\"float\"/>"
      "<param name=\"Y\" type=\"float\"/><param name=\"Z\" type=\"float\"/></accessor>"
      "</technique_common></source><vertices id=\"v\"><input semantic=\"POSITION\" source=\"#p\"/>"
      "</vertices><triangles count=\"1\"><input semantic=\"VERTEX\" source=\"#v\" offset=\"0\"/>"
      "<p>0 1 2</p></triangles></mesh></geometry></library_geometries><library_visual_scenes>"
      "<visual_scene id=\"s\"><node><instance_geometry url=\"#g\"/></node></visual_scene>"
      "</library_visual_scenes><scene><instance_visual_scene url=\"#s\"/></scene></COLLADA>\n");
  return path;
}

static void hostile_meshes_are_parse_errors(void) {
  dp_mesh *mesh = (dp_mesh *)1;
  CHECK_STATUS(dp_mesh_load(HOSTILE "dae_float_array_without_count.dae", NULL, &mesh),
               DP_ERR_PARSE);
  CHECK(mesh == NULL);
  CHECK_MESSAGE("dae_float_array_without_count.dae");
  CHECK_MESSAGE(SEGFAULT);
  /* assimp aborted on this one in the helper; the PLY reader rejects it in this process. */
  CHECK_STATUS(dp_mesh_load(HOSTILE "ply_empty_face.ply", NULL, &mesh), DP_ERR_PARSE);
  CHECK_MESSAGE("PLY face 0 has no vertex indices");
  CHECK_STATUS(dp_mesh_load(HOSTILE "glb_chunk_length_ffffffff.glb", NULL, &mesh), DP_ERR_PARSE);
  CHECK_MESSAGE("declares 4294967295 bytes");
  /* The process is intact: the next load works. */
  CHECK_STATUS(dp_mesh_load(one_triangle_dae(), NULL, &mesh), DP_OK);
  CHECK(dp_mesh_triangle_count(mesh) == 1);
  dp_mesh_destroy(mesh);
}

static void hostile_calibration_files_are_parse_errors(void) {
  /* The marker layout is read first; the calibration files then fail. */
  const char *objects = "capi_isolation_objects.json";
  const char layout[] =
      "{\"dictionary\": \"DICT_4X4_50\", \"objects\": [{\"name\": \"A\", "
      "\"markers\": [{\"id\": 0, \"side\": 0.05}]}]}";
  const char *cameras[1] = {HOSTILE "xml_truncated_after_attribute.xml"};
  dp_tracker *tracker = NULL;
  FILE *f = fopen(objects, "wb");
  CHECK(f != NULL);
  if (f) {
    CHECK(fwrite(layout, 1, sizeof layout - 1, f) == sizeof layout - 1);
    fclose(f);
  }
  CHECK_STATUS(dp_tracker_create(cameras, NULL, 1, objects, NULL, &tracker), DP_ERR_PARSE);
  CHECK_MESSAGE(SEGFAULT);
  cameras[0] = HOSTILE "yaml_alias_bomb.yml";
  CHECK_STATUS(dp_tracker_create(cameras, NULL, 1, objects, NULL, &tracker), DP_ERR_PARSE);
  CHECK_MESSAGE("a YAML anchor");
  CHECK(tracker == NULL);
}

static void environment_switches(void) {
  dp_mesh *mesh = NULL;
  setenv("DEMOPLAN_LOADER_DIR", "/nonexistent", 1);
  CHECK_STATUS(dp_mesh_load(one_triangle_dae(), NULL, &mesh), DP_ERR_UNSUPPORTED);
  CHECK_MESSAGE("/nonexistent/demoplan-mesh-loader");
  /* In-process loading needs no helper. */
  setenv("DEMOPLAN_ISOLATION", "off", 1);
  CHECK_STATUS(dp_mesh_load(one_triangle_dae(), NULL, &mesh), DP_OK);
  dp_mesh_destroy(mesh);
  unsetenv("DEMOPLAN_ISOLATION");
  /* Nor do the formats with readers of their own. */
  CHECK_STATUS(dp_mesh_load(DEMOPLAN_SOURCE_DIR "/examples/scenes/l_insertion/L.stl", NULL, &mesh),
               DP_OK);
  dp_mesh_destroy(mesh);
  unsetenv("DEMOPLAN_LOADER_DIR");
  setenv("DEMOPLAN_LOADER_MEMORY_LIMIT_MB", "lots", 1);
  CHECK_STATUS(dp_mesh_load(one_triangle_dae(), NULL, &mesh), DP_ERR_OUT_OF_RANGE);
  CHECK_MESSAGE("DEMOPLAN_LOADER_MEMORY_LIMIT_MB = 'lots'");
  unsetenv("DEMOPLAN_LOADER_MEMORY_LIMIT_MB");
  CHECK_STATUS(dp_mesh_load(one_triangle_dae(), NULL, &mesh), DP_OK);
  dp_mesh_destroy(mesh);
}

int main(void) {
  hostile_meshes_are_parse_errors();
  hostile_calibration_files_are_parse_errors();
  environment_switches();
  return dp_test_finish("capi_isolation");
}
