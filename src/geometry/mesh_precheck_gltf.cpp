// glTF 2 structure checked before assimp sees it: assimp trusts the offsets, lengths and
// indices of the JSON, so a negative byteOffset reads before its buffer (a heap
// over-read that returns garbage triangles) and a forged GLB chunk length asks for 4 GB.
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "geometry/mesh_precheck.hpp"

namespace dp {
namespace {

using nlohmann::json;

const json &array_of(const json &doc, const char *key) {
  static const json empty = json::array();
  const auto it = doc.find(key);
  return it != doc.end() && it->is_array() ? *it : empty;
}

// The named fields of every item of doc[key] that are present must be integers in
// 0..limit (a JSON number that is not a non-negative integer counts as malformed).
void require_counts(const json &doc, const char *key, std::initializer_list<const char *> fields,
                    const std::string &path) {
  const json &items = array_of(doc, key);
  for (size_t i = 0; i < items.size(); ++i) {
    if (!items[i].is_object()) continue;
    for (const char *f : fields) {
      const auto it = items[i].find(f);
      if (it == items[i].end()) continue;
      require(it->is_number_unsigned() || (it->is_number_integer() && it->get<int64_t>() >= 0),
              DP_ERR_PARSE,
              path + ": glTF " + key + "[" + std::to_string(i) + "]." + f + " is " +
                  excerpt(it->dump()) + ", not a non-negative integer");
    }
  }
}

// Item i of doc[key] names an index into doc[target] in `field`: it must exist.
void require_refs(const json &doc, const char *key, const char *field, const char *target,
                  const std::string &path) {
  const json &items = array_of(doc, key);
  const size_t n = array_of(doc, target).size();
  for (size_t i = 0; i < items.size(); ++i) {
    if (!items[i].is_object()) continue;
    const auto it = items[i].find(field);
    if (it == items[i].end()) continue;
    require(it->is_number_unsigned() && it->get<uint64_t>() < n, DP_ERR_PARSE,
            path + ": glTF " + key + "[" + std::to_string(i) + "]." + field + " = " +
                excerpt(it->dump()) + " is not an index into the " + std::to_string(n) + " " +
                target);
  }
}

// A buffer view must lie inside its buffer.
void require_views_inside(const json &doc, const std::string &path) {
  const json &views = array_of(doc, "bufferViews");
  const json &buffers = array_of(doc, "buffers");
  for (size_t i = 0; i < views.size(); ++i) {
    const json &v = views[i];
    if (!v.is_object() || !v.contains("buffer") || !v.contains("byteLength")) continue;
    const json &b = buffers[v["buffer"].get<size_t>()];
    if (!b.is_object() || !b.contains("byteLength") || !b["byteLength"].is_number_unsigned())
      continue;
    const uint64_t offset = v.value("byteOffset", uint64_t{0});
    const uint64_t length = v["byteLength"].get<uint64_t>();
    const uint64_t size = b["byteLength"].get<uint64_t>();
    require(offset <= size && length <= size - offset, DP_ERR_PARSE,
            path + ": glTF bufferViews[" + std::to_string(i) + "] (offset " +
                std::to_string(offset) + ", " + std::to_string(length) +
                " bytes) ends past its buffer of " + std::to_string(size) + " bytes");
  }
}

}  // namespace

void check_gltf_json(const std::string &text, const std::string &path) {
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::exception &e) {
    throw Error(DP_ERR_PARSE, path + ": the glTF JSON is malformed: " + excerpt(e.what(), 240));
  }
  require(doc.is_object(), DP_ERR_PARSE, path + ": the glTF JSON is not an object");
  require_counts(doc, "buffers", {"byteLength"}, path);
  require_counts(doc, "bufferViews", {"buffer", "byteOffset", "byteLength", "byteStride"}, path);
  require_counts(doc, "accessors", {"bufferView", "byteOffset", "count", "componentType"}, path);
  require_refs(doc, "bufferViews", "buffer", "buffers", path);
  require_refs(doc, "accessors", "bufferView", "bufferViews", path);
  require_views_inside(doc, path);
}

}  // namespace dp
