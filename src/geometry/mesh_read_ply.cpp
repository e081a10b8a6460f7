// PLY: ascii, binary_little_endian and binary_big_endian. The header is read by its
// grammar (assimp spun for ever on several malformed headers: tests/fuzz/regressions).
// From the body, the `vertex` element's x, y, z (any numeric type) and the `face`
// element's `vertex_indices` (or `vertex_index`) list (any integer types) are kept;
// every other property and element is skipped by its declared type. Each element's
// count is checked against the bytes left before anything is allocated for it.
#include <cstdio>
#include <cstring>

#include "core/error.hpp"
#include "core/stop.hpp"
#include "geometry/mesh_read.hpp"

namespace dp {
namespace {

enum class PlyType { int8, uint8, int16, uint16, int32, uint32, float32, float64 };

struct TypeInfo {
  int size;
  bool integer;
  int64_t min, max;  // of the integer types
};

TypeInfo info(PlyType t) {
  switch (t) {
    case PlyType::int8:
      return {1, true, INT8_MIN, INT8_MAX};
    case PlyType::uint8:
      return {1, true, 0, UINT8_MAX};
    case PlyType::int16:
      return {2, true, INT16_MIN, INT16_MAX};
    case PlyType::uint16:
      return {2, true, 0, UINT16_MAX};
    case PlyType::int32:
      return {4, true, INT32_MIN, INT32_MAX};
    case PlyType::uint32:
      return {4, true, 0, UINT32_MAX};
    case PlyType::float32:
      return {4, false, 0, 0};
    case PlyType::float64:
      return {8, false, 0, 0};
  }
  return {0, false, 0, 0};
}

bool parse_type(std::string_view name, PlyType &t) {
  static const std::pair<const char *, PlyType> names[] = {
      {"char", PlyType::int8},      {"int8", PlyType::int8},       {"uchar", PlyType::uint8},
      {"uint8", PlyType::uint8},    {"short", PlyType::int16},     {"int16", PlyType::int16},
      {"ushort", PlyType::uint16},  {"uint16", PlyType::uint16},   {"int", PlyType::int32},
      {"int32", PlyType::int32},    {"uint", PlyType::uint32},     {"uint32", PlyType::uint32},
      {"float", PlyType::float32},  {"float32", PlyType::float32}, {"double", PlyType::float64},
      {"float64", PlyType::float64}};
  for (const auto &[n, type] : names)
    if (name == n) {
      t = type;
      return true;
    }
  return false;
}

// What a property is to demoplan.
enum class Role { skip, x, y, z, face_indices };

struct PlyProperty {
  PlyType type = PlyType::uint8;  // a list's items
  bool list = false;
  PlyType count_type = PlyType::uint8;
  Role role = Role::skip;
};

struct PlyElement {
  std::string name;
  uint64_t count = 0;
  std::vector<PlyProperty> props;
  size_t line = 0;
};

enum class PlyFormat { ascii, little_endian, big_endian };

struct PlyHeader {
  PlyFormat format = PlyFormat::ascii;
  std::vector<PlyElement> elements;
  size_t body = 0;       // offset of the first byte after the header
  size_t body_line = 0;  // for ascii messages
  uint64_t vertices = 0;
};

// ---- header ---------------------------------------------------------------------

class HeaderParser {
 public:
  HeaderParser(const std::string &d, const std::string &path) : d_(d), path_(path) {}

  PlyHeader parse() {
    require(d_.compare(0, 4, "ply\n") == 0 || d_.compare(0, 5, "ply\r\n") == 0 ||
                d_.compare(0, 4, "PLY\n") == 0 || d_.compare(0, 5, "PLY\r\n") == 0,
            DP_ERR_PARSE, path_ + ": not a PLY file (its first line is not 'ply')");
    // end_header starts a line: glued to the end of a property line, assimp spun for
    // ever (fuzz_mesh_ply), and a line cut short is no header.
    const size_t at = d_.find("\nend_header");
    require(at != std::string::npos, DP_ERR_PARSE,
            path_ +
                ": PLY header without 'end_header' at the start of a line: the file is truncated "
                "or not PLY");
    const size_t nl = d_.find('\n', at + 1);
    h_.body = nl == std::string::npos ? d_.size() : nl + 1;
    require_text(h_.body);
    const std::string header = d_.substr(0, h_.body);
    TextScanner lines(header, 0);
    std::string_view key;
    bool ended = false;
    while (!ended && lines.token(key)) {
      line_ = lines.line();
      std::vector<std::string_view> words;
      for (std::string_view w; lines.token_on_line(w);) words.push_back(w);
      lines.skip_line();
      if (key == "end_header") {
        if (!words.empty()) fail("'end_header' must be alone on its line");
        if (!lines.at_end()) fail("'end_header' must start its line");
        ended = true;
      } else if (key == "ply") {
        if (line_ != 1) fail("a second 'ply' line");
      } else if (key == "format") {
        format(words);
      } else if (key == "element") {
        element(words);
      } else if (key == "property") {
        property(words);
      } else if (key.substr(0, 10) == "end_header") {
        fail("'end_header' must be alone on its line");
      } else if (key != "comment" && key != "obj_info") {
        fail("unknown header keyword " + quoted(key));
      }
    }
    // The header text ends with the line that starts with end_header: a line like
    // "end_header0 0 0" is an unknown keyword above, not the end.
    if (!ended) fail("'end_header' must be alone on its line");
    require(have_format_, DP_ERR_PARSE, path_ + ": PLY header without a 'format' line");
    h_.body_line = line_ + 1;
    check_elements();
    return std::move(h_);
  }

