#include "geometry/mesh_files.hpp"

#include <unistd.h>

#include <atomic>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace testfiles {

namespace fs = std::filesystem;

TempDir::TempDir(const std::string &tag) {
  static std::atomic<int> counter{0};
  dir_ = (fs::temp_directory_path() /
          ("demoplan_" + tag + "_" + std::to_string(getpid()) + "_" + std::to_string(counter++)))
             .string();
  fs::remove_all(dir_);
  fs::create_directories(dir_);
}

TempDir::~TempDir() {
  std::error_code ec;
  fs::remove_all(dir_, ec);
}

void write_file(const std::string &path, const std::string &bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) throw std::runtime_error("cannot write " + path);
}

std::string read_file(const std::string &path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

Box make_box(double sx, double sy, double sz) {
  Box b;
  for (int i = 0; i < 8; ++i)
    b.corners.emplace_back(sx * (i & 1), sy * ((i >> 1) & 1), sz * ((i >> 2) & 1));
  // Corner i has bits x, y, z; each quad is counter-clockwise seen from outside.
  b.quads = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
  for (const auto &q : b.quads) {
    b.triangles.push_back({q[0], q[1], q[2]});
    b.triangles.push_back({q[0], q[2], q[3]});
  }
  return b;
}

namespace {

void put_f32(std::string &s, float f) { s.append(reinterpret_cast<const char *>(&f), 4); }
void put_u32(std::string &s, uint32_t v) { s.append(reinterpret_cast<const char *>(&v), 4); }
void put_u16(std::string &s, uint16_t v) { s.append(reinterpret_cast<const char *>(&v), 2); }

std::string base64(const std::string &in) {
  static const char *tab = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  size_t i = 0;
  for (; i + 2 < in.size(); i += 3) {
    const uint32_t v = uint8_t(in[i]) << 16 | uint8_t(in[i + 1]) << 8 | uint8_t(in[i + 2]);
    for (int k = 3; k >= 0; --k) out += tab[(v >> (6 * k)) & 63];
  }
  if (i + 1 == in.size()) {
    const uint32_t v = uint8_t(in[i]) << 16;
    out += tab[(v >> 18) & 63];
    out += tab[(v >> 12) & 63];
    out += "==";
  } else if (i + 2 == in.size()) {
    const uint32_t v = uint8_t(in[i]) << 16 | uint8_t(in[i + 1]) << 8;
    out += tab[(v >> 18) & 63];
    out += tab[(v >> 12) & 63];
    out += tab[(v >> 6) & 63];
    out += '=';
  }
  return out;
}

std::string gltf_buffer(const Box &b) {
  std::string buf;
  for (const auto &c : b.corners)
    for (int k = 0; k < 3; ++k) put_f32(buf, static_cast<float>(c[k]));
  for (const auto &t : b.triangles)
    for (uint32_t i : t) put_u16(buf, static_cast<uint16_t>(i));
  return buf;  // 96 + 72 = 168 bytes, a multiple of 4
}

std::string gltf_json(const Box &b, const std::string &buffer_entry) {
  std::ostringstream j;
  const Eigen::Vector3d mx = b.corners[7];
  j << R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],)"
    << R"("nodes":[{"mesh":0,"translation":[10,0,0],"scale":[2,2,2]}],)"
    << R"("meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1,"mode":4}]}],)"
    << R"("buffers":[)" << buffer_entry << "],"
    << R"("bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":96,"target":34962},)"
    << R"({"buffer":0,"byteOffset":96,"byteLength":72,"target":34963}],)"
    << R"("accessors":[{"bufferView":0,"componentType":5126,"count":8,"type":"VEC3",)"
    << R"("min":[0,0,0],"max":[)" << mx.x() << "," << mx.y() << "," << mx.z() << "]},"
    << R"({"bufferView":1,"componentType":5123,"count":36,"type":"SCALAR"}]})";
  return j.str();
}

}  // namespace

std::string stl_binary(const Box &b) {
  std::string s(80, ' ');
  s.replace(0, 10, "demoplan t");
  put_u32(s, static_cast<uint32_t>(b.triangles.size()));
  for (const auto &t : b.triangles) {
    for (int k = 0; k < 3; ++k) put_f32(s, 0.0f);  // normal: ignored by demoplan
    for (uint32_t i : t)
      for (int k = 0; k < 3; ++k) put_f32(s, static_cast<float>(b.corners[i][k]));
    s.append(2, '\0');
  }
  return s;
}

