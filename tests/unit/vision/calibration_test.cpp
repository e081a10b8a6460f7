// Rig calibration on rendered ChArUco views with known intrinsics and extrinsics: the
// renderer's board, OpenCV's intrinsics per camera, the bundle-adjusted extrinsics, and
// the C entry point with its files.
#include "vision/calibration.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>

#include "board_frames.hpp"
#include "demoplan.h"
#include "test_support.hpp"
#include "vision/charuco.hpp"
#include "vision/object_pose.hpp"
#include "vision/rig.hpp"

namespace dp::vision {
namespace {

constexpr double kDeg = 180.0 / 3.14159265358979323846;

std::vector<std::vector<CharucoView>> detect_all(const test::BoardFrames &b) {
  std::vector<std::vector<CharucoView>> views(b.cameras.size());
  for (size_t c = 0; c < b.cameras.size(); ++c)
    for (const cv::Mat &img : b.images[c]) views[c].push_back(detect_charuco(img, b.spec, nullptr));
  return views;
}

const std::vector<std::vector<CharucoView>> &views() {
  static const auto v = detect_all(test::board_frames());
  return v;
}

std::vector<cv::Size> sizes(const test::BoardFrames &b) {
  std::vector<cv::Size> s;
  for (const Camera &c : b.cameras) s.push_back(c.size);
  return s;
}

RigCalibrationOptions options() {
  RigCalibrationOptions o;
  o.board = test::board_frames().spec;
  return o;
}

TEST(Calibration, RenderedBoardCornersAreWhereTheBoardProjectsThem) {
  const auto &b = test::board_frames();
  double sq = 0;
  size_t n = 0;
  for (size_t c = 0; c < b.cameras.size(); ++c)
    for (size_t f = 0; f < b.world_T_boards.size(); ++f) {
      const CharucoView &v = views()[c][f];
      EXPECT_GE(v.pixels.size(), 12u) << "camera " << c << " frame " << f;
      const Isometry camera_T_board = b.cameras[c].world_T_camera.inverse() * b.world_T_boards[f];
      std::vector<Eigen::Vector3d> pc;
      for (const auto &p : v.object_points) pc.push_back(camera_T_board * p);
      const auto truth = project(b.cameras[c], pc);
      for (size_t i = 0; i < truth.size(); ++i) sq += (truth[i] - v.pixels[i]).squaredNorm(), ++n;
    }
  // The ground truth the calibration is judged by: sub-pixel saddle points, unbiased
  // (OpenCV 4.6's own are +0.5 px off in x and y; detect_charuco corrects them).
  EXPECT_LT(std::sqrt(sq / static_cast<double>(n)), 0.15);
}

TEST(Calibration, RecoversIntrinsicsAndExtrinsicsOfARenderedRig) {
  const auto &b = test::board_frames();
  const RigCalibration rig = calibrate_rig(views(), sizes(b), options());
  ASSERT_EQ(rig.cameras.size(), 3u);
  EXPECT_EQ(rig.board_frames.size(), b.world_T_boards.size());
  const Isometry world0 = b.cameras[0].world_T_camera;
  for (size_t c = 0; c < 3; ++c) {
    const Camera &est = rig.cameras[c].camera, &truth = b.cameras[c];
    EXPECT_EQ(rig.cameras[c].views, 12u) << c;
    EXPECT_NEAR(est.K(0, 0), truth.K(0, 0), 0.004 * truth.K(0, 0)) << c;
    EXPECT_NEAR(est.K(1, 1), truth.K(1, 1), 0.004 * truth.K(1, 1)) << c;
    EXPECT_NEAR(est.K(0, 2), truth.K(0, 2), 2.0) << c;
    EXPECT_NEAR(est.K(1, 2), truth.K(1, 2), 2.0) << c;
    EXPECT_NEAR(est.dist[0], truth.dist[0], 0.03) << c;
    EXPECT_LT(rig.cameras[c].intrinsic_rms_px, 0.2) << c;
    EXPECT_LT(rig.cameras[c].rig_rms_px, 0.25) << c;
    // world = camera 0: compare camera 0 -> camera c with the truth.
    const Isometry truth_0_T_c = world0.inverse() * truth.world_T_camera;
    EXPECT_LT(1000 * (est.world_T_camera.translation() - truth_0_T_c.translation()).norm(), 2.0)
        << c;
    EXPECT_LT(kDeg * rotation_distance(est.world_T_camera, truth_0_T_c), 0.1) << c;
    RecordProperty("camera" + std::to_string(c) + "_rig_rms_px",
                   std::to_string(rig.cameras[c].rig_rms_px));
  }
  EXPECT_TRUE(rig.cameras[0].camera.world_T_camera.isApprox(Isometry::Identity()));
  EXPECT_LE(rig.bundle.final_rms_px, rig.bundle.initial_rms_px);
  EXPECT_GE(rig.bundle.iterations, 1);
  // The board poses too (world = camera 0).
  for (size_t k = 0; k < rig.board_frames.size(); ++k) {
    const Isometry truth = world0.inverse() * b.world_T_boards[rig.board_frames[k]];
    EXPECT_LT(1000 * (rig.world_T_boards[k].translation() - truth.translation()).norm(), 2.0) << k;
  }
}

TEST(Calibration, BundleAdjustmentRepairsPerturbedExtrinsics) {
  // Seeds off by centimetres and degrees: the sparse adjustment alone brings the rig
  // back to the truth (intrinsics exact, so only the extrinsics are tested).
  const auto &b = test::board_frames();
  std::vector<Camera> cams = b.cameras;
  std::vector<Isometry> boards = b.world_T_boards;
  std::vector<BoardObservation> obs;
  for (size_t c = 0; c < 3; ++c)
    for (size_t f = 0; f < boards.size(); ++f)
      obs.push_back({c, f, views()[c][f].object_points, views()[c][f].pixels});
  // The gauge: camera 0 stays where it is; perturb the others and the boards.
  for (size_t c = 1; c < 3; ++c) {
    cams[c].world_T_camera.translation() +=
        Eigen::Vector3d(0.02, -0.015, 0.01) * static_cast<double>(c);
    cams[c].world_T_camera.linear() =
        cams[c].world_T_camera.linear() *
        Eigen::AngleAxisd(0.05, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  }
  for (Isometry &T : boards) T.translation() += Eigen::Vector3d(0.01, 0.01, -0.01);
  const BundleResult r = adjust_rig(cams, boards, obs);
  EXPECT_GT(r.initial_rms_px, 20.0);
  EXPECT_LT(r.final_rms_px, 0.2);
  for (size_t c = 1; c < 3; ++c) {
    EXPECT_LT(
        1000 * (cams[c].world_T_camera.translation() - b.cameras[c].world_T_camera.translation())
                   .norm(),
        1.0);
    EXPECT_LT(kDeg * rotation_distance(cams[c].world_T_camera, b.cameras[c].world_T_camera), 0.05);
  }
  EXPECT_TRUE(cams[0].world_T_camera.isApprox(b.cameras[0].world_T_camera));
}

// A board squarely facing the camera (a half turn about an axis in the image plane, as a
// rendered view can give exactly): OpenCV 4.6's IPPE seed is 2-6 px off there (the
// refinement recovered from it); pnp_candidates' first seed, SQPnP's, is exact.
TEST(Calibration, BoardPoseOfABoardSquarelyFacingTheCamera) {
  Camera camera;
  camera.K = cv::Matx33d(900, 0, 639.5, 0, 900, 359.5, 0, 0, 1);
  camera.dist = {0, 0, 0, 0, 0};
  camera.size = {1280, 720};
  for (const Eigen::Vector3d &axis : {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0)}) {
    Isometry truth = Isometry::Identity();
    truth.linear() = Eigen::AngleAxisd(M_PI, axis).toRotationMatrix();
    truth.translation() = Eigen::Vector3d(-0.05, 0.03, 0.6);
    CharucoView view;
    std::vector<Eigen::Vector3d> in_camera;
    for (int y = 0; y < 4; ++y)
      for (int x = 0; x < 6; ++x) {
        view.ids.push_back(6 * y + x);
        view.object_points.emplace_back(0.04 * x, 0.04 * y, 0.0);
        in_camera.push_back(truth * view.object_points.back());
      }
    view.pixels = project(camera, in_camera);
    std::vector<cv::Point3d> obj;
    std::vector<cv::Point2d> img;
    for (size_t i = 0; i < view.pixels.size(); ++i) {
      obj.emplace_back(view.object_points[i].x(), view.object_points[i].y(), 0.0);
      img.emplace_back(view.pixels[i].x(), view.pixels[i].y());
    }
    const std::vector<Isometry> seeds = pnp_candidates(camera, obj, img, cv::SOLVEPNP_IPPE);
    ASSERT_FALSE(seeds.empty());
    EXPECT_LT(rotation_distance(seeds.front(), truth), 1e-6) << axis.transpose();
    const RefinedPose pose = charuco_pose(camera, view);
    EXPECT_LT(rotation_distance(pose.world_T_object, truth), 1e-6) << axis.transpose();
    EXPECT_LT((pose.world_T_object.translation() - truth.translation()).norm(), 1e-6);
    EXPECT_LT(pose.rms_px, 1e-6);
  }
}

TEST(Calibration, BadRigsAreRejectedWithTheirReason) {
  const auto &b = test::board_frames();
  // Camera 2 sees the board only in frames where the others do not.
  auto split = views();
  for (size_t f = 0; f < 6; ++f) split[2][f] = CharucoView();
  for (size_t f = 6; f < 12; ++f) split[0][f] = split[1][f] = CharucoView();
  EXPECT_DP_ERROR(calibrate_rig(split, sizes(b), options()), DP_ERR_INVALID_ARGUMENT,
                  "camera 2 never sees");
  // Too few views for camera 1's intrinsics.
  auto few = views();
  for (size_t f = 2; f < 12; ++f) few[1][f] = CharucoView();
  EXPECT_DP_ERROR(calibrate_rig(few, sizes(b), options()), DP_ERR_TOO_FEW_POSES, "camera 1");
  RigCalibrationOptions o = options();
  o.min_corners = 2;
  EXPECT_DP_ERROR(calibrate_rig(views(), sizes(b), o), DP_ERR_OUT_OF_RANGE, "min_corners");
  EXPECT_DP_ERROR(calibrate_rig({}, {}, options()), DP_ERR_INVALID_ARGUMENT, "image size");
}

TEST(Calibration, CEntryPointWritesARigFileThatLoads) {
  const auto &b = test::board_frames();
  std::vector<std::string> folders;
  for (size_t c = 0; c < 3; ++c) {
    folders.push_back(test::temp_path("board_camera" + std::to_string(c)));
    std::filesystem::create_directories(folders.back());
    for (size_t f = 0; f < b.images[c].size(); ++f)
      cv::imwrite(folders.back() + "/view_" + std::to_string(10 + f) + ".png", b.images[c][f]);
  }
  std::vector<const char *> paths;
  for (const auto &f : folders) paths.push_back(f.c_str());
  const std::string out_dir = test::temp_path("calibration_out");
  dp_calibration_def def;
  dp_calibration_def_init(&def);
  dp_camera_calibration out[3];
  long last = 0;
  auto progress = [](int64_t done, int64_t total, void *user) {
    EXPECT_EQ(total, 36);
    *static_cast<long *>(user) = static_cast<long>(done);
  };
  ASSERT_EQ(dp_calibrate_rig(paths.data(), 3, &def, out_dir.c_str(), progress, &last, out), DP_OK)
      << dp_last_error();
  EXPECT_EQ(last, 36);
  const RigCalibration direct = calibrate_rig(views(), sizes(b), options());
  for (size_t c = 0; c < 3; ++c) {
    EXPECT_EQ(out[c].width, 800);
    EXPECT_EQ(out[c].views, 12);
    EXPECT_NEAR(out[c].camera_matrix[0], direct.cameras[c].camera.K(0, 0), 1e-6);
    EXPECT_NEAR(out[c].rig_rms_px, direct.cameras[c].rig_rms_px, 1e-9);
    EXPECT_NEAR(out[c].world_T_camera[0], direct.cameras[c].camera.world_T_camera.translation().x(),
                1e-9);
  }
  // The rig file is the capture's: calibrations and poses load back.
  const auto rig = load_rig(out_dir + "/rig.json");
  ASSERT_EQ(rig.size(), 3u);
  for (size_t c = 0; c < 3; ++c) {
    EXPECT_NEAR(rig[c].camera.K(0, 0), out[c].camera_matrix[0], 1e-9);
    EXPECT_NEAR(rig[c].camera.world_T_camera.translation().y(), out[c].world_T_camera[1], 1e-9);
    EXPECT_EQ(std::filesystem::path(rig[c].images), std::filesystem::absolute(folders[c]));
  }
}

}  // namespace
}  // namespace dp::vision
