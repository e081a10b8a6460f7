// demoplan's own readers of the simple mesh formats (STL, OBJ, PLY), used by load_mesh in
// the caller's process instead of assimp, which crashes and spins on hostile files of
// these formats too (tests/data/hostile, tests/fuzz/regressions) and so had to run in the
// isolated helper. The readers are strict (a file that is not what its format says is
// DP_ERR_PARSE naming the file and the line or element), bounded (every count is checked
// against the bytes left before anything is allocated for it) and poll the call's limits.
//
// Each gives the Mesh assimp's path gives (mesh_import.cpp) for the same file: triangles in
// file order, polygons triangulated, lines and points counted as dropped, vertices joined
// by position in order of first use, multiplied by `scale`. The result is not finished
// (load_mesh calls finish_mesh); it may have no triangles.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/deadline.hpp"
#include "geometry/mesh.hpp"

namespace dp {

// True for "stl", "obj", "ply" (lower-case extensions).
bool has_own_mesh_reader(const std::string &ext);

// Reads `data`, the bytes of the file `path`, with the reader of `ext`. Throws PARSE,
// BAD_MESH (non-finite coordinates, indices out of range), TIMEOUT / CANCELLED.
Mesh read_own_mesh(const std::string &data, const std::string &path, const std::string &ext,
                   double scale, CallLimits *limits);

Mesh read_stl(const std::string &data, const std::string &path, double scale, CallLimits *limits);
Mesh read_obj(const std::string &data, const std::string &path, double scale, CallLimits *limits);
Mesh read_ply(const std::string &data, const std::string &path, double scale, CallLimits *limits);

// ---- shared by the readers (mesh_read_common.cpp) ---------------------------------

// Builds a mesh from corner positions: equal positions (exactly; -0 equals +0) become one
// vertex, numbered in order of first use, as assimp's JoinIdenticalVertices leaves them.
class MeshBuilder {
 public:
  explicit MeshBuilder(double scale) : scale_(scale) {}
  // The index of the vertex at `p` (finite), added when new. Throws BAD_MESH past 2^32-1.
  uint32_t vertex(const Eigen::Vector3d &p);
  void triangle(uint32_t a, uint32_t b, uint32_t c) { mesh_.triangles.push_back({a, b, c}); }
  // A face of vertex() indices: 3 or more corners are triangulated (a quad across the
  // diagonal that stays inside it, as assimp does; larger polygons fanned from the first
  // corner), 1 or 2 are a point or line and counted as dropped.
  void polygon(const uint32_t *corners, size_t n);
  void drop(size_t primitives) { mesh_.dropped_primitives += primitives; }
  size_t triangle_count() const { return mesh_.triangles.size(); }
  Mesh take();  // the vertices multiplied by the scale

 private:
  void rehash(size_t slots);
  double scale_;
  Mesh mesh_;
  std::vector<uint32_t> slots_;  // open addressing: vertex index + 1, 0 for empty
};

// Faces that index a vertex list (OBJ, PLY), checked by the reader: every corner is
// below positions.size(), every position finite.
struct IndexedFaces {
  std::vector<Eigen::Vector3d> positions;
  std::vector<uint32_t> corners;  // all faces' corners, one face after the other
  std::vector<uint32_t> sizes;    // corners per face (>= 1)
  size_t dropped = 0;             // line and point primitives found apart from faces
};
// The faces through a MeshBuilder: only the vertices they use are kept.
Mesh build_indexed_mesh(const IndexedFaces &faces, double scale, CallLimits *limits);

// Whitespace-separated tokens of a text, counting lines (for messages).
class TextScanner {
 public:
  TextScanner(const std::string &text, size_t start, size_t line = 1)
      : p_(text.data() + start), end_(text.data() + text.size()), line_(line) {}
  // The next token, across line ends. False at the end of the text.
  bool token(std::string_view &out);
  // The next token on the current line. False at the line's end (not consumed) or the text's.
  bool token_on_line(std::string_view &out);
  // Skips the rest of the current line and its line end.
  void skip_line();
  // True when nothing but whitespace is left.
  bool at_end();
  size_t line() const { return line_; }
  size_t left() const { return static_cast<size_t>(end_ - p_); }  // bytes not yet scanned

 private:
  const char *p_, *end_;
  size_t line_;
};

// The token as a number, the whole token (no locale; "+1" and "1e5" are numbers). "nan"
// and "inf" are numbers too, left to the caller; a value past double's range is +-inf.
bool parse_real(std::string_view token, double &out);
bool parse_integer(std::string_view token, int64_t &out);

// "NaN" or "infinite", for the message about a non-finite vertex.
const char *non_finite_word(const Eigen::Vector3d &p);

// The token quoted in a message: at most 40 bytes, control bytes escaped.
std::string quoted(std::string_view token);

}  // namespace dp
