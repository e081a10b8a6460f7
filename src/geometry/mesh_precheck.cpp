#include "geometry/mesh_precheck.hpp"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "core/error.hpp"
#include "core/input_file.hpp"
#include "core/input_limits.hpp"

namespace dp {
namespace {

namespace fs = std::filesystem;

}  // namespace

std::string read_mesh_file(const std::string &path) {
  return read_input_file(path, "mesh file", input_limit(DP_INPUT_MESH));
}

namespace {

uint32_t le32(const std::string &d, size_t at) {
  const auto *p = reinterpret_cast<const unsigned char *>(d.data() + at);
  return uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24;
}

bool contains_nocase(const std::string &hay, const std::string &needle) {
  auto it = std::search(hay.begin(), hay.end(), needle.begin(), needle.end(),
                        [](char a, char b) { return std::tolower(a) == std::tolower(b); });
  return it != hay.end();
}

// Binary STL is exactly 84 + 50 n bytes; assimp falls back to ASCII when the first word is
// "solid" (binary headers often start with it too, hence the size test first).
void check_stl(const std::string &d, const std::string &path) {
  const size_t size = d.size();
  uint64_t expected = 0;
  if (size >= 84) {
    expected = 84 + 50ull * le32(d, 80);
    if (expected == size) return;
  }
  const size_t first = d.find_first_not_of(" \t\r\n");
  const bool ascii = first != std::string::npos && d.compare(first, 5, "solid") == 0 &&
                     d.find('\0') == std::string::npos;
  if (ascii) {
    const std::string tail = d.substr(size > 4096 ? size - 4096 : 0);
    require(contains_nocase(tail, "endsolid"), DP_ERR_PARSE,
            path + ": ASCII STL without a final 'endsolid': the file is truncated or not STL");
    return;
  }
  require(size >= 84, DP_ERR_PARSE,
          path + ": not an STL file: " + std::to_string(size) +
              " bytes is too short for binary STL (84 minimum) and it does not start with "
              "'solid' as ASCII STL does");
  throw Error(DP_ERR_PARSE, path + ": binary STL of " + std::to_string(size) +
                                " bytes, but its header declares " + std::to_string(le32(d, 80)) +
                                " triangles (" + std::to_string(expected) +
                                " bytes): the file is truncated or not STL");
}

struct PlyProperty {
  bool list = false;
  int size = 0;        // scalar size, or list item size
  int count_size = 0;  // list length size
};
struct PlyElement {
  std::string name;
  uint64_t count = 0;
  std::vector<PlyProperty> props;
};

int ply_type_size(const std::string &t) {
  if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
  if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
  if (t == "int" || t == "uint" || t == "int32" || t == "uint32" || t == "float" || t == "float32")
    return 4;
  if (t == "double" || t == "float64") return 8;
  return 0;
}

uint64_t read_uint(const std::string &d, size_t at, int size, bool big_endian) {
  uint64_t v = 0;
  for (int i = 0; i < size; ++i) {
    const unsigned char b = static_cast<unsigned char>(d[at + (big_endian ? i : size - 1 - i)]);
    v = v << 8 | b;
  }
  return v;
}

std::string truncated(const std::string &path, const PlyElement &e, uint64_t i) {
  return path + ": truncated PLY: the header declares " + std::to_string(e.count) + " '" + e.name +
         "' elements but the data ends at element " + std::to_string(i);
}

void walk_ply_binary(const std::string &d, size_t pos, const std::vector<PlyElement> &elems,
                     bool big_endian, const std::string &path) {
  for (const PlyElement &e : elems) {
    uint64_t fixed = 0;
    bool has_list = false;
    for (const PlyProperty &p : e.props) {
      fixed += p.list ? p.count_size : p.size;
      has_list = has_list || p.list;
    }
    // A cheap bound first, so a forged count cannot make the walk long.
    if (fixed > 0 && e.count > (d.size() - pos) / fixed)
      throw Error(DP_ERR_PARSE, truncated(path, e, (d.size() - pos) / fixed));
    if (!has_list) {
      pos += e.count * fixed;
      continue;
    }
    for (uint64_t i = 0; i < e.count; ++i)
      for (const PlyProperty &p : e.props) {
        const size_t need = p.list ? p.count_size : p.size;
        if (d.size() - pos < need) throw Error(DP_ERR_PARSE, truncated(path, e, i));
        if (!p.list) {
          pos += need;
          continue;
        }
        const uint64_t n = read_uint(d, pos, p.count_size, big_endian);
        pos += need;
        if ((d.size() - pos) / p.size < n) throw Error(DP_ERR_PARSE, truncated(path, e, i));
        pos += n * p.size;
      }
  }
}

void walk_ply_ascii(const std::string &d, size_t pos, const std::vector<PlyElement> &elems,
                    const std::string &path) {
  std::istringstream in(d.substr(pos));
  std::string tok;
  for (const PlyElement &e : elems)
    for (uint64_t i = 0; i < e.count; ++i)
      for (const PlyProperty &p : e.props) {
        if (!(in >> tok)) throw Error(DP_ERR_PARSE, truncated(path, e, i));
        if (!p.list) continue;
        char *end = nullptr;
        const unsigned long long n = std::strtoull(tok.c_str(), &end, 10);
        require(*end == '\0' && tok[0] != '-', DP_ERR_PARSE,
                path + ": PLY element '" + e.name + "' " + std::to_string(i) + ": list length '" +
                    tok + "' is not a count");
        for (unsigned long long k = 0; k < n; ++k)
          if (!(in >> tok)) throw Error(DP_ERR_PARSE, truncated(path, e, i));
      }
}

// Parses the header and walks the body: assimp spins forever on a header cut short and
// invents faces for missing ASCII rows.
void check_ply(const std::string &d, const std::string &path) {
  require(d.compare(0, 3, "ply") == 0 || d.compare(0, 3, "PLY") == 0, DP_ERR_PARSE,
          path + ": not a PLY file (it does not start with 'ply')");
  // end_header starts a line: glued to the end of a property line, assimp spins forever
  // (fuzz_mesh_ply).
  const size_t nl = d.find("\nend_header");
  require(nl != std::string::npos, DP_ERR_PARSE,
          path + ": PLY header without 'end_header' at the start of a line: the file is truncated or not PLY");
  const size_t end = nl + 1;
  const size_t body = d.find('\n', end);
  require(body != std::string::npos || d.size() == end + 10, DP_ERR_PARSE,
          path + ": PLY header not terminated by a newline");
  // The header is text: a NUL or other control byte in it makes assimp spin forever
  // (fuzz_mesh_ply: NULs inside a property line).
  for (size_t i = 0, line = 1; i < end; ++i) {
    const auto c = static_cast<unsigned char>(d[i]);
    if (c == '\n') ++line;
    char hex[8];
    std::snprintf(hex, sizeof hex, "0x%02X", c);
    require(c >= 0x20 || c == '\n' || c == '\r' || c == '\t', DP_ERR_PARSE,
            path + ": PLY header line " + std::to_string(line) + ": control byte " + hex + " in the header");
  }
  std::istringstream header(d.substr(0, end));
  std::string line, format;
  std::vector<PlyElement> elems;
  int line_no = 0;
  while (std::getline(header, line)) {
    ++line_no;
    std::istringstream ls(line);
    std::string key;
    ls >> key;
    const std::string where = path + ": PLY header line " + std::to_string(line_no) + ": ";
    if (key == "format") {
      ls >> format;
    } else if (key == "element") {
      PlyElement e;
      require(static_cast<bool>(ls >> e.name >> e.count), DP_ERR_PARSE,
              where + "expected 'element NAME COUNT'");
      elems.push_back(e);
    } else if (key == "property") {
      require(!elems.empty(), DP_ERR_PARSE, where + "property before any element");
      std::string type;
      ls >> type;
      PlyProperty p;
      if (type == "list") {
        std::string ct, it;
        ls >> ct >> it;
        p.list = true;
        p.count_size = ply_type_size(ct);
        p.size = ply_type_size(it);
        require(p.count_size > 0 && p.size > 0, DP_ERR_PARSE,
                where + "unknown list types '" + ct + "', '" + it + "'");
      } else {
        p.size = ply_type_size(type);
        require(p.size > 0, DP_ERR_PARSE, where + "unknown property type '" + type + "'");
      }
      elems.back().props.push_back(p);
    } else if (!key.empty() && key != "ply" && key != "comment" && key != "obj_info") {
      // assimp spins forever on a header line it does not know (fuzz_mesh_ply: 'pr]operty').
      throw Error(DP_ERR_PARSE, where + "unknown header keyword '" + excerpt(key) + "'");
    }
  }
  // assimp spins or allocates per item of an element that has nothing to read.
  for (const PlyElement &e : elems)
    require(e.count == 0 || !e.props.empty(), DP_ERR_PARSE,
            path + ": PLY element '" + e.name + "' declares " + std::to_string(e.count) +
                " items but no properties");
  const size_t data = body == std::string::npos ? d.size() : body + 1;
  if (format == "ascii")
    walk_ply_ascii(d, data, elems, path);
  else if (format == "binary_little_endian" || format == "binary_big_endian")
    walk_ply_binary(d, data, elems, format == "binary_big_endian", path);
  else
    throw Error(DP_ERR_PARSE, path + ": PLY format '" + format +
                                  "' is not ascii, "
                                  "binary_little_endian or binary_big_endian");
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
    require(length - pos >= 8, DP_ERR_PARSE, path + ": GLB chunk " + std::to_string(chunk) + " header is truncated");
    const uint32_t size = le32(d, pos), type = le32(d, pos + 4);
    pos += 8;
    require(size <= length - pos, DP_ERR_PARSE,
            path + ": GLB chunk " + std::to_string(chunk) + " declares " + std::to_string(size) +
                " bytes but " + std::to_string(length - pos) + " are left");
    require(chunk > 0 || type == json_chunk, DP_ERR_PARSE, path + ": the first GLB chunk is not JSON");
    if (chunk == 0) check_gltf_json(d.substr(pos, size), path);
    pos += size;
  }
  require(pos > 12, DP_ERR_PARSE, path + ": GLB without a JSON chunk");
}

}  // namespace

std::string lower_extension(const std::string &path) {
  std::string ext = fs::path(path).extension().string();
  if (!ext.empty() && ext[0] == '.') ext.erase(0, 1);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

void precheck_mesh_data(const std::string &d, const std::string &path, const std::string &ext) {
  require(!d.empty(), DP_ERR_PARSE, path + ": the file is empty");
  if (ext == "obj" || ext == "dae" || ext == "gltf")
    require(d.find('\0') == std::string::npos, DP_ERR_PARSE,
            path + ": binary data in a ." + ext + " file, which must be text");
  if (ext == "stl") check_stl(d, path);
  if (ext == "ply") check_ply(d, path);
  if (ext == "glb") check_glb(d, path);
  if (ext == "gltf") check_gltf_json(d, path);
}

}  // namespace dp
