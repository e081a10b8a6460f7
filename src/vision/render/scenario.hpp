// The synthetic capture scene shared by the tests, the benchmark and the example
// recording: the fixed part G (a box on a table, 35-40 mm markers on its top and sides)
// and the moving part L (a peg, 30 mm markers on its four sides and top) carried by a
// hand from above-left of G down onto it, seen by three cameras about 0.5 m away.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <vector>

#include "vision/camera.hpp"
#include "vision/marker_objects.hpp"
#include "vision/render/renderer.hpp"

namespace dp::vision::render {

struct ScenarioOptions {
  size_t frames = 24;
  double rate_hz = 30.0;
  size_t cameras = 3;  // 1..3 of the rig
  cv::Size image{1920, 1080};
  int supersampling = 3;
  double noise_sigma = 2.0;  // grey levels
  double blur_sigma_px = 0.7;
  bool lighting_changes = true;
  bool hand = true;  // an occluding hand next to L
  uint64_t seed = 7;
};

struct Scenario {
  ScenarioOptions options;
  std::vector<Camera> cameras;
  MarkerLayout layout;  // objects "L" (index 0) and "G" (index 1)
  std::vector<double> times;
  std::vector<Isometry> world_T_L, world_T_G;

  // Everything visible in a frame.
  std::vector<Plane> planes(size_t frame) const;
  // Lighting, blur, noise and seed of one camera's image of a frame.
  RenderOptions render_options(size_t frame, size_t camera) const;
  // Ground-truth fixed_T_moving = G_T_L.
  Isometry truth_G_T_L(size_t frame) const { return world_T_G[frame].inverse() * world_T_L[frame]; }

  std::vector<Plane> marker_planes;  // per layout marker (objects in order), at identity
  Plane table;
};

Scenario insertion_scenario(const ScenarioOptions &options = {});

// Camera pose looking from `eye` at `target` with the image x axis horizontal.
Isometry look_at(const Eigen::Vector3d &eye, const Eigen::Vector3d &target);

}  // namespace dp::vision::render
