// Rendered ChArUco views for the calibration tests: three cameras with known
// intrinsics and poses, a board (5x7 squares of 40 mm, DICT_6X6_250) held in 12 poses
// in front of them, rendered once per test process.
#pragma once

#include <vector>

#include "vision/charuco.hpp"
#include "vision/render/renderer.hpp"

namespace dp::vision::test {

struct BoardFrames {
  CharucoSpec spec;
  std::vector<Camera> cameras;               // the truth, world_T_camera included
  std::vector<Isometry> world_T_boards;      // per frame
  std::vector<std::vector<cv::Mat>> images;  // [camera][frame], 8-bit grey, 800x600
};

const BoardFrames &board_frames();

}  // namespace dp::vision::test