 private:
  [[noreturn]] void fail(const std::string &what) const {
    throw Error(DP_ERR_PARSE, path_ + ": PLY header line " + std::to_string(line_) + ": " + what);
  }

  // The header is text: a NUL or other control byte in it made assimp spin for ever
  // (fuzz_mesh_ply: NULs inside a property line).
  void require_text(size_t end) {
    for (size_t i = 0, line = 1; i < end; ++i) {
      const auto c = static_cast<unsigned char>(d_[i]);
      if (c == '\n') ++line;
      if (c >= 0x20 || c == '\n' || c == '\r' || c == '\t') continue;
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02X", c);
      throw Error(DP_ERR_PARSE, path_ + ": PLY header line " + std::to_string(line) +
                                    ": control byte " + hex + " in the header");
    }
  }

  void format(const std::vector<std::string_view> &w) {
    if (have_format_) fail("a second 'format' line");
    if (!h_.elements.empty()) fail("'format' after the first element");
    if (w.size() != 2) fail("expected 'format ascii|binary_little_endian|binary_big_endian 1.0'");
    if (w[0] == "ascii")
      h_.format = PlyFormat::ascii;
    else if (w[0] == "binary_little_endian")
      h_.format = PlyFormat::little_endian;
    else if (w[0] == "binary_big_endian")
      h_.format = PlyFormat::big_endian;
    else
      fail("PLY format " + quoted(w[0]) +
           " is not ascii, binary_little_endian or binary_big_endian");
    if (w[1] != "1.0") fail("PLY version " + quoted(w[1]) + " (only 1.0 exists)");
    have_format_ = true;
  }

  void element(const std::vector<std::string_view> &w) {
    if (!have_format_) fail("'element' before the 'format' line");
    PlyElement e;
    int64_t count;
    if (w.size() != 2 || !parse_integer(w[1], count) || count < 0)
      fail("expected 'element NAME COUNT'");
    e.name = std::string(w[0]);
    e.count = uint64_t(count);
    e.line = line_;
    for (const PlyElement &other : h_.elements)
      if (other.name == e.name && (e.name == "vertex" || e.name == "face"))
        fail("a second '" + e.name + "' element");
    h_.elements.push_back(std::move(e));
  }

  void property(const std::vector<std::string_view> &w) {
    if (h_.elements.empty()) fail("property before any element");
    PlyElement &e = h_.elements.back();
    PlyProperty p;
    std::string_view name;
    if (!w.empty() && w[0] == "list") {
      if (w.size() != 4) fail("expected 'property list COUNT_TYPE ITEM_TYPE NAME'");
      if (!parse_type(w[1], p.count_type) || !parse_type(w[2], p.type))
        fail("unknown list types " + quoted(w[1]) + ", " + quoted(w[2]));
      if (!info(p.count_type).integer)
        fail("a list's length type must be an integer type, not " + quoted(w[1]));
      p.list = true;
      name = w[3];
    } else {
      if (w.size() != 2) fail("expected 'property TYPE NAME'");
      if (!parse_type(w[0], p.type)) fail("unknown property type " + quoted(w[0]));
      name = w[1];
    }
    if (e.name == "vertex" && !p.list) {
      if (name == "x") p.role = Role::x;
      if (name == "y") p.role = Role::y;
      if (name == "z") p.role = Role::z;
    }
    if (e.name == "face" && p.list && (name == "vertex_indices" || name == "vertex_index")) {
      if (!info(p.type).integer)
        fail("'" + std::string(name) + "' must have an integer item type, not " + quoted(w[2]));
      p.role = Role::face_indices;
    }
    for (const PlyProperty &q : e.props)
      if (p.role != Role::skip && q.role == p.role)
        fail("a second '" + std::string(name) + "' property");
    e.props.push_back(p);
  }

