// The insertion scenario rendered once per test process (rendering 1080p frames is
// the slow part of the vision tests), shared by every test that needs it.
#pragma once

#include <vector>

#include "vision/render/scenario.hpp"

namespace dp::vision::test {

struct RenderedScenario {
  render::Scenario scenario;
  std::vector<std::vector<cv::Mat>> images;  // [frame][camera], 8-bit grey
};

// Three cameras, 1920x1080, 12 frames at 30 Hz, noise, blur, lighting changes and the
// occluding hand: the conditions of the accuracy requirement.
const RenderedScenario &insertion_frames();

// Ground-truth corners of a layout marker in a frame (object index, marker index).
std::array<Eigen::Vector2d, 4> truth_corners(const render::Scenario &s, size_t frame, size_t camera,
                                             size_t object, size_t marker);

}  // namespace dp::vision::test
