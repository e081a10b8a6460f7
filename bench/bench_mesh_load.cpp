// The cost of isolation (issue 15): loading a small file through the isolated loader's
// helper against loading it in-process (DEMOPLAN_ISOLATION=off), same file, same run.
// Cases: a 12-triangle mesh and a 10,000-triangle sphere as binary STL, and an OpenCV
// calibration file. Prints JSON with median and p90 per mode and the median's extra ms.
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
#include <string>
#include <vector>

#include "geometry/mesh.hpp"
#include "vision/camera.hpp"

namespace {

// A UV sphere of rings x segments quads, as binary STL (2 * rings * segments triangles).
std::string sphere_stl(int rings, int segments) {
  auto at = [&](int i, int j) {
    const double th = M_PI * i / rings, ph = 2 * M_PI * j / segments;
    return std::array<float, 3>{float(std::sin(th) * std::cos(ph)), float(std::sin(th) * std::sin(ph)),
                                float(std::cos(th))};
  };
  std::vector<std::array<std::array<float, 3>, 3>> tris;
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const auto a = at(i, j), b = at(i, j + 1), c = at(i + 1, j), d = at(i + 1, j + 1);
      tris.push_back({a, c, b});
      tris.push_back({b, c, d});
    }
  std::string out(80, '\0');
  const auto n = static_cast<uint32_t>(tris.size());
  out.append(reinterpret_cast<const char *>(&n), 4);
  for (const auto &t : tris) {
    out.append(12, '\0');
    for (const auto &v : t) out.append(reinterpret_cast<const char *>(v.data()), 12);
    out.append(2, '\0');
  }
  return out;
}

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

nlohmann::json stats(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return {{"median_ms", v[v.size() / 2]}, {"p90_ms", v[v.size() * 9 / 10]}};
}

nlohmann::json measure(const std::string &name, const std::function<void()> &load, int repeats) {
  nlohmann::json out = {{"case", name}};
  for (const bool isolated : {true, false}) {
    if (isolated) unsetenv("DEMOPLAN_ISOLATION");
    else setenv("DEMOPLAN_ISOLATION", "off", 1);
    load();  // warm: page cache, the helper's binary and libraries
    std::vector<double> t;
    for (int r = 0; r < repeats; ++r) {
      const auto t0 = std::chrono::steady_clock::now();
      load();
      t.push_back(ms_since(t0));
    }
    out[isolated ? "isolated" : "in_process"] = stats(t);
  }
  unsetenv("DEMOPLAN_ISOLATION");
  out["extra_ms"] = out["isolated"]["median_ms"].get<double>() - out["in_process"]["median_ms"].get<double>();
  return out;
}

}  // namespace

int main(int argc, char **argv) {
  int repeats = 50;
  for (int i = 1; i + 1 < argc; ++i)
    if (std::strcmp(argv[i], "--repeats") == 0) repeats = std::max(1, std::atoi(argv[i + 1]));
  const auto dir = std::filesystem::temp_directory_path() / ("bench_mesh_load_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const std::string small = (dir / "small.stl").string(), sphere = (dir / "sphere.stl").string();
  const std::string camera = (dir / "camera.yml").string();
  std::ofstream(small, std::ios::binary) << sphere_stl(2, 3);       // 12 triangles
  std::ofstream(sphere, std::ios::binary) << sphere_stl(50, 100);  // 10,000 triangles
  dp::vision::Camera c;
  c.name = "bench";
  c.K = cv::Matx33d(600, 0, 320, 0, 600, 240, 0, 0, 1);
  c.dist = {0.1, -0.2, 0, 0, 0.05};
  c.size = {640, 480};
  dp::vision::save_camera(c, camera);

  nlohmann::json cases = nlohmann::json::array();
  cases.push_back(measure("stl_12_triangles", [&] { dp::load_mesh(small, 1.0, 0); }, repeats));
  cases.push_back(measure("stl_10000_triangles", [&] { dp::load_mesh(sphere, 1.0, 0); }, repeats));
  cases.push_back(measure("calibration_yaml", [&] { dp::vision::load_camera(camera); }, repeats));
  std::filesystem::remove_all(dir);
  std::cout << nlohmann::json{{"benchmark", "isolated_loading"}, {"repeats", repeats}, {"cases", cases}}.dump(2)
            << "\n";
}
