// Small mesh files written by the tests themselves: a box [0,sx]x[0,sy]x[0,sz] in every
// format demoplan reads, plus a scratch directory to put them in.
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

namespace testfiles {

// A fresh, empty directory under the system temp dir, removed by the destructor.
class TempDir {
 public:
  explicit TempDir(const std::string &tag);
  ~TempDir();
  TempDir(const TempDir &) = delete;
  TempDir &operator=(const TempDir &) = delete;
  std::string path(const std::string &name) const { return dir_ + "/" + name; }
  const std::string &dir() const { return dir_; }

 private:
  std::string dir_;
};

void write_file(const std::string &path, const std::string &bytes);
std::string read_file(const std::string &path);

struct Box {
  std::vector<Eigen::Vector3d> corners;            // 8
  std::vector<std::array<uint32_t, 4>> quads;      // 6, outward
  std::vector<std::array<uint32_t, 3>> triangles;  // 12
};
Box make_box(double sx, double sy, double sz);

std::string stl_binary(const Box &b);
std::string stl_ascii(const Box &b);
// Quads, plus a line from corner 0 to an extra far vertex (100, 100, 100) the faces do not use.
std::string obj_quads_and_line(const Box &b);
std::string ply_ascii_quads(const Box &b);
std::string ply_binary_triangles(const Box &b);
// The box under <node translate 10 0 0><node matrix scale 2>, tagged with `up_axis`.
std::string collada(const Box &b, const std::string &up_axis);
// glTF 2 with a node at translation (10, 0, 0), scale 2; buffer embedded as base64.
std::string gltf_embedded(const Box &b);
std::string glb(const Box &b);

}  // namespace testfiles
