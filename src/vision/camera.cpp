#include "vision/camera.hpp"

#include <cmath>
#include <opencv2/calib3d.hpp>

#include "core/error.hpp"
#include "core/input_limits.hpp"
#include "core/isolated_loader.hpp"
#include "vision/calibration_import.hpp"
#include "vision/files.hpp"

namespace dp::vision {

namespace {

bool known_dist_length(size_t n) {
  return n == 0 || n == 4 || n == 5 || n == 8 || n == 12 || n == 14;
}

cv::Mat dist_mat(const Camera &c) {
  return c.dist.empty() ? cv::Mat()
                        : cv::Mat(1, static_cast<int>(c.dist.size()), CV_64F,
                                  const_cast<double *>(c.dist.data()));
}

}  // namespace

Camera load_camera(const std::string &path) {
  // Read once, here: the checks of read_text_file (regular file, size cap) and the
  // screen of what OpenCV mishandles are ours; OpenCV then parses in the isolated loader.
  const std::string text =
      read_text_file(path, "calibration file", input_limit(DP_INPUT_CALIBRATION));
  const std::string where = "calibration file '" + path + "'";
  screen_filestorage_text(text, where);
  Camera c =
      isolation_enabled()
          ? decode_camera(run_isolated(calibration_loader, "camera", path, {where}, where), where)
          : parse_camera_text(text, where);
  c.name = path;
  validate_camera(c);
  return c;
}

void save_camera(const Camera &camera, const std::string &path, double rms_px) {
  validate_camera(camera);
  try {
    cv::FileStorage fs(path, cv::FileStorage::WRITE);
    require(fs.isOpened(), DP_ERR_IO, "cannot write calibration file '" + path + "'");
    fs << "image_width" << camera.size.width << "image_height" << camera.size.height;
    fs << "camera_matrix" << cv::Mat(camera.K);
    fs << "distortion_coefficients" << cv::Mat(camera.dist, true).reshape(1, 1);
    if (rms_px >= 0) fs << "avg_reprojection_error" << rms_px;
  } catch (const cv::Exception &e) {
    throw Error(DP_ERR_IO, "cannot write calibration file '" + path + "': " + e.err);
  }
}

void validate_camera(const Camera &c) {
  const std::string where = "camera '" + c.name + "'";
  require_finite(c.K.val, 9, where + " camera_matrix");
  require_finite(c.dist.data(), c.dist.size(), where + " distortion_coefficients");
  require(c.K(0, 0) > 0 && c.K(1, 1) > 0, DP_ERR_OUT_OF_RANGE,
          where + ": focal lengths fx = " + std::to_string(c.K(0, 0)) +
              ", fy = " + std::to_string(c.K(1, 1)) + " must be positive");
  require(c.K(1, 0) == 0 && c.K(2, 0) == 0 && c.K(2, 1) == 0 && c.K(2, 2) == 1, DP_ERR_PARSE,
          where + ": camera_matrix must be [fx s cx; 0 fy cy; 0 0 1]");
  require(known_dist_length(c.dist.size()), DP_ERR_PARSE,
          where + ": " + std::to_string(c.dist.size()) +
              " distortion coefficients; OpenCV models have 4, 5, 8, 12 or 14");
  require(c.size.width > 0 && c.size.height > 0 && c.size.width <= 65536 && c.size.height <= 65536,
          DP_ERR_OUT_OF_RANGE,
          where + ": image size " + std::to_string(c.size.width) + "x" +
              std::to_string(c.size.height) + " is not 1..65536 on each side");
  require_rotation(c.world_T_camera.linear(), where + " world_T_camera");
  require_finite(c.world_T_camera.translation().data(), 3, where + " world_T_camera");
}

void require_image_size(const Camera &camera, cv::Size image, const std::string &what) {
  require(image == camera.size, DP_ERR_INVALID_ARGUMENT,
          what + " is " + std::to_string(image.width) + "x" + std::to_string(image.height) +
              " but camera '" + camera.name + "' is calibrated for " +
              std::to_string(camera.size.width) + "x" + std::to_string(camera.size.height));
}

namespace {

// Pixels of camera-frame points through OpenCV's model; with `J`, also its 2N x (10 +
// ndist) Jacobian (d/drvec, d/dtvec, d/df, d/dc, d/ddist).
std::vector<cv::Point2d> project_cv(const Camera &camera,
                                    const std::vector<Eigen::Vector3d> &points_camera, cv::Mat *J) {
  std::vector<cv::Point3d> in(points_camera.size());
  for (size_t i = 0; i < in.size(); ++i)
    in[i] = {points_camera[i].x(), points_camera[i].y(), points_camera[i].z()};
  std::vector<cv::Point2d> px;
  if (in.empty()) return px;
  if (J)
    cv::projectPoints(in, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), camera.K, dist_mat(camera), px,
                      *J);
  else
    cv::projectPoints(in, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), camera.K, dist_mat(camera), px);
  return px;
}

}  // namespace

std::vector<Eigen::Vector2d> project(const Camera &camera,
                                     const std::vector<Eigen::Vector3d> &points_camera) {
  const std::vector<cv::Point2d> px = project_cv(camera, points_camera, nullptr);
  std::vector<Eigen::Vector2d> out(px.size());
  for (size_t i = 0; i < px.size(); ++i) out[i] = {px[i].x, px[i].y};
  return out;
}

std::vector<Eigen::Vector2d> project(const Camera &camera,
                                     const std::vector<Eigen::Vector3d> &points_camera,
                                     std::vector<double> &jacobians) {
  jacobians.assign(6 * points_camera.size(), 0.0);
  // With rvec = tvec = 0 the point is already in the camera frame, so d/dtvec is
  // exactly d(pixel)/d(point): OpenCV's own distortion model, differentiated.
  cv::Mat J;
  const std::vector<cv::Point2d> px = project_cv(camera, points_camera, &J);
  std::vector<Eigen::Vector2d> out(px.size());
  for (size_t i = 0; i < px.size(); ++i) {
    out[i] = {px[i].x, px[i].y};
    for (int r = 0; r < 2; ++r)
      for (int k = 0; k < 3; ++k)
        jacobians[6 * i + 3 * r + k] = J.at<double>(static_cast<int>(2 * i) + r, 3 + k);
  }
  return out;
}

std::vector<Eigen::Vector2d> undistort(const Camera &camera,
                                       const std::vector<Eigen::Vector2d> &pixels) {
  std::vector<Eigen::Vector2d> out(pixels.size());
  if (pixels.empty()) return out;
  std::vector<cv::Point2d> in(pixels.size()), un;
  for (size_t i = 0; i < in.size(); ++i) in[i] = {pixels[i].x(), pixels[i].y()};
  // The default 5 iterations leave ~0.1 px of error at the image borders.
  cv::undistortPoints(in, un, camera.K, dist_mat(camera), cv::noArray(), cv::noArray(),
                      cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 50, 1e-12));
  for (size_t i = 0; i < un.size(); ++i) out[i] = {un[i].x, un[i].y};
  return out;
}

Isometry isometry_from_rvec_tvec(const cv::Mat &rvec, const cv::Mat &tvec) {
  cv::Mat R;
  cv::Rodrigues(rvec, R);
  Isometry T = Isometry::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) T.linear()(r, c) = R.at<double>(r, c);
    T.translation()(r) = tvec.at<double>(r);
  }
  return T;
}

}  // namespace dp::vision