  void check_elements() {
    for (const PlyElement &e : h_.elements) {
      line_ = e.line;
      // assimp spun or allocated per item of an element that has nothing to read.
      require(e.count == 0 || !e.props.empty(), DP_ERR_PARSE,
              path_ + ": PLY element '" + e.name + "' declares " + std::to_string(e.count) +
                  " items but no properties");
      auto has = [&](Role r) {
        for (const PlyProperty &p : e.props)
          if (p.role == r) return true;
        return false;
      };
      if (e.name == "vertex") {
        if (!has(Role::x) || !has(Role::y) || !has(Role::z))
          fail("the 'vertex' element has no x, y and z properties");
        if (e.count >= UINT32_MAX) fail("more vertices than demoplan indexes (2^32-1)");
        h_.vertices = e.count;
      }
      if (e.name == "face" && e.count > 0 && !has(Role::face_indices))
        fail("the 'face' element has no 'vertex_indices' list");
    }
  }

  const std::string &d_;
  const std::string &path_;
  PlyHeader h_;
  bool have_format_ = false;
  size_t line_ = 1;
};

// ---- body -----------------------------------------------------------------------

// Item `index` of `element`, for messages.
struct Place {
  const PlyElement *element = nullptr;
  uint64_t index = 0;
  std::string text() const { return "PLY " + element->name + " " + std::to_string(index); }
};

class BinaryBody {
 public:
  BinaryBody(const std::string &d, size_t pos, bool big_endian, const std::string &path)
      : d_(d), pos_(pos), big_(big_endian), path_(path) {}

  // Before an element: its count against the bytes left, at its smallest item size.
  void begin(const PlyElement &e) {
    uint64_t least = 0;
    for (const PlyProperty &p : e.props) least += info(p.list ? p.count_type : p.type).size;
    if (least == 0) return;  // no properties, so no items (HeaderParser)
    const uint64_t fit = (d_.size() - pos_) / least;
    if (e.count > fit) truncated(e, fit);
  }
  double real(PlyType t, const Place &at) {
    const TypeInfo ti = info(t);
    const uint64_t u = take(ti.size, at);
    switch (t) {
      case PlyType::float32: {
        const auto bits = static_cast<uint32_t>(u);
        float f;
        std::memcpy(&f, &bits, sizeof f);
        return f;
      }
      case PlyType::float64: {
        double v;
        std::memcpy(&v, &u, sizeof v);
        return v;
      }
      default:
        return static_cast<double>(to_integer(t, u));
    }
  }
  int64_t integer(PlyType t, const Place &at) { return to_integer(t, take(info(t).size, at)); }
  // n items of type t must be left.
  void need(PlyType t, uint64_t n, const Place &at) const {
    if (n > (d_.size() - pos_) / info(t).size) truncated(*at.element, at.index);
  }
  void skip(PlyType t, uint64_t n, const Place &at) {
    need(t, n, at);
    pos_ += n * info(t).size;
  }
  void end() const {
    require(pos_ == d_.size(), DP_ERR_PARSE,
            path_ + ": PLY: " + std::to_string(d_.size() - pos_) + " bytes after the last element");
  }

 private:
  [[noreturn]] void truncated(const PlyElement &e, uint64_t i) const {
    throw Error(DP_ERR_PARSE, path_ + ": truncated PLY: the header declares " +
                                  std::to_string(e.count) + " '" + e.name +
                                  "' elements but the data ends at element " + std::to_string(i));
  }
  uint64_t take(int size, const Place &at) {
    if (d_.size() - pos_ < size_t(size)) truncated(*at.element, at.index);
    uint64_t v = 0;
    for (int i = 0; i < size; ++i) {
      const auto b = static_cast<unsigned char>(d_[pos_ + (big_ ? i : size - 1 - i)]);
      v = v << 8 | b;
    }
    pos_ += size;
    return v;
  }
  static int64_t to_integer(PlyType t, uint64_t u) {
    switch (t) {
      case PlyType::int8:
        return static_cast<int8_t>(u);
      case PlyType::int16:
        return static_cast<int16_t>(u);
      case PlyType::int32:
        return static_cast<int32_t>(u);
      default:
        return static_cast<int64_t>(u);
    }
  }

  const std::string &d_;
  size_t pos_;
  bool big_;
  const std::string &path_;
};

class AsciiBody {
 public:
  AsciiBody(const std::string &d, size_t pos, size_t line, const std::string &path)
      : in_(d, pos, line), path_(path) {}

