#include "geometry/mesh_precheck.hpp"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <filesystem>

#include "core/error.hpp"
#include "core/input_file.hpp"
#include "core/input_limits.hpp"

namespace dp {

std::string read_mesh_file(const std::string &path) {
  return read_input_file(path, "mesh file", input_limit(DP_INPUT_MESH));
}

namespace {

uint32_t le32(const std::string &d, size_t at) {
  const auto *p = reinterpret_cast<const unsigned char *>(d.data() + at);
  return uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24;
}

// The header, then every chunk's length against what is left (assimp allocates what
// the length says), and the JSON chunk, which must come first, as a glTF document.
void check_glb(const std::string &d, const std::string &path) {
  require(d.size() >= 12 && d.compare(0, 4, "glTF") == 0, DP_ERR_PARSE,
          path + ": not a GLB file (it does not start with the 'glTF' magic)");
  const uint32_t length = le32(d, 8);
  require(length <= d.size(), DP_ERR_PARSE,
          path + ": truncated GLB: its header says " + std::to_string(length) +
              " bytes, the file has " + std::to_string(d.size()));
  constexpr uint32_t json_chunk = 0x4E4F534A;
  size_t pos = 12;
  for (int chunk = 0; pos < length; ++chunk) {
    require(length - pos >= 8, DP_ERR_PARSE,
            path + ": GLB chunk " + std::to_string(chunk) + " header is truncated");
    const uint32_t size = le32(d, pos), type = le32(d, pos + 4);
    pos += 8;
    require(size <= length - pos, DP_ERR_PARSE,
            path + ": GLB chunk " + std::to_string(chunk) + " declares " + std::to_string(size) +
                " bytes but " + std::to_string(length - pos) + " are left");
    require(chunk > 0 || type == json_chunk, DP_ERR_PARSE,
            path + ": the first GLB chunk is not JSON");
    if (chunk == 0) check_gltf_json(d.substr(pos, size), path);
    pos += size;
  }
  require(pos > 12, DP_ERR_PARSE, path + ": GLB without a JSON chunk");
}

}  // namespace

std::string lower_extension(const std::string &path) {
  std::string ext = std::filesystem::path(path).extension().string();
  if (!ext.empty() && ext[0] == '.') ext.erase(0, 1);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

void precheck_mesh_data(const std::string &d, const std::string &path, const std::string &ext) {
  if (ext == "dae" || ext == "gltf")
    require(d.find('\0') == std::string::npos, DP_ERR_PARSE,
            path + ": binary data in a ." + ext + " file, which must be text");
  if (ext == "glb") check_glb(d, path);
  if (ext == "gltf") check_gltf_json(d, path);
}

}  // namespace dp
