// The cost of loading a file safely (issue 15), same file, same run. Meshes: demoplan's
// own reader (what dp_mesh_load does for STL, OBJ and PLY) against assimp in the isolated
// helper (what it did before) and assimp in-process (import_mesh, the baseline:
// "at most 2 ms more than in-process"). Cases: a 12-triangle binary STL and a UV sphere of
// 10,000 triangles as binary STL, binary PLY and OBJ. The OpenCV calibration file: the
// isolated helper against in-process (DEMOPLAN_ISOLATION=off). Prints JSON with median and
// p90 per mode and the differences of the medians.
// Usage: bench_mesh_load [--repeats R]
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "core/isolated_loader.hpp"
#include "geometry/mesh.hpp"
#include "geometry/mesh_import.hpp"
#include "vision/camera.hpp"

namespace {

// A UV sphere of rings x segments quads (2 * rings * segments triangles).
struct Sphere {
  std::vector<std::array<float, 3>> vertices;
  std::vector<std::array<uint32_t, 3>> triangles;
};

Sphere sphere(int rings, int segments) {
  Sphere s;
  for (int i = 0; i <= rings; ++i)
    for (int j = 0; j <= segments; ++j) {
      const double th = M_PI * i / rings, ph = 2 * M_PI * j / segments;
      s.vertices.push_back({float(std::sin(th) * std::cos(ph)), float(std::sin(th) * std::sin(ph)),
                            float(std::cos(th))});
    }
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const uint32_t a = i * (segments + 1) + j, b = a + 1, c = a + segments + 1, d = c + 1;
      s.triangles.push_back({a, c, b});
      s.triangles.push_back({b, c, d});
    }
  return s;
}

template <typename T>
void put(std::string &out, const T &v) {
  out.append(reinterpret_cast<const char *>(&v), sizeof v);
}

std::string as_stl(const Sphere &s) {
  std::string out(80, '\0');
  put(out, static_cast<uint32_t>(s.triangles.size()));
  for (const auto &t : s.triangles) {
    out.append(12, '\0');
    for (uint32_t i : t) put(out, s.vertices[i]);
    out.append(2, '\0');
  }
  return out;
}

std::string as_ply(const Sphere &s) {
  std::string out =
      "ply\nformat binary_little_endian 1.0\nelement vertex " + std::to_string(s.vertices.size()) +
      "\nproperty float x\nproperty float y\nproperty float z\nelement face " +
      std::to_string(s.triangles.size()) + "\nproperty list uchar int vertex_indices\nend_header\n";
  for (const auto &v : s.vertices) put(out, v);
  for (const auto &t : s.triangles) {
    out += char(3);
    put(out, t);
  }
  return out;
}

std::string as_obj(const Sphere &s) {
  std::ostringstream out;
  out.precision(9);
  for (const auto &v : s.vertices) out << "v " << v[0] << " " << v[1] << " " << v[2] << "\n";
  for (const auto &t : s.triangles)
    out << "f " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
  return out.str();
}

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

nlohmann::json stats(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return {{"median_ms", v[v.size() / 2]}, {"p90_ms", v[v.size() * 9 / 10]}};
}

using Modes = std::vector<std::pair<std::string, std::function<void()>>>;

// Each mode in turn: one warm-up load (page cache, the helper's binary and libraries),
// then `repeats` timed loads.
nlohmann::json measure(const std::string &name, const Modes &modes, int repeats) {
  nlohmann::json out = {{"case", name}};
  for (const auto &[mode, load] : modes) {
    load();
    std::vector<double> t;
    for (int r = 0; r < repeats; ++r) {
      const auto t0 = std::chrono::steady_clock::now();
      load();
      t.push_back(ms_since(t0));
    }
    out[mode] = stats(t);
  }
  return out;
}

double median(const nlohmann::json &c, const char *mode) {
  return c[mode]["median_ms"].get<double>();
}

nlohmann::json mesh_case(const std::string &name, const std::string &path, int repeats) {
  const Modes modes = {{"own_reader", [&] { dp::load_mesh(path, 1.0, DP_UP_AXIS_KEEP); }},
                       {"assimp_isolated",
                        [&] {
                          dp::Mesh m = dp::decode_mesh(
                              dp::run_isolated(dp::mesh_loader, "mesh", path, {"1", "0"}, path),
                              path);
                          dp::finish_mesh(m, path);
                        }},
                       {"assimp_in_process", [&] {
                          dp::Mesh m = dp::import_mesh(path, 1.0, DP_UP_AXIS_KEEP);
                          dp::finish_mesh(m, path);
                        }}};
  nlohmann::json c = measure(name, modes, repeats);
  c["own_minus_assimp_in_process_ms"] = median(c, "own_reader") - median(c, "assimp_in_process");
  c["assimp_isolated_minus_own_ms"] = median(c, "assimp_isolated") - median(c, "own_reader");
  return c;
}

}  // namespace

int main(int argc, char **argv) {
  int repeats = 50;
  for (int i = 1; i + 1 < argc; ++i)
    if (std::strcmp(argv[i], "--repeats") == 0) repeats = std::max(1, std::atoi(argv[i + 1]));
  const auto dir =
      std::filesystem::temp_directory_path() / ("bench_mesh_load_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const Sphere big = sphere(50, 100);  // 10,000 triangles
  const std::vector<std::pair<std::string, std::string>> meshes = {
      {"stl_12_triangles", as_stl(sphere(2, 3))},
      {"stl_10000_triangles", as_stl(big)},
      {"ply_10000_triangles", as_ply(big)},
      {"obj_10000_triangles", as_obj(big)}};
  const std::string camera = (dir / "camera.yml").string();
  dp::vision::Camera c;
  c.name = "bench";
  c.K = cv::Matx33d(600, 0, 320, 0, 600, 240, 0, 0, 1);
  c.dist = {0.1, -0.2, 0, 0, 0.05};
  c.size = {640, 480};
  dp::vision::save_camera(c, camera);

  nlohmann::json cases = nlohmann::json::array();
  for (const auto &[name, bytes] : meshes) {
    const std::string path = (dir / (name + "." + name.substr(0, 3))).string();
    std::ofstream(path, std::ios::binary) << bytes;
    cases.push_back(mesh_case(name, path, repeats));
  }
  const Modes calibration = {{"isolated",
                              [&] {
                                unsetenv("DEMOPLAN_ISOLATION");
                                dp::vision::load_camera(camera);
                              }},
                             {"in_process", [&] {
                                setenv("DEMOPLAN_ISOLATION", "off", 1);
                                dp::vision::load_camera(camera);
                              }}};
  nlohmann::json cal = measure("calibration_yaml", calibration, repeats);
  unsetenv("DEMOPLAN_ISOLATION");
  cal["extra_ms"] = median(cal, "isolated") - median(cal, "in_process");
  cases.push_back(cal);
  std::filesystem::remove_all(dir);
  std::cout << nlohmann::json{{"benchmark", "mesh_and_calibration_loading"},
                              {"repeats", repeats},
                              {"cases", cases}}
                   .dump(2)
            << "\n";
}
