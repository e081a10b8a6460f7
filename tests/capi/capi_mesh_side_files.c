/* C API, issue 16: the files a mesh names that assimp opens by itself (a glTF's external
 * buffer) are checked like every input file before assimp runs: a FIFO (which would
 * block the loader until its 30 s limit), a directory or a file over the mesh cap is
 * DP_ERR_IO naming it. An OBJ's material libraries are never opened (issue 15: OBJ has
 * a reader of its own). */
#define _POSIX_C_SOURCE 200809L
#include <sys/stat.h>
#include <unistd.h>

#include "check.h"

static const char *const obj_body = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";

static void write_obj(const char *path, const char *mtllib) {
  FILE *f = fopen(path, "w");
  CHECK(f != NULL);
  if (!f) return;
  fprintf(f, "mtllib %s\n%s", mtllib, obj_body);
  fclose(f);
}

/* OBJ has a reader of its own, which never opens the material libraries an OBJ names:
 * a FIFO (which blocked assimp's helper until its 30 s limit), a directory or a library
 * over the mesh cap is no concern of the load, which reads the OBJ alone. */
static void test_obj(void) {
  dp_mesh *mesh = NULL;
  unlink("side_fifo.mtl");
  CHECK(mkfifo("side_fifo.mtl", 0600) == 0);
  write_obj("side_fifo.obj", "side_fifo.mtl");
  CHECK_STATUS(dp_mesh_load("side_fifo.obj", NULL, &mesh), DP_OK);
  CHECK(dp_mesh_triangle_count(mesh) == 1);
  dp_mesh_destroy(mesh);

  rmdir("side_dir.mtl");
  CHECK(mkdir("side_dir.mtl", 0700) == 0);
  write_obj("side_dir.obj", "side_dir.mtl");
  CHECK_STATUS(dp_mesh_load("side_dir.obj", NULL, &mesh), DP_OK);
  dp_mesh_destroy(mesh);

  /* The mesh cap applies to the OBJ itself. */
  CHECK_STATUS(dp_set_input_limit(DP_INPUT_MESH, 10), DP_OK);
  CHECK_STATUS(dp_mesh_load("side_dir.obj", NULL, &mesh), DP_ERR_IO);
  CHECK_MESSAGE("side_dir.obj");
  CHECK_MESSAGE("10-byte limit");
  CHECK_STATUS(dp_set_input_limit(DP_INPUT_MESH, 0), DP_OK);
}

static void test_gltf(void) {
  dp_mesh *mesh = (dp_mesh *)1;
  unlink("side_fifo.bin");
  CHECK(mkfifo("side_fifo.bin", 0600) == 0);
  write_text("side_fifo.gltf",
             "{\"asset\": {\"version\": \"2.0\"}, \"buffers\": [{\"uri\": \"side_fifo.bin\", "
             "\"byteLength\": 36}]}");
  CHECK_STATUS(dp_mesh_load("side_fifo.gltf", NULL, &mesh), DP_ERR_IO);
  CHECK_MESSAGE("side_fifo.bin");
  CHECK_MESSAGE("glTF buffer");
  CHECK(mesh == NULL);
  /* Percent-encoded: assimp decodes the URI. */
  unlink("side fifo.bin");
  CHECK(mkfifo("side fifo.bin", 0600) == 0);
  write_text("side_fifo_pct.gltf",
             "{\"asset\": {\"version\": \"2.0\"}, \"buffers\": [{\"uri\": \"side%20fifo.bin\", "
             "\"byteLength\": 36}]}");
  CHECK_STATUS(dp_mesh_load("side_fifo_pct.gltf", NULL, &mesh), DP_ERR_IO);
  CHECK_MESSAGE("side fifo.bin");
}

int main(void) {
  test_obj();
  test_gltf();
  return dp_test_finish("capi_mesh_side_files");
}
