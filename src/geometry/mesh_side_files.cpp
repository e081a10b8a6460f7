// The files a mesh file names that assimp opens by itself: a glTF's external buffers
// (buffers[].uri; GLB's JSON chunk too). They get the rules of every input file
// (core/input_file.hpp: regular file, the mesh size cap) before assimp runs, so a mesh
// cannot send it into a FIFO, a device or a huge file. A buffer that does not exist is
// left to assimp, which fails with its own message. (OBJ's material libraries are never
// opened: OBJ has a reader of its own, mesh_read_obj.cpp.)
#include <sys/stat.h>

#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "core/input_file.hpp"
#include "core/input_limits.hpp"
#include "geometry/mesh_precheck.hpp"

namespace dp {
namespace {

namespace fs = std::filesystem;

void check_side_file(const fs::path &file, const std::string &mesh, const char *role) {
  struct stat st {};
  if (::stat(file.c_str(), &st) != 0 && errno == ENOENT) return;  // assimp's business
  require_input_file(file.string(), std::string(role) + " named by mesh file '" + mesh + "'",
                     input_limit(DP_INPUT_MESH));
}

std::string percent_decoded(const std::string &s) {
  std::string out;
  for (size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '%' && i + 2 < s.size() && std::isxdigit(static_cast<unsigned char>(s[i + 1])) &&
        std::isxdigit(static_cast<unsigned char>(s[i + 2]))) {
      out += static_cast<char>(std::stoi(s.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      out += s[i];
    }
  }
  return out;
}

// precheck_mesh_data has validated the JSON (and the GLB framing) already.
void check_gltf_buffers(const std::string &json_text, const std::string &path) {
  const nlohmann::json doc = nlohmann::json::parse(json_text, nullptr, false);
  if (!doc.is_object() || !doc.contains("buffers") || !doc["buffers"].is_array()) return;
  const fs::path dir = fs::path(path).parent_path();
  for (const nlohmann::json &b : doc["buffers"]) {
    if (!b.is_object() || !b.contains("uri") || !b["uri"].is_string()) continue;
    const std::string uri = b["uri"].get<std::string>();
    if (uri.compare(0, 5, "data:") == 0) continue;  // embedded
    check_side_file(dir / uri, path, "glTF buffer");
    if (uri.find('%') != std::string::npos)
      check_side_file(dir / percent_decoded(uri), path, "glTF buffer");
  }
}

uint32_t le32(const std::string &d, size_t pos) {
  uint32_t v = 0;
  std::memcpy(&v, d.data() + pos, 4);
  return v;
}

}  // namespace

void check_mesh_side_files(const std::string &data, const std::string &path,
                           const std::string &ext) {
  if (ext == "gltf") check_gltf_buffers(data, path);
  if (ext == "glb" && data.size() >= 20) check_gltf_buffers(data.substr(20, le32(data, 12)), path);
}

}  // namespace dp
