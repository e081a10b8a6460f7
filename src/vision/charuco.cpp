#include "vision/charuco.hpp"

#include <algorithm>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "core/error.hpp"
#include "vision/object_pose.hpp"

namespace dp::vision {

cv::Ptr<cv::aruco::CharucoBoard> make_charuco_board(const CharucoSpec &spec) {
  require(spec.squares_x >= 2 && spec.squares_y >= 2 && spec.square > 0 && spec.marker > 0 &&
              spec.marker < spec.square,
          DP_ERR_OUT_OF_RANGE,
          "ChArUco board needs at least 2x2 squares and 0 < marker < square length");
  require(spec.dictionary.dict != nullptr, DP_ERR_INVALID_ARGUMENT,
          "ChArUco board without a dictionary");
  const int markers = spec.squares_x * spec.squares_y / 2;
  require(markers <= spec.dictionary.size(), DP_ERR_OUT_OF_RANGE,
          "a " + std::to_string(spec.squares_x) + "x" + std::to_string(spec.squares_y) +
              " board needs " + std::to_string(markers) + " markers; " + spec.dictionary.name +
              " has " + std::to_string(spec.dictionary.size()));
  return cv::aruco::CharucoBoard::create(spec.squares_x, spec.squares_y,
                                         static_cast<float>(spec.square),
                                         static_cast<float>(spec.marker), spec.dictionary.dict);
}

CharucoView detect_charuco(const cv::Mat &gray, const CharucoSpec &spec, const Camera *camera,
                           const DetectorOptions &options) {
  const auto board = make_charuco_board(spec);
  DetectorOptions single = options;
  single.tracking = false;
  MarkerDetector detector(spec.dictionary, single);
  const std::vector<MarkerDetection> found = detector.detect(gray);
  CharucoView view;
  std::vector<std::vector<cv::Point2f>> corners;
  std::vector<int> ids;
  for (const MarkerDetection &d : found) {
    if (std::find(board->ids.begin(), board->ids.end(), d.id) == board->ids.end()) continue;
    corners.emplace_back(d.corners.begin(), d.corners.end());
    ids.push_back(d.id);
  }
  view.markers = ids.size();
  if (ids.empty()) return view;
  std::vector<cv::Point2f> chess;
  std::vector<int> chess_ids;
  if (camera) {
    cv::aruco::interpolateCornersCharuco(corners, ids, gray, board, chess, chess_ids, camera->K,
                                         cv::Mat(camera->dist, true).reshape(1, 1));
  } else {
    cv::aruco::interpolateCornersCharuco(corners, ids, gray, board, chess, chess_ids);
  }
  // OpenCV 4.6 returns these saddle points +0.5 px off in x and y (measured on rendered
  // boards with exact ground truth: mean (0.50, 0.50) px, while cv::cornerSubPix
  // started at the true corner stays within 0.01 px of it). Refining them once more
  // with cornerSubPix removes the offset.
  if (!chess.empty()) {
    cv::cornerSubPix(gray, chess, cv::Size(4, 4), cv::Size(-1, -1),
                     cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 100, 1e-4));
  }
  for (size_t i = 0; i < chess_ids.size(); ++i) {
    const cv::Point3f p = board->chessboardCorners[static_cast<size_t>(chess_ids[i])];
    view.ids.push_back(chess_ids[i]);
    view.object_points.emplace_back(p.x, p.y, p.z);
    view.pixels.emplace_back(chess[i].x, chess[i].y);
  }
  return view;
}

RefinedPose charuco_pose(const Camera &camera, const CharucoView &view) {
  require(view.pixels.size() >= 4, DP_ERR_TOO_FEW_POSES,
          "a board pose needs at least 4 chessboard corners, found " +
              std::to_string(view.pixels.size()));
  std::vector<cv::Point3d> obj;
  std::vector<cv::Point2d> img;
  for (size_t i = 0; i < view.pixels.size(); ++i) {
    obj.emplace_back(view.object_points[i].x(), view.object_points[i].y(),
                     view.object_points[i].z());
    img.emplace_back(view.pixels[i].x(), view.pixels[i].y());
  }
  // The board is planar: IPPE gives the (better) planar solution as the seed (SQPnP's
  // when IPPE fails, a board squarely facing the camera: object_pose.hpp).
  const std::vector<Isometry> seeds = pnp_candidates(camera, obj, img, cv::SOLVEPNP_IPPE);
  require(!seeds.empty(), DP_ERR_INVALID_ARGUMENT,
          "no board pose from " + std::to_string(obj.size()) +
              " chessboard corners (collinear corners?)");
  const Isometry &seed = seeds.front();
  // With world = camera, world_T_object is camera_T_board.
  Camera local = camera;
  local.world_T_camera = Isometry::Identity();
  CameraCorners cc{&local, view.object_points, view.pixels};
  return refine_pose({cc}, seed);
}

}  // namespace dp::vision
