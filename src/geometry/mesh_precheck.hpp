// Structural checks of a mesh file before assimp sees it. assimp accepts some broken
// files silently (a truncated ASCII PLY gains invented faces, garbage after "solid" is an
// empty STL), loops forever on others (a PLY header cut short) and leaks on some error
// paths, so the cheap format-level checks happen here, with messages of our own.
#pragma once

#include <string>

namespace dp {

// Lower-case extension without the dot ("stl"), or "" if none.
std::string lower_extension(const std::string &path);

// Reads a whole file. Throws IO (missing, a directory, unreadable).
std::string read_mesh_file(const std::string &path);

// Throws PARSE for an empty file, binary bytes in a text format (OBJ, COLLADA, glTF), or
// broken STL / PLY / GLB framing (truncated, garbage). Does not parse geometry.
void precheck_mesh_data(const std::string &data, const std::string &path, const std::string &ext);

// Throws IO when a file the mesh names and assimp would open itself (an OBJ's .mtl, a
// glTF's external buffer) exists but is not a regular file or exceeds the mesh cap
// (mesh_side_files.cpp). Call after precheck_mesh_data.
void check_mesh_side_files(const std::string &data, const std::string &path, const std::string &ext);

// Throws PARSE for glTF JSON that is malformed or whose buffers, buffer views and
// accessors have negative or non-integer offsets, lengths or counts, dangling indices,
// or views past their buffer (mesh_precheck_gltf.cpp).
void check_gltf_json(const std::string &text, const std::string &path);

}  // namespace dp
