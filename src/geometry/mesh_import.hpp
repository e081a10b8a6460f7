// The assimp side of mesh loading (COLLADA, glTF; STL, OBJ and PLY have readers of their
// own, mesh_read.hpp), kept apart from load_mesh (mesh.hpp) because it runs in the
// isolated loader by default: import_mesh is what demoplan-mesh-loader calls, and the
// mesh crosses the pipe through encode_mesh / decode_mesh. import_mesh still reads every
// format assimp knows (tests and bench_mesh_load compare the own readers with it).
#pragma once

#include <cstdint>
#include <string>

#include "geometry/mesh.hpp"

namespace dp {

// Reads `path` with assimp and merges its meshes (node transforms, then `scale`,
// COLLADA's up axis as load_mesh documents). The result is not finished: no bounds, not
// checked by finish_mesh, possibly without triangles. Throws PARSE, BAD_MESH.
Mesh import_mesh(const std::string &path, double scale, int32_t up_axis);

// A mesh as bytes (vertices, triangles, dropped primitives), and back. decode_mesh
// checks the lengths (PARSE, naming `what`); the indices are checked by finish_mesh.
std::string encode_mesh(const Mesh &mesh);
Mesh decode_mesh(const std::string &bytes, const std::string &what);

}  // namespace dp