std::string stl_ascii(const Box &b) {
  std::ostringstream s;
  s << "solid box\n";
  for (const auto &t : b.triangles) {
    s << " facet normal 0 0 0\n  outer loop\n";
    for (uint32_t i : t)
      s << "   vertex " << b.corners[i].x() << " " << b.corners[i].y() << " " << b.corners[i].z()
        << "\n";
    s << "  endloop\n endfacet\n";
  }
  s << "endsolid box\n";
  return s.str();
}

std::string obj_quads_and_line(const Box &b) {
  std::ostringstream s;
  s << "# box with quads and one line\n";
  for (const auto &c : b.corners) s << "v " << c.x() << " " << c.y() << " " << c.z() << "\n";
  s << "v 100 100 100\n";
  for (const auto &q : b.quads)
    s << "f " << q[0] + 1 << " " << q[1] + 1 << " " << q[2] + 1 << " " << q[3] + 1 << "\n";
  s << "l 1 9\n";
  return s.str();
}

std::string ply_ascii_quads(const Box &b) {
  std::ostringstream s;
  s << "ply\nformat ascii 1.0\ncomment demoplan test\nelement vertex 8\n"
       "property float x\nproperty float y\nproperty float z\nelement face 6\n"
       "property list uchar int vertex_indices\nend_header\n";
  for (const auto &c : b.corners) s << c.x() << " " << c.y() << " " << c.z() << "\n";
  for (const auto &q : b.quads)
    s << "4 " << q[0] << " " << q[1] << " " << q[2] << " " << q[3] << "\n";
  return s.str();
}

std::string ply_binary_triangles(const Box &b) {
  std::string s =
      "ply\nformat binary_little_endian 1.0\nelement vertex 8\n"
      "property float x\nproperty float y\nproperty float z\nelement face 12\n"
      "property list uchar int vertex_indices\nend_header\n";
  for (const auto &c : b.corners)
    for (int k = 0; k < 3; ++k) put_f32(s, static_cast<float>(c[k]));
  for (const auto &t : b.triangles) {
    s += static_cast<char>(3);
    for (uint32_t i : t) put_u32(s, i);
  }
  return s;
}

std::string collada(const Box &b, const std::string &up_axis) {
  std::ostringstream s;
  s << R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="meter" meter="1"/><up_axis>)"
    << up_axis << R"(</up_axis></asset>
  <library_geometries>
    <geometry id="box" name="box">
      <mesh>
        <source id="box-pos">
          <float_array id="box-pos-array" count="24">)";
  for (const auto &c : b.corners) s << c.x() << " " << c.y() << " " << c.z() << " ";
  s << R"(</float_array>
          <technique_common>
            <accessor source="#box-pos-array" count="8" stride="3">
              <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
            </accessor>
          </technique_common>
        </source>
        <vertices id="box-vtx"><input semantic="POSITION" source="#box-pos"/></vertices>
        <triangles count="12">
          <input semantic="VERTEX" source="#box-vtx" offset="0"/>
          <p>)";
  for (const auto &t : b.triangles) s << t[0] << " " << t[1] << " " << t[2] << " ";
  s << R"(</p>
        </triangles>
      </mesh>
    </geometry>
  </library_geometries>
  <library_visual_scenes>
    <visual_scene id="scene" name="scene">
      <node id="parent" name="parent">
        <translate>10 0 0</translate>
        <node id="child" name="child">
          <matrix>2 0 0 0 0 2 0 0 0 0 2 0 0 0 0 1</matrix>
          <instance_geometry url="#box"/>
        </node>
      </node>
    </visual_scene>
  </library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
)";
  return s.str();
}

std::string gltf_embedded(const Box &b) {
  const std::string buf = gltf_buffer(b);
  return gltf_json(b, R"({"byteLength":)" + std::to_string(buf.size()) +
                          R"(,"uri":"data:application/octet-stream;base64,)" + base64(buf) +
                          R"("})");
}

std::string glb(const Box &b) {
  std::string bin = gltf_buffer(b);
  std::string json = gltf_json(b, R"({"byteLength":)" + std::to_string(bin.size()) + "}");
  while (json.size() % 4) json += ' ';
  while (bin.size() % 4) bin += '\0';
  std::string s = "glTF";
  put_u32(s, 2);
  put_u32(s, static_cast<uint32_t>(12 + 8 + json.size() + 8 + bin.size()));
  put_u32(s, static_cast<uint32_t>(json.size()));
  put_u32(s, 0x4E4F534A);  // "JSON"
  s += json;
  put_u32(s, static_cast<uint32_t>(bin.size()));
  put_u32(s, 0x004E4942);  // "BIN\0"
  s += bin;
  return s;
}

}  // namespace testfiles
