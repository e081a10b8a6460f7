// ChArUco boards: chessboard corners located through the ArUco markers between them,
// for board poses and, later, calibration. Object points are the board's own
// chessboardCorners (OpenCV 4.6 frame: origin at the top-left chessboard corner, x
// along the squares' rows, y down the board, z into it), so they always match the ids
// interpolateCornersCharuco returns.
#pragma once

#include <opencv2/aruco/charuco.hpp>
#include <vector>

#include "vision/camera.hpp"
#include "vision/detector.hpp"
#include "vision/dictionary.hpp"
#include "vision/fusion.hpp"

namespace dp::vision {

struct CharucoSpec {
  int squares_x = 5, squares_y = 7;
  double square = 0.04, marker = 0.02;  // metres
  Dictionary dictionary;
};

struct CharucoView {
  std::vector<int> ids;                        // chessboard corner ids
  std::vector<Eigen::Vector3d> object_points;  // board frame
  std::vector<Eigen::Vector2d> pixels;
  size_t markers = 0;  // ArUco markers detected on the board
};

// Throws OUT_OF_RANGE for fewer than 2 squares per side or sizes that are not
// 0 < marker < square.
cv::Ptr<cv::aruco::CharucoBoard> make_charuco_board(const CharucoSpec &spec);

// Detects the board in a grey image. `camera` (may be null) lets OpenCV interpolate
// with the lens model instead of local homographies.
CharucoView detect_charuco(const cv::Mat &gray, const CharucoSpec &spec, const Camera *camera,
                           const DetectorOptions &options = {});

// camera_T_board from the view's corners: PnP seed, then the robust refinement.
// Throws TOO_FEW_POSES for fewer than 4 corners.
RefinedPose charuco_pose(const Camera &camera, const CharucoView &view);

}  // namespace dp::vision
