// Wavefront OBJ. Geometry comes from `v` (x y z, then an optional w or colour, ignored),
// `f` (corners v, v/vt, v//vn or v/vt/vn; negative indices count back from the last
// vertex so far), and `l` / `p` (lines and points, counted as dropped primitives, as
// assimp's path counts them). The format's other statements are accepted and ignored;
// anything else is DP_ERR_PARSE naming the line. Material libraries are not opened.
// Positive indices may point past the vertices read so far (assimp allows it), so they
// are checked against the whole file at its end.
#include <cstring>

#include "core/error.hpp"
#include "core/stop.hpp"
#include "geometry/mesh_read.hpp"

namespace dp {
namespace {

bool ignored_statement(std::string_view k) {
  // Texture and normal data, grouping, smoothing, materials and the free-form
  // geometry statements of the OBJ specification: nothing demoplan keeps.
  static const char *const words[] = {
      "vt",     "vn",         "vp",        "o",        "g",        "s",    "mg",
      "usemtl", "mtllib",     "cstype",    "deg",      "bmat",     "step", "curv",
      "curv2",  "surf",       "parm",      "trim",     "hole",     "scrv", "sp",
      "end",    "con",        "bevel",     "c_interp", "d_interp", "lod",  "usemap",
      "maplib", "shadow_obj", "trace_obj", "ctech",    "stech",    "call", "csh"};
  for (const char *w : words)
    if (k == w) return true;
  return false;
}

// One kind of index (v, vt or vn): how many items so far, and the largest positive
// index seen with its line, for the check at the end.
struct IndexRange {
  const char *kind;
  uint64_t count = 0;
  uint64_t max_index = 0;
  size_t max_line = 0;
};

class ObjReader {
 public:
  ObjReader(const std::string &d, const std::string &path, double scale, CallLimits *limits)
      : in_(d, 0), path_(path), scale_(scale), limits_(limits) {}

  Mesh read() {
    std::string_view key;
    for (size_t n = 0; in_.token(key); ++n) {
      stop_every(limits_, n, "reading the OBJ file");
      if (key[0] == '#') {
        in_.skip_line();
      } else if (key == "v") {
        vertex();
      } else if (key == "f") {
        face();
      } else if (key == "l" || key == "p") {
        const size_t corners = primitive();
        faces_.dropped += key == "l" ? corners - 1 : corners;  // a polyline is its segments
      } else if (ignored_statement(key)) {
        if (key == "vt") ++vt_.count;
        if (key == "vn") ++vn_.count;
        in_.skip_line();
      } else {
        fail("unknown statement " + quoted(key) +
             " (not OBJ, or an OBJ feature demoplan does not read)");
      }
    }
    for (const IndexRange *r : {&v_, &vt_, &vn_})
      if (r->max_index > r->count)
        throw Error(DP_ERR_BAD_MESH, path_ + ": OBJ line " + std::to_string(r->max_line) + ": " +
                                         r->kind + " index " + std::to_string(r->max_index) +
                                         " is out of range (the file has " +
                                         std::to_string(r->count) + ")");
    return build_indexed_mesh(faces_, scale_, limits_);
  }

 private:
  [[noreturn]] void fail(const std::string &what) const {
    throw Error(DP_ERR_PARSE, path_ + ": OBJ line " + std::to_string(in_.line()) + ": " + what);
  }

  // The next value of the statement, or false at its end (a comment ends it too).
  bool value(std::string_view &t) { return in_.token_on_line(t) && t[0] != '#'; }

  void vertex() {
    Eigen::Vector3d p;
    std::string_view t;
    int n = 0;
    for (; value(t); ++n) {
      double x;
      if (!parse_real(t, x)) fail("vertex coordinate " + quoted(t) + " is not a number");
      if (n < 3) p[n] = x;
    }
    if (n != 3 && n != 4 && n != 6 && n != 7)
      fail("a vertex has " + std::to_string(n) + " numbers (x y z, then an optional w or colour)");
    if (!p.allFinite())
      throw Error(DP_ERR_BAD_MESH, path_ + ": OBJ line " + std::to_string(in_.line()) +
                                       ": vertex " + std::to_string(v_.count + 1) + " is " +
                                       non_finite_word(p));
    require(faces_.positions.size() < UINT32_MAX, DP_ERR_BAD_MESH,
            path_ + ": more than 2^32-1 vertices");
    faces_.positions.push_back(p);
    ++v_.count;
    in_.skip_line();
  }

  // One index of a corner as a 0-based absolute index (positive ones checked at the end).
  uint64_t resolve(std::string_view text, IndexRange &range) {
    int64_t i;
    if (!parse_integer(text, i))
      fail(std::string(range.kind) + " index " + quoted(text) + " is not an integer");
    if (i == 0) fail(std::string(range.kind) + " index 0 (OBJ indices start at 1)");
    if (i > 0) {
      if (uint64_t(i) > range.max_index) {
        range.max_index = uint64_t(i);
        range.max_line = in_.line();
      }
      return uint64_t(i) - 1;
    }
    if (uint64_t(-(i + 1)) >= range.count)
      throw Error(DP_ERR_BAD_MESH, path_ + ": OBJ line " + std::to_string(in_.line()) + ": " +
                                       range.kind + " index " + std::to_string(i) +
                                       " is out of range (" + std::to_string(range.count) +
                                       " so far)");
    return range.count - uint64_t(-(i + 1)) - 1;
  }

  // A corner "v", "v/vt", "v//vn" or "v/vt/vn"; returns the vertex's 0-based index.
  uint64_t corner(std::string_view t) {
    std::string_view part[3];
    int parts = 0;
    for (size_t start = 0;; ++parts) {
      const size_t slash = t.find('/', start);
      if (parts == 3) fail("corner " + quoted(t) + " has more than three parts");
      part[parts] = t.substr(start, slash == std::string_view::npos ? slash : slash - start);
      if (slash == std::string_view::npos) {
        ++parts;
        break;
      }
      start = slash + 1;
    }
    const bool ok =
        !part[0].empty() && (parts < 3 || !part[2].empty()) && (parts != 2 || !part[1].empty());
    if (!ok) fail("corner " + quoted(t) + " is not v, v/vt, v//vn or v/vt/vn");
    const uint64_t v = resolve(part[0], v_);
    if (parts >= 2 && !part[1].empty()) resolve(part[1], vt_);
    if (parts == 3) resolve(part[2], vn_);
    return v;
  }

  void face() {
    std::string_view t;
    uint32_t n = 0;
    while (value(t)) {
      const uint64_t v = corner(t);
      faces_.corners.push_back(static_cast<uint32_t>(std::min<uint64_t>(v, UINT32_MAX)));
      ++n;
    }
    if (n == 0) fail("a face without corners");
    faces_.sizes.push_back(n);
    in_.skip_line();
  }

  // The corners of a line or point statement: checked, not kept.
  size_t primitive() {
    std::string_view t;
    size_t n = 0;
    for (; value(t); ++n) corner(t);
    if (n == 0) fail("a line or point statement without vertices");
    in_.skip_line();
    return n;
  }

  TextScanner in_;
  const std::string &path_;
  double scale_;
  CallLimits *limits_;
  IndexedFaces faces_;
  IndexRange v_{"vertex"}, vt_{"texture coordinate"}, vn_{"normal"};
};

}  // namespace

Mesh read_obj(const std::string &d, const std::string &path, double scale, CallLimits *limits) {
  require(d.find('\0') == std::string::npos, DP_ERR_PARSE,
          path + ": binary data in a .obj file, which must be text");
  return ObjReader(d, path, scale, limits).read();
}

}  // namespace dp
