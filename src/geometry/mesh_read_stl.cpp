// STL, binary and ASCII. Binary STL is exactly 84 + 50 n bytes (n at byte 80), and that
// size decides first: many binary files start their header with "solid" as ASCII ones do.
// Otherwise a text that starts with "solid" is ASCII STL, read by its grammar (several
// solids may follow one another), and anything else is not STL.
#include <cstring>

#include "core/error.hpp"
#include "core/stop.hpp"
#include "geometry/mesh_read.hpp"

namespace dp {
namespace {

uint32_t le32(const std::string &d, size_t at) {
  const auto *p = reinterpret_cast<const unsigned char *>(d.data() + at);
  return uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24;
}

float le_float(const std::string &d, size_t at) {
  const uint32_t bits = le32(d, at);
  float f;
  std::memcpy(&f, &bits, sizeof f);
  return f;
}

bool is_binary(const std::string &d) {
  return d.size() >= 84 && d.size() == 84 + 50ull * le32(d, 80);
}

bool looks_ascii(const std::string &d) {
  const size_t first = d.find_first_not_of(" \t\r\n");
  return first != std::string::npos && d.compare(first, 5, "solid") == 0 &&
         (first + 5 == d.size() || std::strchr(" \t\r\n", d[first + 5])) &&
         d.find('\0') == std::string::npos;
}

Mesh read_binary(const std::string &d, const std::string &path, double scale, CallLimits *limits) {
  const uint32_t n = le32(d, 80);
  MeshBuilder builder(scale);
  for (uint32_t t = 0; t < n; ++t) {
    stop_every(limits, t, "reading the STL file");
    const size_t at = 84 + 50ull * t + 12;  // past the normal, which demoplan does not use
    uint32_t corner[3];
    for (int k = 0; k < 3; ++k) {
      const size_t v = at + 12 * k;
      const Eigen::Vector3d p(le_float(d, v), le_float(d, v + 4), le_float(d, v + 8));
      if (!p.allFinite())
        throw Error(DP_ERR_BAD_MESH, path + ": binary STL triangle " + std::to_string(t) +
                                         " vertex " + std::to_string(k) + " is " +
                                         non_finite_word(p));
      corner[k] = builder.vertex(p);
    }
    builder.triangle(corner[0], corner[1], corner[2]);
  }
  return builder.take();
}

// The ASCII grammar, token by token:
//   solid [name]  { facet normal N N N  outer loop  vertex X Y Z (x3)  endloop  endfacet }
//   endsolid [name]
// and possibly another solid after it.
class AsciiStl {
 public:
  AsciiStl(const std::string &d, const std::string &path, double scale, CallLimits *limits)
      : in_(d, 0), path_(path), builder_(scale), limits_(limits) {}

  Mesh read() {
    std::string_view t;
    in_.token(t);     // "solid", checked by looks_ascii
    in_.skip_line();  // the solid's name
    for (;;) {
      if (!in_.token(t)) truncated();
      if (t == "facet") {
        facet();
      } else if (t == "endsolid") {
        in_.skip_line();
        if (!in_.token(t)) break;
        if (t != "solid")
          fail("expected another 'solid' or the end of the file after 'endsolid', found " +
               quoted(t));
        in_.skip_line();
      } else {
        unexpected("'facet' or 'endsolid'", t);
      }
    }
    return builder_.take();
  }

 private:
  [[noreturn]] void fail(const std::string &what) const {
    throw Error(DP_ERR_PARSE,
                path_ + ": ASCII STL line " + std::to_string(in_.line()) + ": " + what);
  }
  [[noreturn]] void truncated() const { fail("the file ends before 'endsolid': it is truncated"); }
  // A wrong last token is a file cut short, not a wrong word.
  [[noreturn]] void unexpected(const std::string &expected, std::string_view found) {
    if (in_.at_end()) truncated();
    fail("expected " + expected + ", found " + quoted(found));
  }
  std::string_view next() {
    std::string_view t;
    if (!in_.token(t)) truncated();
    return t;
  }
  void expect(const char *word) {
    const std::string_view t = next();
    if (t != word) unexpected(std::string("'") + word + "'", t);
  }
  Eigen::Vector3d numbers(const char *what) {
    Eigen::Vector3d p;
    for (int k = 0; k < 3; ++k) {
      const std::string_view t = next();
      if (!parse_real(t, p[k])) unexpected(std::string("a number in the ") + what, t);
    }
    return p;
  }

  void facet() {
    stop_every(limits_, builder_.triangle_count(), "reading the STL file");
    expect("normal");
    numbers("normal");  // not used; a non-finite normal does no harm
    expect("outer");
    expect("loop");
    uint32_t corner[3];
    for (int k = 0; k < 3; ++k) {
      const std::string_view t = next();
      if (t == "endloop") fail("a facet with " + std::to_string(k) + " vertices (a facet has 3)");
      if (t != "vertex") unexpected("'vertex'", t);
      const Eigen::Vector3d p = numbers("vertex");
      if (!p.allFinite())
        throw Error(DP_ERR_BAD_MESH, path_ + ": ASCII STL line " + std::to_string(in_.line()) +
                                         ": the vertex is " + non_finite_word(p));
      corner[k] = builder_.vertex(p);
    }
    const std::string_view t = next();
    if (t == "vertex") fail("a facet with more than 3 vertices (a facet has 3)");
    if (t != "endloop") unexpected("'endloop'", t);
    expect("endfacet");
    builder_.triangle(corner[0], corner[1], corner[2]);
  }

  TextScanner in_;
  const std::string &path_;
  MeshBuilder builder_;
  CallLimits *limits_;
};

}  // namespace

Mesh read_stl(const std::string &d, const std::string &path, double scale, CallLimits *limits) {
  if (is_binary(d)) return read_binary(d, path, scale, limits);
  if (looks_ascii(d)) return AsciiStl(d, path, scale, limits).read();
  require(d.size() >= 84, DP_ERR_PARSE,
          path + ": not an STL file: " + std::to_string(d.size()) +
              " bytes is too short for binary STL (84 minimum) and it does not start with "
              "'solid' as ASCII STL does");
  throw Error(DP_ERR_PARSE, path + ": binary STL of " + std::to_string(d.size()) +
                                " bytes, but its header declares " + std::to_string(le32(d, 80)) +
                                " triangles (" + std::to_string(84 + 50ull * le32(d, 80)) +
                                " bytes): the file is truncated or not STL");
}

}  // namespace dp
