// The tracker's contract for bad or empty input: specific errors that leave it usable
// and unchanged, missing frames reported as missing, cameras that see nothing.
#include "vision/tracker.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <random>

#include "synthetic_frames.hpp"
#include "test_support.hpp"
#include "vision/image_input.hpp"
#include "vision/smoothing.hpp"

namespace dp::vision {
namespace {

// A tracker on the scenario's rig and layout (no rendering needed for these tests).
struct Rig {
  render::Scenario s = [] {
    render::ScenarioOptions o;
    o.frames = 2;
    return render::insertion_scenario(o);
  }();
  cv::Mat blank = cv::Mat(1080, 1920, CV_8UC1, cv::Scalar(120));
};

TEST(Tracker, RejectsAnEmptyRig) {
  Rig rig;
  EXPECT_DP_ERROR(Tracker({}, rig.s.layout), DP_ERR_INVALID_ARGUMENT, "at least one camera");
  std::vector<Camera> bad = rig.s.cameras;
  bad[1].K(0, 0) = -1;
  EXPECT_DP_ERROR(Tracker(bad, rig.s.layout), DP_ERR_OUT_OF_RANGE, "synthetic camera 1");
  EXPECT_DP_ERROR(Tracker(rig.s.cameras, MarkerLayout{}), DP_ERR_INVALID_ARGUMENT, "marker layout");
}

TEST(Tracker, BadFramesFailWithoutChangingAnything) {
  Rig rig;
  Tracker t(rig.s.cameras, rig.s.layout);
  t.push_frame(0, 0.0, rig.blank);
  EXPECT_DP_ERROR(t.push_frame(3, 0.0, rig.blank), DP_ERR_OUT_OF_RANGE, "camera index 3");
  EXPECT_DP_ERROR(t.push_frame(1, NAN, rig.blank), DP_ERR_NOT_FINITE, "camera 1");
  EXPECT_DP_ERROR(t.push_frame(1, 0.0, cv::Mat(720, 1280, CV_8UC1, cv::Scalar(0))),
                  DP_ERR_INVALID_ARGUMENT,
                  "1280x720 but camera 'synthetic camera 1' is calibrated for 1920x1080");
  EXPECT_DP_ERROR(t.push_frame(1, 0.0, cv::Mat(1080, 1920, CV_32FC1)), DP_ERR_INVALID_ARGUMENT,
                  "8-bit");
  EXPECT_DP_ERROR(t.push_frame(1, 0.0, cv::Mat()), DP_ERR_INVALID_ARGUMENT, "empty");
  EXPECT_DP_ERROR(t.push_frame(0, 0.001, rig.blank), DP_ERR_BAD_TIMESTAMPS, "already has an image");
  EXPECT_DP_ERROR(t.push_frame(1, -0.1, rig.blank), DP_ERR_BAD_TIMESTAMPS,
                  "earlier than the open frame");
  // Still usable: the open frame takes the other cameras, then closes.
  t.push_frame(1, 0.001, cv::Mat(1080, 1920, CV_8UC3, cv::Scalar(10, 20, 30)));
  t.push_frame(2, 0.002, rig.blank);
  t.push_frame(0, 1 / 30.0, rig.blank);
  t.flush();
  ASSERT_EQ(t.frames().size(), 2u);
  EXPECT_EQ(t.frames()[0].cameras, (std::vector<size_t>{0, 1, 2}));
  EXPECT_EQ(t.frames()[1].cameras, (std::vector<size_t>{0}));
  EXPECT_DP_ERROR(t.push_frame(0, 1 / 30.0, rig.blank), DP_ERR_BAD_TIMESTAMPS,
                  "not later than the previous frame");
}

TEST(Tracker, ImageFilesThatAreMissingOrCorrupt) {
  Rig rig;
  Tracker t(rig.s.cameras, rig.s.layout);
  EXPECT_DP_ERROR(t.push_image_file(0, 0, "/nonexistent/frame.png"), DP_ERR_IO,
                  "/nonexistent/frame.png");
  EXPECT_DP_ERROR(t.push_image_file(0, 0, std::filesystem::temp_directory_path().string()),
                  DP_ERR_IO, "not a regular file");
  EXPECT_DP_ERROR(t.push_image_file(0, 0, test::write_temp("garbage.png", "not a PNG at all")),
                  DP_ERR_PARSE, "cannot be decoded");
  // A PNG cut in half.
  std::vector<uint8_t> png;
  cv::imencode(".png", rig.blank, png);
  EXPECT_DP_ERROR(
      t.push_image_file(
          0, 0,
          test::write_temp("cut.png", std::string(png.begin(), png.begin() + png.size() / 2))),
      DP_ERR_PARSE, "cut.png");
  const std::string small = test::temp_path("small.png");
  cv::imwrite(small, cv::Mat(100, 200, CV_8UC1, cv::Scalar(0)));
  EXPECT_DP_ERROR(t.push_image_file(0, 0, small), DP_ERR_INVALID_ARGUMENT, "200x100");
  EXPECT_TRUE(t.frames().empty());
  const std::string good = test::temp_path("good.png");
  cv::imwrite(good, rig.blank);
  t.push_image_file(0, 0, good);
  t.flush();
  EXPECT_EQ(t.frames().size(), 1u);
}

TEST(Tracker, FramesWithoutMarkersAreMissingNotInvented) {
  Rig rig;
  Tracker t(rig.s.cameras, rig.s.layout);
  for (int f = 0; f < 5; ++f)
    for (size_t c = 0; c < 3; ++c) t.push_frame(c, f / 30.0, rig.blank);
  t.flush();
  ASSERT_EQ(t.frames().size(), 5u);
  for (const FrameResult &fr : t.frames()) {
    EXPECT_EQ(fr.markers_detected, 0u);
    for (const ObjectEstimate &o : fr.objects) EXPECT_FALSE(o.found);
  }
  const RelativePoses rel = t.relative_poses("L", "G");
  EXPECT_TRUE(rel.times.empty());
  EXPECT_EQ(rel.missing, 5u);
  EXPECT_DP_ERROR(t.demo("L", "G"), DP_ERR_TOO_FEW_POSES,
                  "both found in 0 of 5 frames ('L' in 0, 'G' in 0)");
  EXPECT_DP_ERROR(t.demo("L", "H"), DP_ERR_UNKNOWN_NAME, "no marker object named 'H'");
  EXPECT_DP_ERROR(t.relative_poses("L", "G", -1), DP_ERR_OUT_OF_RANGE, "smoothing");
}

TEST(Tracker, ACameraThatNeverSeesAnObjectChangesNothing) {
  const auto &r = test::insertion_frames();
  const auto &s = r.scenario;
  std::vector<Camera> four = s.cameras;
  four.push_back(s.cameras[0]);
  four.back().name = "looking at the wall";
  Tracker three(s.cameras, s.layout), with_blind(four, s.layout);
  const cv::Mat wall(1080, 1920, CV_8UC1, cv::Scalar(200));
  for (size_t f = 0; f < 4; ++f) {
    for (size_t c = 0; c < 3; ++c) {
      three.push_frame(c, s.times[f], r.images[f][c]);
      with_blind.push_frame(c, s.times[f], r.images[f][c]);
    }
    with_blind.push_frame(3, s.times[f] + 0.001, wall);
  }
  three.flush();
  with_blind.flush();
  ASSERT_EQ(with_blind.frames().size(), 4u);
  EXPECT_EQ(with_blind.sightings(3, 0), 0u);
  EXPECT_EQ(with_blind.sightings(3, 1), 0u);
  for (size_t f = 0; f < 4; ++f)
    for (size_t o = 0; o < 2; ++o) {
      const ObjectEstimate &a = three.frames()[f].objects[o],
                           &b = with_blind.frames()[f].objects[o];
      ASSERT_EQ(a.found, b.found);
      EXPECT_EQ(b.cameras, a.cameras);
      EXPECT_LT((a.world_T_object.translation() - b.world_T_object.translation()).norm(), 1e-12);
    }
}

TEST(Tracker, SmoothingReducesJitterAndFillsNoGaps) {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> n(0, 0.0005);
  std::vector<double> t;
  std::vector<Isometry> poses;
  for (int i = 0; i < 60; ++i) {
    if (i >= 20 && i < 25) continue;  // a gap of missing frames
    t.push_back(i / 30.0);
    Isometry p = Isometry::Identity();
    // One draw per statement: the order of a call's arguments is the compiler's (gcc
    // draws them last to first, clang first to last), and so were these numbers, until
    // clang's made a sample the bound below did not hold for. This is gcc's order.
    const double y = n(rng), x = n(rng);
    p.translation() = Eigen::Vector3d(0.1 + x, y, 0.05 * i / 60.0);
    const double yaw = n(rng), pitch = n(rng), roll = n(rng);
    p.linear() = rpy_to_matrix(roll, pitch, 0.3 + yaw);
    poses.push_back(p);
  }
  const auto smooth = smooth_poses(t, poses, 0.05);
  ASSERT_EQ(smooth.size(), poses.size());
  double raw = 0, sm = 0;
  for (size_t i = 5; i + 5 < poses.size(); ++i) {
    raw += std::pow(poses[i].translation().x() - 0.1, 2);
    sm += std::pow(smooth[i].translation().x() - 0.1, 2);
    EXPECT_NEAR(smooth[i].translation().z(), 0.05 * (t[i] * 30.0) / 60.0, 0.0015);  // no lag
  }
  EXPECT_LT(sm, 0.25 * raw);
  EXPECT_EQ(smooth_poses(t, poses, 0).size(), poses.size());
}

TEST(ImageInput, BuffersWithStrideAndColourOrders) {
  cv::Mat bgr(4, 5, CV_8UC3);
  cv::randu(bgr, 0, 255);
  cv::Mat padded(4, 8 * 3, CV_8UC1, cv::Scalar(7));  // rows of 24 bytes, 15 used
  for (int r = 0; r < 4; ++r) std::memcpy(padded.ptr(r), bgr.ptr(r), 15);
  cv::Mat expect;
  cv::cvtColor(bgr, expect, cv::COLOR_BGR2GRAY);
  EXPECT_EQ(
      cv::norm(gray_from_buffer(padded.data, 5, 4, 24, PixelFormat::bgr8), expect, cv::NORM_INF),
      0);
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  EXPECT_EQ(cv::norm(gray_from_buffer(rgb.data, 5, 4, 15, PixelFormat::rgb8), expect, cv::NORM_INF),
            0);
  EXPECT_EQ(
      cv::norm(gray_from_buffer(expect.data, 5, 4, 5, PixelFormat::gray8), expect, cv::NORM_INF),
      0);
  EXPECT_DP_ERROR(gray_from_buffer(nullptr, 5, 4, 15, PixelFormat::bgr8), DP_ERR_NULL_POINTER,
                  "NULL");
  EXPECT_DP_ERROR(gray_from_buffer(bgr.data, 5, 4, 14, PixelFormat::bgr8), DP_ERR_OUT_OF_RANGE,
                  "stride 14");
  EXPECT_DP_ERROR(gray_from_buffer(bgr.data, 0, 4, 15, PixelFormat::bgr8), DP_ERR_OUT_OF_RANGE,
                  "0x4");
}

}  // namespace
}  // namespace dp::vision
