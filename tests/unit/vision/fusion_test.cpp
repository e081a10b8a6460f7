// Gauss-Newton on SE(3) over several cameras: exact recovery without noise, robustness
// to gross outliers, honest uncertainty, and refusal of unusable input.
#include "vision/fusion.hpp"

#include <gtest/gtest.h>

#include <random>

#include "test_support.hpp"
#include "vision/object_pose.hpp"
#include "vision/render/scenario.hpp"

namespace dp::vision {
namespace {

Camera rig_camera(double azimuth_deg) {
  Camera c;
  c.name = "cam" + std::to_string(static_cast<int>(azimuth_deg));
  c.K = cv::Matx33d(1400, 0, 960, 0, 1400, 540, 0, 0, 1);
  c.dist = {-0.1, 0.05, 0.0003, -0.0002, 0};
  c.size = {1920, 1080};
  const double a = azimuth_deg * 3.14159265358979323846 / 180;
  c.world_T_camera = render::look_at(Eigen::Vector3d(0.4 * std::cos(a), 0.4 * std::sin(a), 0.3),
                                     Eigen::Vector3d(0, 0, 0.05));
  return c;
}

Isometry random_pose(std::mt19937_64 &rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  Isometry T = Isometry::Identity();
  T.linear() = rpy_to_matrix(0.5 * u(rng), 0.5 * u(rng), 3.1 * u(rng));
  T.translation() = Eigen::Vector3d(0.03 * u(rng), 0.03 * u(rng), 0.05 + 0.03 * u(rng));
  return T;
}

// Corners of a 60 mm cube's worth of points seen by each camera.
std::vector<CameraCorners> observe(const std::vector<Camera> &cams, const Isometry &world_T_object,
                                   double noise_px, std::mt19937_64 &rng) {
  std::normal_distribution<double> n(0, noise_px);
  std::vector<CameraCorners> out;
  for (const Camera &c : cams) {
    CameraCorners cc{&c, {}, {}};
    for (int i = 0; i < 8; ++i)
      cc.object_points.emplace_back(i & 1 ? 0.03 : -0.03, i & 2 ? 0.03 : -0.03,
                                    i & 4 ? 0.03 : -0.03);
    std::vector<Eigen::Vector3d> pc;
    for (const auto &p : cc.object_points)
      pc.push_back(c.world_T_camera.inverse() * world_T_object * p);
    for (const auto &px : project(c, pc)) cc.pixels.push_back(px + Eigen::Vector2d(n(rng), n(rng)));
    out.push_back(cc);
  }
  return out;
}

Isometry perturb(const Isometry &T, double angle, double shift) {
  Isometry P = T;
  P.linear() = T.linear() *
               Eigen::AngleAxisd(angle, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  P.translation() += Eigen::Vector3d(shift, -shift, 0.5 * shift);
  return P;
}

TEST(Fusion, RecoversExactPosesFromPerturbedSeeds) {
  const std::vector<Camera> cams = {rig_camera(0), rig_camera(120), rig_camera(240)};
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 50; ++trial) {
    const Isometry truth = random_pose(rng);
    const auto views = observe(cams, truth, 0.0, rng);
    const RefinedPose r = refine_pose(views, perturb(truth, 0.2, 0.01));
    EXPECT_LT((r.world_T_object.translation() - truth.translation()).norm(), 1e-9) << trial;
    EXPECT_LT(rotation_distance(r.world_T_object, truth), 1e-9) << trial;
    EXPECT_LT(r.rms_px, 1e-6);
    EXPECT_EQ(r.inliers, 24u);
  }
}

TEST(Fusion, HuberLossResistsAGrossOutlier) {
  const std::vector<Camera> cams = {rig_camera(0), rig_camera(120), rig_camera(240)};
  std::mt19937_64 rng(12);
  for (int trial = 0; trial < 30; ++trial) {
    const Isometry truth = random_pose(rng);
    auto views = observe(cams, truth, 0.3, rng);
    views[1].pixels[3] += Eigen::Vector2d(40, -25);  // one corner 47 px off
    const RefinedPose robust = refine_pose(views, perturb(truth, 0.1, 0.005));
    RefineOptions quadratic;
    quadratic.huber_px = 1e6;
    const RefinedPose plain = refine_pose(views, perturb(truth, 0.1, 0.005), quadratic);
    const double e_robust = (robust.world_T_object.translation() - truth.translation()).norm();
    const double e_plain = (plain.world_T_object.translation() - truth.translation()).norm();
    EXPECT_LT(e_robust, 0.0003) << trial;
    EXPECT_LT(e_robust, e_plain) << trial;
    EXPECT_EQ(robust.inliers, 23u) << trial;
  }
}

TEST(Fusion, UncertaintyMatchesTheObservedSpread) {
  const std::vector<Camera> cams = {rig_camera(0), rig_camera(120)};
  std::mt19937_64 rng(13);
  const Isometry truth = random_pose(rng);
  double sum_sq = 0, sigma_sum = 0;
  const int trials = 200;
  for (int t = 0; t < trials; ++t) {
    const RefinedPose r = refine_pose(observe(cams, truth, 0.5, rng), truth);
    sum_sq += (r.world_T_object.translation() - truth.translation()).squaredNorm();
    sigma_sum += r.sigma_position_m;
  }
  const double observed = std::sqrt(sum_sq / trials), predicted = sigma_sum / trials;
  EXPECT_GT(predicted, 0.5 * observed);
  EXPECT_LT(predicted, 2.0 * observed);
}

TEST(Fusion, RefusesTooFewCornersAndFlagsPointsBehindTheCamera) {
  const std::vector<Camera> cams = {rig_camera(0)};
  std::mt19937_64 rng(14);
  auto views = observe(cams, Isometry::Identity(), 0, rng);
  CameraCorners three = views[0];
  three.object_points.resize(3);
  three.pixels.resize(3);
  EXPECT_DP_ERROR(refine_pose({three}, Isometry::Identity()), DP_ERR_INVALID_ARGUMENT,
                  "at least 4 corners");
  // A seed that puts the object behind the camera cannot be refined.
  Isometry behind = cams[0].world_T_camera * Eigen::Translation3d(0, 0, -0.3);
  EXPECT_TRUE(refine_pose(views, behind).behind);
}

}  // namespace
}  // namespace dp::vision
