// What the own mesh readers share: vertex joining, triangulation, a token scanner and
// locale-free number parsing.
#include <locale.h>

#include <Eigen/Geometry>
#include <charconv>
#include <clocale>
#include <cmath>
#include <cstdlib>
#include <cstring>

#include "core/error.hpp"
#include "core/stop.hpp"
#include "geometry/mesh_read.hpp"

namespace dp {
namespace {

uint64_t bits_of(double v) {
  v += 0.0;  // -0 becomes +0, so both hash (and compare) alike
  uint64_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

// MurmurHash3's finalizer: coordinates read from floats have 29 zero low bits, which
// the slot index (the hash's low bits) must not inherit.
uint64_t mix(uint64_t h) {
  h ^= h >> 33;
  h *= 0xFF51AFD7ED558CCDull;
  h ^= h >> 33;
  h *= 0xC4CEB9FE1A85EC53ull;
  return h ^ (h >> 33);
}

size_t position_hash(const Eigen::Vector3d &p) {
  return static_cast<size_t>(mix(bits_of(p.x()) ^ mix(bits_of(p.y()) ^ mix(bits_of(p.z())))));
}

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f';
}

// A quad's diagonal a-c lies inside it unless b or d is its reflex corner.
bool reflex_at_b_or_d(const Eigen::Vector3d &a, const Eigen::Vector3d &b, const Eigen::Vector3d &c,
                      const Eigen::Vector3d &d) {
  const Eigen::Vector3d normal = (c - a).cross(d - b);
  return (b - a).cross(c - b).dot(normal) < 0 || (d - c).cross(a - d).dot(normal) < 0;
}

}  // namespace

bool has_own_mesh_reader(const std::string &ext) {
  return ext == "stl" || ext == "obj" || ext == "ply";
}

Mesh read_own_mesh(const std::string &data, const std::string &path, const std::string &ext,
                   double scale, CallLimits *limits) {
  try {
    if (ext == "stl") return read_stl(data, path, scale, limits);
    if (ext == "obj") return read_obj(data, path, scale, limits);
    return read_ply(data, path, scale, limits);
  } catch (const Error &e) {
    // The readers' polls (stop_every) say what was being done; the file goes in front.
    if (e.status() != DP_ERR_TIMEOUT && e.status() != DP_ERR_CANCELLED) throw;
    throw Error(e.status(), path + ": " + e.what());
  }
}

// ---- MeshBuilder ----------------------------------------------------------------

void MeshBuilder::rehash(size_t slots) {
  slots_.assign(slots, 0);
  const size_t mask = slots - 1;
  for (size_t i = 0; i < mesh_.vertices.size(); ++i) {
    size_t s = position_hash(mesh_.vertices[i]) & mask;
    while (slots_[s]) s = (s + 1) & mask;
    slots_[s] = static_cast<uint32_t>(i + 1);
  }
}

uint32_t MeshBuilder::vertex(const Eigen::Vector3d &p) {
  if (2 * (mesh_.vertices.size() + 1) > slots_.size())
    rehash(std::max<size_t>(64, 2 * slots_.size()));
  const size_t mask = slots_.size() - 1;
  const Eigen::Vector3d key(p.x() + 0.0, p.y() + 0.0, p.z() + 0.0);
  size_t s = position_hash(key) & mask;
  for (; slots_[s]; s = (s + 1) & mask)
    if (mesh_.vertices[slots_[s] - 1] == key) return slots_[s] - 1;
  require(mesh_.vertices.size() < UINT32_MAX, DP_ERR_BAD_MESH, "more than 2^32-1 vertices");
  mesh_.vertices.push_back(key);
  slots_[s] = static_cast<uint32_t>(mesh_.vertices.size());
  return slots_[s] - 1;
}

void MeshBuilder::polygon(const uint32_t *c, size_t n) {
  if (n < 3) {
    drop(1);
    return;
  }
  if (n == 4 && reflex_at_b_or_d(mesh_.vertices[c[0]], mesh_.vertices[c[1]], mesh_.vertices[c[2]],
                                 mesh_.vertices[c[3]])) {
    triangle(c[1], c[2], c[3]);
    triangle(c[1], c[3], c[0]);
    return;
  }
  for (size_t k = 1; k + 1 < n; ++k) triangle(c[0], c[k], c[k + 1]);
}

Mesh MeshBuilder::take() {
  for (Eigen::Vector3d &v : mesh_.vertices) v *= scale_;
  slots_.clear();
  return std::move(mesh_);
}

Mesh build_indexed_mesh(const IndexedFaces &faces, double scale, CallLimits *limits) {
  MeshBuilder builder(scale);
  builder.drop(faces.dropped);
  std::vector<uint32_t> joined(faces.positions.size(), UINT32_MAX);  // file index -> mesh index
  std::vector<uint32_t> face;
  size_t at = 0;
  for (size_t f = 0; f < faces.sizes.size(); ++f) {
    stop_every(limits, f, "building the mesh");
    face.clear();
    for (uint32_t k = 0; k < faces.sizes[f]; ++k) {
      const uint32_t i = faces.corners[at++];
      if (joined[i] == UINT32_MAX) joined[i] = builder.vertex(faces.positions[i]);
      face.push_back(joined[i]);
    }
    builder.polygon(face.data(), face.size());
  }
  return builder.take();
}

// ---- TextScanner ----------------------------------------------------------------

bool TextScanner::token(std::string_view &out) {
  for (; p_ < end_ && is_space(*p_); ++p_)
    if (*p_ == '\n') ++line_;
  if (p_ == end_) return false;
  const char *start = p_;
  while (p_ < end_ && !is_space(*p_)) ++p_;
  out = std::string_view(start, static_cast<size_t>(p_ - start));
  return true;
}

bool TextScanner::token_on_line(std::string_view &out) {
  while (p_ < end_ && *p_ != '\n' && is_space(*p_)) ++p_;
  if (p_ == end_ || *p_ == '\n') return false;
  return token(out);
}

void TextScanner::skip_line() {
  const void *nl = std::memchr(p_, '\n', static_cast<size_t>(end_ - p_));
  if (!nl) {
    p_ = end_;
    return;
  }
  p_ = static_cast<const char *>(nl) + 1;
  ++line_;
}

bool TextScanner::at_end() {
  std::string_view ignored;
  const char *p = p_;
  const size_t line = line_;
  const bool more = token(ignored);
  p_ = p;
  line_ = line;
  return !more;
}

// ---- numbers --------------------------------------------------------------------

bool parse_real(std::string_view t, double &out) {
  if (t.size() > 1 && t[0] == '+' && t[1] != '-') t.remove_prefix(1);
  const auto r = std::from_chars(t.data(), t.data() + t.size(), out);
  if (r.ptr != t.data() + t.size()) return false;
  if (r.ec == std::errc::result_out_of_range) {
    // from_chars leaves the value alone here; strtod in the C locale gives +-HUGE_VAL
    // (overflow, later rejected as infinite) or the nearest small value (underflow).
    static const locale_t c_locale = newlocale(LC_ALL_MASK, "C", locale_t(0));
    out = strtod_l(std::string(t).c_str(), nullptr, c_locale);
    return true;
  }
  return r.ec == std::errc();
}

bool parse_integer(std::string_view t, int64_t &out) {
  if (t.size() > 1 && t[0] == '+' && t[1] != '-') t.remove_prefix(1);
  const auto r = std::from_chars(t.data(), t.data() + t.size(), out);
  return r.ec == std::errc() && r.ptr == t.data() + t.size();
}

const char *non_finite_word(const Eigen::Vector3d &p) { return p.hasNaN() ? "NaN" : "infinite"; }

std::string quoted(std::string_view token) { return "'" + excerpt(std::string(token), 40) + "'"; }

}  // namespace dp
