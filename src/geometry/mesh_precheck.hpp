// Structural checks of a COLLADA or glTF file before assimp sees it: assimp trusts the
// offsets and lengths it reads (a forged GLB chunk length asks for 4 GB, a negative glTF
// byteOffset reads before its buffer), so the cheap format-level checks happen here, with
// messages of our own. (STL, OBJ and PLY have readers of their own: mesh_read.hpp.)
#pragma once

#include <string>

namespace dp {

// Lower-case extension without the dot ("stl"), or "" if none.
std::string lower_extension(const std::string &path);

// Reads a whole file. Throws IO (missing, a directory, unreadable).
std::string read_mesh_file(const std::string &path);

// For the formats assimp reads (ext "dae", "gltf", "glb"): throws PARSE for binary bytes
// in a text format (COLLADA, glTF), broken GLB framing or glTF structure. Does not parse
// geometry.
void precheck_mesh_data(const std::string &data, const std::string &path, const std::string &ext);

// Throws IO when a file the mesh names and assimp would open itself (a glTF's external
// buffer) exists but is not a regular file or exceeds the mesh cap
// (mesh_side_files.cpp). Call after precheck_mesh_data.
void check_mesh_side_files(const std::string &data, const std::string &path,
                           const std::string &ext);

// Throws PARSE for glTF JSON that is malformed or whose buffers, buffer views and
// accessors have negative or non-integer offsets, lengths or counts, dangling indices,
// or views past their buffer (mesh_precheck_gltf.cpp).
void check_gltf_json(const std::string &text, const std::string &path);

}  // namespace dp
