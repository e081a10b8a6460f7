// Per-object pose from marker corners: IPPE_SQUARE's two solutions for one marker,
// the choice between them by other cameras and by the previous pose, rejection of a
// marker whose corners do not fit, and a marker squarely facing the camera.
#include "vision/object_pose.hpp"

#include <gtest/gtest.h>

#include <random>

#include "test_support.hpp"
#include "vision/render/scenario.hpp"

namespace dp::vision {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180;

Camera camera_at(const Eigen::Vector3d &eye) {
  Camera c;
  c.name = "cam";
  c.K = cv::Matx33d(1400, 0, 960, 0, 1400, 540, 0, 0, 1);
  c.dist = {-0.1, 0.05, 0, 0, 0};
  c.size = {1920, 1080};
  c.world_T_camera = render::look_at(eye, Eigen::Vector3d::Zero());
  return c;
}

MarkerObject one_marker_object(double side) {
  MarkerLayout l;
  l.dictionaries.push_back(dictionary_by_name("DICT_4X4_50"));
  MarkerObject o{"plate", 0, {}, false};
  Marker m;
  m.id = 3;
  m.side = side;
  o.markers.push_back(m);
  l.objects.push_back(o);
  finalize_layout(l, "test");
  return l.objects[0];
}

ViewObservation see(const std::vector<Camera> &cams, size_t c, const MarkerObject &o,
                    const Isometry &world_T_object, double noise, std::mt19937_64 &rng) {
  std::normal_distribution<double> n(0, noise);
  ViewObservation v{c, {}};
  for (size_t k = 0; k < o.markers.size(); ++k) {
    std::vector<Eigen::Vector3d> pc;
    for (const auto &p : o.markers[k].corners)
      pc.push_back(cams[c].world_T_camera.inverse() * world_T_object * p);
    const auto px = project(cams[c], pc);
    MarkerObservation m{k, {}};
    for (int i = 0; i < 4; ++i) m.corners[i] = px[i] + Eigen::Vector2d(n(rng), n(rng));
    v.markers.push_back(m);
  }
  return v;
}

Isometry tilted(double tilt_deg) {
  Isometry T = Isometry::Identity();
  T.linear() = rpy_to_matrix(tilt_deg * kDeg, 0.3 * tilt_deg * kDeg, 20 * kDeg);
  return T;
}

TEST(ObjectPose, SingleMarkerGivesBothPlanarSolutions) {
  const MarkerObject o = one_marker_object(0.04);
  const std::vector<Camera> cams = {camera_at({0.05, -0.3, 0.4})};
  std::mt19937_64 rng(1);
  const Isometry truth = tilted(25);
  const ViewObservation v = see(cams, 0, o, truth, 0.0, rng);
  const auto cand = view_candidates(cams[0], o, v.markers);
  ASSERT_EQ(cand.size(), 2u);
  const Isometry best = cams[0].world_T_camera * cand[0];
  EXPECT_LT(rotation_distance(best, truth), 1e-6);
  EXPECT_GT(rotation_distance(cams[0].world_T_camera * cand[1], truth), 5 * kDeg);
}

TEST(ObjectPose, AmbiguousSingleMarkerFollowsThePreviousPose) {
  // A 30 mm marker 0.65 m away seen almost face-on: both solutions fit the noise.
  const MarkerObject o = one_marker_object(0.03);
  const std::vector<Camera> cams = {camera_at({0.0, -0.04, 0.65})};
  std::mt19937_64 rng(2);
  const Isometry truth = tilted(12);
  // The mirror solution, from noise-free corners.
  const auto exact = view_candidates(cams[0], o, see(cams, 0, o, truth, 0.0, rng).markers);
  ASSERT_EQ(exact.size(), 2u);
  const Isometry mirror = cams[0].world_T_camera * exact[1];
  ASSERT_GT(rotation_distance(mirror, truth), 15 * kDeg);
  int ambiguous = 0, right_with_prior = 0;
  const int trials = 40;
  for (int t = 0; t < trials; ++t) {
    const ViewObservation v = see(cams, 0, o, truth, 0.4, rng);
    const ObjectEstimate e = estimate_object(cams, o, {v}, &truth);
    ASSERT_TRUE(e.found);
    ambiguous += e.ambiguous;
    right_with_prior +=
        rotation_distance(e.world_T_object, truth) < rotation_distance(e.world_T_object, mirror);
    if (e.ambiguous) {
      EXPECT_LE(e.confidence, 0.5);
    }
  }
  EXPECT_GE(ambiguous, trials / 2);
  // Not all: with noise the true branch sometimes is no local minimum at all (one
  // marker face-on); several markers or cameras are the real cure.
  EXPECT_GE(right_with_prior, trials - 2);
}

TEST(ObjectPose, SecondCameraResolvesTheAmbiguityWithoutPrior) {
  const MarkerObject o = one_marker_object(0.03);
  const std::vector<Camera> cams = {camera_at({0.0, -0.05, 0.9}), camera_at({0.4, 0.3, 0.35})};
  std::mt19937_64 rng(3);
  for (int t = 0; t < 30; ++t) {
    const Isometry truth = tilted(12 + t);
    const ObjectEstimate e = estimate_object(
        cams, o, {see(cams, 0, o, truth, 0.4, rng), see(cams, 1, o, truth, 0.4, rng)}, nullptr);
    ASSERT_TRUE(e.found);
    EXPECT_EQ(e.cameras, 2);
    EXPECT_LT(rotation_distance(e.world_T_object, truth), 2 * kDeg) << t;
    EXPECT_FALSE(e.ambiguous) << t;
  }
}

TEST(ObjectPose, MarkerThatDoesNotFitIsDropped) {
  render::ScenarioOptions so;
  so.frames = 2;
  const render::Scenario s = render::insertion_scenario(so);
  const MarkerObject &L = s.layout.objects[0];
  std::mt19937_64 rng(4);
  std::vector<ViewObservation> views;
  for (size_t c = 0; c < s.cameras.size(); ++c)
    views.push_back(see(s.cameras, c, L, s.world_T_L[0], 0.2, rng));
  // Corrupt one marker in camera 0 as a hand covering two of its corners would.
  ASSERT_FALSE(views[0].markers.empty());
  views[0].markers[0].corners[1] += Eigen::Vector2d(15, 9);
  views[0].markers[0].corners[2] += Eigen::Vector2d(12, 14);
  const ObjectEstimate e = estimate_object(s.cameras, L, views, nullptr);
  ASSERT_TRUE(e.found);
  EXPECT_EQ(e.rejected_markers, 1);
  EXPECT_LT((e.world_T_object.translation() - s.world_T_L[0].translation()).norm(), 0.0005);
  EXPECT_LT(e.rms_px, 0.5);
}

// A marker squarely facing the camera is a half turn about an axis in the image plane,
// where OpenCV 4.6's IPPE returns no rotation (96 px off) or NaN; SQPnP answers then.
TEST(ObjectPose, MarkerSquarelyFacingTheCameraHasItsPose) {
  const MarkerObject o = one_marker_object(0.048);
  Camera cam = camera_at({0, 0, 1});
  cam.world_T_camera = Isometry::Identity();
  std::mt19937_64 rng(5);
  const Eigen::Vector3d axes[] = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
                                  Eigen::Vector3d(1, 1, 0).normalized()};
  for (double x : {-0.036, 0.0, 0.05}) {
    for (const Eigen::Vector3d &axis : axes) {
      Isometry truth = Isometry::Identity();
      truth.linear() = Eigen::AngleAxisd(M_PI, axis).toRotationMatrix();
      truth.translation() = Eigen::Vector3d(x, 0.01, 0.2);
      const ViewObservation v = see({cam}, 0, o, truth, 0.0, rng);
      const auto cand = view_candidates(cam, o, v.markers);
      ASSERT_FALSE(cand.empty());
      EXPECT_LT(rotation_distance(cand[0], truth), 1e-6)
          << "x " << x << " axis " << axis.transpose();
      EXPECT_LT((cand[0].translation() - truth.translation()).norm(), 1e-7);
      const ObjectEstimate e = estimate_object({cam}, o, {v}, nullptr);
      ASSERT_TRUE(e.found) << "x " << x << " axis " << axis.transpose();
      EXPECT_LT(e.rms_px, 1e-3);
      EXPECT_LT(rotation_distance(e.world_T_object, truth), 1e-6);
    }
  }
}

TEST(ObjectPose, NoViewsMeansNotFound) {
  const MarkerObject o = one_marker_object(0.03);
  const std::vector<Camera> cams = {camera_at({0.0, -0.05, 0.9})};
  const ObjectEstimate e = estimate_object(cams, o, {ViewObservation{0, {}}}, nullptr);
  EXPECT_FALSE(e.found);
  EXPECT_EQ(e.cameras, 0);
}

}  // namespace
}  // namespace dp::vision
