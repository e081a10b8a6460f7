// Calibration files (YAML/XML through cv::FileStorage), their validation, and the
// projection helpers the pose solver relies on.
#include "vision/camera.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "test_support.hpp"

namespace dp::vision {
namespace {

using test::write_temp;

Camera example_camera() {
  Camera c;
  c.name = "example";
  c.K = cv::Matx33d(1400, 0, 955.5, 0, 1390, 541.25, 0, 0, 1);
  c.dist = {-0.1, 0.06, 0.0004, -0.0002, -0.01};
  c.size = {1920, 1080};
  return c;
}

const char *const kValidYaml =
    "%YAML:1.0\n---\nimage_width: 640\nimage_height: 480\n"
    "camera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n"
    "   data: [ 500., 0., 320., 0., 510., 240., 0., 0., 1. ]\n"
    "distortion_coefficients: !!opencv-matrix\n   rows: 1\n   cols: 5\n   dt: d\n"
    "   data: [ 0.1, -0.2, 0., 0., 0.05 ]\n";

// kValidYaml with one substring replaced.
std::string yaml_with(const std::string &from, const std::string &to) {
  std::string s = kValidYaml;
  const size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

TEST(Camera, ReadsTheTutorialCalibration) {
  DP_SHARED_FILE(path, "markers/opencv_contrib_4.6.0/tutorial_camera_charuco.yml");
  const Camera c = load_camera(path);
  EXPECT_NEAR(c.K(0, 0), 452.51, 0.01);
  EXPECT_NEAR(c.K(1, 1), 456.77, 0.01);
  EXPECT_NEAR(c.K(0, 2), 317.70, 0.01);
  EXPECT_NEAR(c.K(1, 2), 277.75, 0.01);
  ASSERT_EQ(c.dist.size(), 5u);
  EXPECT_NEAR(c.dist[4], 2.9542589406810080, 1e-12);
  EXPECT_EQ(c.size, cv::Size(640, 480));
}

TEST(Camera, YamlAndXmlRoundTrip) {
  const Camera c = example_camera();
  for (const char *ext : {".yml", ".xml", ".json"}) {
    const std::string path = test::temp_path(std::string("roundtrip") + ext);
    save_camera(c, path, 0.25);
    const Camera back = load_camera(path);
    for (int i = 0; i < 9; ++i) EXPECT_EQ(back.K.val[i], c.K.val[i]) << ext;
    EXPECT_EQ(back.dist, c.dist) << ext;
    EXPECT_EQ(back.size, c.size) << ext;
  }
}

TEST(Camera, MissingFileIsAnIoError) {
  EXPECT_DP_ERROR(load_camera("/nonexistent/cam.yml"), DP_ERR_IO, "/nonexistent/cam.yml");
  EXPECT_DP_ERROR(load_camera(std::filesystem::temp_directory_path().string()), DP_ERR_IO,
                  "not a regular file");
}

TEST(Camera, CorruptFilesAreParseErrors) {
  EXPECT_DP_ERROR(load_camera(write_temp("garbage.yml", "hello: [1, 2\n  : : ]]\n")), DP_ERR_PARSE,
                  "not valid YAML");
  EXPECT_DP_ERROR(load_camera(write_temp("empty.yml", "")), DP_ERR_PARSE, "empty.yml");
  EXPECT_DP_ERROR(load_camera(write_temp("binary.yml", std::string("\x89PNG\r\n\x1a\n\0\0", 10))),
                  DP_ERR_PARSE, "binary.yml");
  const std::string truncated = std::string(kValidYaml).substr(0, 180);
  EXPECT_DP_ERROR(load_camera(write_temp("truncated.yml", truncated)), DP_ERR_PARSE,
                  "truncated.yml");
}

TEST(Camera, MissingOrMisshapenFieldsAreNamed) {
  EXPECT_DP_ERROR(load_camera(write_temp("nok.yml", yaml_with("camera_matrix", "camera_matri"))),
                  DP_ERR_PARSE, "camera_matrix");
  EXPECT_DP_ERROR(
      load_camera(write_temp("nodist.yml", yaml_with("distortion_coefficients", "dist"))),
      DP_ERR_PARSE, "distortion_coefficients");
  EXPECT_DP_ERROR(
      load_camera(write_temp("now.yml", yaml_with("image_width: 640", "image_widht: 640"))),
      DP_ERR_PARSE, "image_width");
  EXPECT_DP_ERROR(
      load_camera(write_temp(
          "k32.yml",
          yaml_with("rows: 3\n   cols: 3\n   dt: d\n   data: [ 500., 0., 320., 0., 510., 240., 0., "
                    "0., 1. ]",
                    "rows: 3\n   cols: 2\n   dt: d\n   data: [ 500., 0., 320., 0., 510., 240. ]"))),
      DP_ERR_PARSE, "expected 3x3");
  EXPECT_DP_ERROR(load_camera(write_temp(
                      "d3.yml", yaml_with("cols: 5\n   dt: d\n   data: [ 0.1, -0.2, 0., 0., 0.05 ]",
                                          "cols: 3\n   dt: d\n   data: [ 0.1, -0.2, 0. ]"))),
                  DP_ERR_PARSE, "3 distortion coefficients");
}

TEST(Camera, ImpossibleValuesAreRejected) {
  EXPECT_DP_ERROR(load_camera(write_temp("fx.yml", yaml_with("500.", "-500."))),
                  DP_ERR_OUT_OF_RANGE, "fx");
  EXPECT_DP_ERROR(load_camera(write_temp("nan.yml", yaml_with("510.", ".nan"))), DP_ERR_NOT_FINITE,
                  "camera_matrix");
  EXPECT_DP_ERROR(
      load_camera(write_temp("size.yml", yaml_with("image_height: 480", "image_height: 0"))),
      DP_ERR_OUT_OF_RANGE, "0");
}

TEST(Camera, ImageSizeMismatchNamesBothSizes) {
  const Camera c = example_camera();
  EXPECT_NO_THROW(require_image_size(c, {1920, 1080}, "frame 3"));
  EXPECT_DP_ERROR(require_image_size(c, {1280, 720}, "frame 3"), DP_ERR_INVALID_ARGUMENT,
                  "1280x720");
  EXPECT_DP_ERROR(require_image_size(c, {1280, 720}, "frame 3"), DP_ERR_INVALID_ARGUMENT,
                  "1920x1080");
}

TEST(Camera, ProjectionJacobianMatchesFiniteDifferences) {
  const Camera c = example_camera();
  const std::vector<Eigen::Vector3d> pts = {{0.1, -0.05, 0.5}, {-0.2, 0.12, 0.6}, {0.0, 0.0, 0.4}};
  std::vector<double> J;
  const auto px = project(c, pts, J);
  for (size_t i = 0; i < pts.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      const double h = 1e-7;
      auto p = pts[i], m = pts[i];
      p[k] += h, m[k] -= h;
      const Eigen::Vector2d d = (project(c, {p})[0] - project(c, {m})[0]) / (2 * h);
      EXPECT_NEAR(J[6 * i + k], d.x(), 1e-3 * std::max(1.0, std::abs(d.x())));
      EXPECT_NEAR(J[6 * i + 3 + k], d.y(), 1e-3 * std::max(1.0, std::abs(d.y())));
    }
  EXPECT_EQ(px.size(), 3u);
}

TEST(Camera, UndistortInvertsProjectAcrossTheImage) {
  const Camera c = example_camera();
  std::vector<Eigen::Vector2d> pixels;
  for (double u : {0.0, 500.0, 1919.0})
    for (double v : {0.0, 540.0, 1079.0}) pixels.emplace_back(u, v);
  const auto n = undistort(c, pixels);
  std::vector<Eigen::Vector3d> rays;
  for (const auto &x : n) rays.emplace_back(x.x(), x.y(), 1.0);
  const auto back = project(c, rays);
  for (size_t i = 0; i < pixels.size(); ++i) EXPECT_LT((back[i] - pixels[i]).norm(), 1e-6) << i;
}

}  // namespace
}  // namespace dp::vision