  // Each value takes a byte and a separator, so no more items than that fit.
  void begin(const PlyElement &e) {
    if (e.props.empty()) return;  // no items (HeaderParser)
    const uint64_t fit = (in_.left() + 1) / (2 * e.props.size());
    if (e.count > fit)
      throw Error(DP_ERR_PARSE, path_ + ": truncated PLY: the header declares " +
                                    std::to_string(e.count) + " '" + e.name +
                                    "' elements, more than the " + std::to_string(in_.left()) +
                                    " bytes left can hold");
  }
  double real(PlyType t, const Place &at) {
    const std::string_view v = next(at);
    if (info(t).integer) return static_cast<double>(integer_of(v, t, at));
    double x;
    if (!parse_real(v, x)) fail(at, quoted(v) + " is not a number");
    return x;
  }
  // t is an integer type (HeaderParser checks list lengths and indices).
  int64_t integer(PlyType t, const Place &at) { return integer_of(next(at), t, at); }
  void need(PlyType, uint64_t, const Place &) const {}  // each value is read as a token
  void skip(PlyType t, uint64_t n, const Place &at) {
    for (uint64_t k = 0; k < n; ++k) real(t, at);
  }
  void end() {
    std::string_view extra;
    if (in_.token(extra)) fail_line("data after the last element: " + quoted(extra));
  }

 private:
  [[noreturn]] void fail(const Place &at, const std::string &what) const {
    fail_line(at.text() + ": " + what);
  }
  [[noreturn]] void fail_line(const std::string &what) const {
    throw Error(DP_ERR_PARSE, path_ + ": PLY line " + std::to_string(in_.line()) + ": " + what);
  }
  std::string_view next(const Place &at) {
    std::string_view v;
    if (!in_.token(v))
      throw Error(DP_ERR_PARSE, path_ + ": truncated PLY: the header declares " +
                                    std::to_string(at.element->count) + " '" + at.element->name +
                                    "' elements but the data ends at element " +
                                    std::to_string(at.index));
    return v;
  }
  int64_t integer_of(std::string_view v, PlyType t, const Place &at) {
    int64_t i;
    if (!parse_integer(v, i)) fail(at, quoted(v) + " is not an integer");
    const TypeInfo ti = info(t);
    if (i < ti.min || i > ti.max) fail(at, quoted(v) + " is out of the range of its type");
    return i;
  }

  TextScanner in_;
  const std::string &path_;
};

template <typename Body>
IndexedFaces read_body(const PlyHeader &h, Body &body, const std::string &path,
                       CallLimits *limits) {
  IndexedFaces out;
  for (const PlyElement &e : h.elements) {
    body.begin(e);
    const bool vertices = e.name == "vertex";
    if (vertices) out.positions.reserve(e.count);
    Place at{&e, 0};
    for (; at.index < e.count; ++at.index) {
      stop_every(limits, at.index, "reading the PLY file");
      Eigen::Vector3d p = Eigen::Vector3d::Zero();
      for (const PlyProperty &prop : e.props) {
        if (!prop.list) {
          if (prop.role == Role::skip)
            body.skip(prop.type, 1, at);
          else
            p[int(prop.role) - int(Role::x)] = body.real(prop.type, at);
          continue;
        }
        const int64_t n = body.integer(prop.count_type, at);
        if (n < 0)
          throw Error(DP_ERR_PARSE, path + ": " + at.text() + ": list length " + std::to_string(n));
        if (prop.role != Role::face_indices) {
          body.skip(prop.type, uint64_t(n), at);
          continue;
        }
        if (n == 0) throw Error(DP_ERR_PARSE, path + ": " + at.text() + " has no vertex indices");
        body.need(prop.type, uint64_t(n), at);
        if (n >= int64_t(UINT32_MAX))
          throw Error(DP_ERR_PARSE,
                      path + ": " + at.text() + " has " + std::to_string(n) + " corners");
        for (int64_t k = 0; k < n; ++k) {
          const int64_t v = body.integer(prop.type, at);
          if (v < 0 || uint64_t(v) >= h.vertices)
            throw Error(DP_ERR_BAD_MESH, path + ": " + at.text() + " uses vertex " +
                                             std::to_string(v) + ", but the file has only " +
                                             std::to_string(h.vertices) + " vertices");
          out.corners.push_back(static_cast<uint32_t>(v));
        }
        out.sizes.push_back(static_cast<uint32_t>(n));
      }
      if (!vertices) continue;
      if (!p.allFinite())
        throw Error(DP_ERR_BAD_MESH, path + ": " + at.text() + " is " + non_finite_word(p));
      out.positions.push_back(p);
    }
  }
  body.end();
  return out;
}

}  // namespace

Mesh read_ply(const std::string &d, const std::string &path, double scale, CallLimits *limits) {
  const PlyHeader h = HeaderParser(d, path).parse();
  IndexedFaces faces;
  if (h.format == PlyFormat::ascii) {
    AsciiBody body(d, h.body, h.body_line, path);
    faces = read_body(h, body, path, limits);
  } else {
    BinaryBody body(d, h.body, h.format == PlyFormat::big_endian, path);
    faces = read_body(h, body, path, limits);
  }
  return build_indexed_mesh(faces, scale, limits);
}

}  // namespace dp
