// The C entry points of the vision module, as a C caller sees them: statuses, buffers,
// and the same poses as the C++ tracker, from pushed images and from a rig file.
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <cstring>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "demoplan.h"
#include "synthetic_frames.hpp"
#include "test_support.hpp"
#include "vision/tracker.hpp"

namespace dp::vision {
namespace {

using nlohmann::json;

// The scenario's cameras and layout as the files a user would write.
struct Files {
  std::vector<std::string> cameras;
  std::vector<double> poses7;
  std::string objects;
};

Files write_files(const render::Scenario &s, const std::string &tag) {
  Files f;
  for (size_t c = 0; c < s.cameras.size(); ++c) {
    f.cameras.push_back(test::temp_path(tag + "_cam" + std::to_string(c) + ".yml"));
    save_camera(s.cameras[c], f.cameras.back());
    double p[7];
    pose_to7(s.cameras[c].world_T_camera, p);
    f.poses7.insert(f.poses7.end(), p, p + 7);
  }
  json objects = json::array();
  for (const MarkerObject &o : s.layout.objects) {
    json markers = json::array();
    for (const Marker &m : o.markers) {
      double p[7];
      pose_to7(m.object_T_marker, p);
      markers.push_back(
          {{"id", m.id},
           {"side", m.side},
           {"pose", {{"xyz", {p[0], p[1], p[2]}}, {"quat_wxyz", {p[3], p[4], p[5], p[6]}}}}});
    }
    objects.push_back({{"name", o.name}, {"markers", markers}});
  }
  f.objects = test::write_temp(
      tag + "_objects.json",
      json({{"dictionary", s.layout.dictionaries[0].name}, {"objects", objects}}).dump(1));
  return f;
}

dp_image image_of(const cv::Mat &gray) {
  return dp_image{gray.data, gray.cols, gray.rows, gray.step[0], DP_PIXEL_GRAY8};
}

std::vector<const char *> c_strings(const std::vector<std::string> &v) {
  std::vector<const char *> out;
  for (const auto &s : v) out.push_back(s.c_str());
  return out;
}

TEST(CapiVision, DetectsMarkersInAFileWithTheBufferRule) {
  DP_SHARED_FILE(path, "markers/opencv_contrib_4.6.0/singlemarkersoriginal.jpg");
  dp_detect_def def;
  dp_detect_def_init(&def);
  size_t n = 0;
  ASSERT_EQ(dp_detect_markers_file(path.c_str(), &def, nullptr, 0, &n), DP_OK) << dp_last_error();
  EXPECT_EQ(n, 6u);
  std::vector<dp_marker> m(3);
  EXPECT_EQ(dp_detect_markers_file(path.c_str(), &def, m.data(), m.size(), &n),
            DP_ERR_BUFFER_TOO_SMALL);
  EXPECT_EQ(n, 6u);
  m.resize(n);
  ASSERT_EQ(dp_detect_markers_file(path.c_str(), &def, m.data(), m.size(), &n), DP_OK);
  std::vector<int> ids;
  for (const auto &x : m) {
    ids.push_back(x.id);
    EXPECT_EQ(x.has_pose, 0);
  }
  std::sort(ids.begin(), ids.end());
  EXPECT_EQ(ids, (std::vector<int>{23, 40, 62, 98, 124, 203}));

  def.dictionary = "DICT_7X7_9999";
  EXPECT_EQ(dp_detect_markers_file(path.c_str(), &def, nullptr, 0, &n), DP_ERR_UNKNOWN_NAME);
  EXPECT_NE(std::string(dp_last_error()).find("DICT_7X7_9999"), std::string::npos);
  dp_detect_def_init(&def);
  def.refinement = 17;
  EXPECT_EQ(dp_detect_markers_file(path.c_str(), &def, nullptr, 0, &n), DP_ERR_UNKNOWN_NAME);
  EXPECT_EQ(dp_detect_markers_file("/nonexistent.png", nullptr, nullptr, 0, &n), DP_ERR_IO);
  EXPECT_EQ(dp_detect_markers_file(path.c_str(), nullptr, nullptr, 0, nullptr),
            DP_ERR_NULL_POINTER);
  // A calibration of another size.
  DP_SHARED_FILE(calib, "markers/opencv_contrib_4.6.0/tutorial_camera_charuco.yml");
  dp_detect_def_init(&def);
  def.camera_file = calib.c_str();
  const cv::Mat img = cv::imread(path, cv::IMREAD_GRAYSCALE);
  if (img.size() != cv::Size(640, 480)) {
    EXPECT_EQ(dp_detect_markers_file(path.c_str(), &def, nullptr, 0, &n), DP_ERR_INVALID_ARGUMENT);
    EXPECT_NE(std::string(dp_last_error()).find("640x480"), std::string::npos) << dp_last_error();
  }
}

// Issue 13: dp_detect_markers_ex says which detector found each marker and, for the
// AprilTag library, how sure its decode was; DP_DETECTOR_* chooses the detector.
TEST(CapiVision, DetectorChoiceAndQuality) {
  DP_SHARED_FILE(tags, "markers/apriltag/34085369442_304b6bafd9_c.jpg");
  DP_SHARED_FILE(aruco, "markers/opencv_contrib_4.6.0/singlemarkersoriginal.jpg");
  dp_detect_def def;
  dp_detect_def_init(&def);
  EXPECT_EQ(def.detector, DP_DETECTOR_AUTO);
  def.dictionary = "tag36h11";
  size_t n = 0;
  ASSERT_EQ(dp_detect_markers_ex(nullptr, tags.c_str(), &def, nullptr, nullptr, 0, &n), DP_OK)
      << dp_last_error();
  EXPECT_EQ(n, 25u);  // the reference's 25 tags
  std::vector<dp_marker> m(n);
  std::vector<dp_marker_quality> q(n);
  ASSERT_EQ(dp_detect_markers_ex(nullptr, tags.c_str(), &def, m.data(), q.data(), n, &n), DP_OK);
  for (const dp_marker_quality &x : q) {
    EXPECT_EQ(x.detector, DP_DETECTOR_APRILTAG);
    EXPECT_GE(x.hamming, 0);
    EXPECT_LE(x.hamming, 2);
    EXPECT_GT(x.decision_margin, 0);
  }
  // The same as dp_detect_markers_file, and the quality is optional.
  std::vector<dp_marker> plain(n);
  ASSERT_EQ(dp_detect_markers_file(tags.c_str(), &def, plain.data(), n, &n), DP_OK);
  EXPECT_EQ(std::memcmp(plain.data(), m.data(), n * sizeof(dp_marker)), 0);
  ASSERT_EQ(dp_detect_markers_ex(nullptr, tags.c_str(), &def, m.data(), nullptr, n, &n), DP_OK);
  // OpenCV's search on the same photo: fewer tags, no library quality.
  def.detector = DP_DETECTOR_OPENCV;
  size_t with_opencv = 0;
  ASSERT_EQ(dp_detect_markers_ex(nullptr, tags.c_str(), &def, nullptr, nullptr, 0, &with_opencv),
            DP_OK);
  EXPECT_LT(with_opencv, n);
  ASSERT_GT(with_opencv, 0u);
  ASSERT_EQ(dp_detect_markers_ex(nullptr, tags.c_str(), &def, m.data(), q.data(), n, &with_opencv),
            DP_OK);
  EXPECT_EQ(q[0].detector, DP_DETECTOR_OPENCV);
  EXPECT_EQ(q[0].hamming, -1);
  EXPECT_EQ(q[0].decision_margin, -1);
  // The library only for its families and refinements; a bad detector; image xor path.
  def.detector = DP_DETECTOR_APRILTAG;
  def.dictionary = "DICT_6X6_250";
  EXPECT_EQ(dp_detect_markers_ex(nullptr, aruco.c_str(), &def, nullptr, nullptr, 0, &n),
            DP_ERR_INVALID_ARGUMENT);
  EXPECT_NE(std::string(dp_last_error()).find("DICT_6X6_250"), std::string::npos)
      << dp_last_error();
  def.dictionary = "tag36h11";
  def.refinement = DP_CORNERS_SUBPIX;
  EXPECT_EQ(dp_detect_markers_ex(nullptr, tags.c_str(), &def, nullptr, nullptr, 0, &n),
            DP_ERR_INVALID_ARGUMENT);
  def.refinement = DP_CORNERS_EDGES;
  def.detector = 9;
  EXPECT_EQ(dp_detect_markers_ex(nullptr, tags.c_str(), &def, nullptr, nullptr, 0, &n),
            DP_ERR_UNKNOWN_NAME);
  EXPECT_NE(std::string(dp_last_error()).find("def->detector"), std::string::npos)
      << dp_last_error();
  dp_detect_def_init(&def);
  EXPECT_EQ(dp_detect_markers_ex(nullptr, tags.c_str(), &def, nullptr, nullptr, 0, nullptr),
            DP_ERR_NULL_POINTER);
  EXPECT_EQ(dp_detect_markers_ex(nullptr, "/nonexistent.png", &def, nullptr, nullptr, 0, &n),
            DP_ERR_IO);
  EXPECT_NE(std::string(dp_last_error()).find("/nonexistent.png"), std::string::npos)
      << dp_last_error();
  def.struct_size = 3;
  EXPECT_EQ(dp_detect_markers_ex(nullptr, tags.c_str(), &def, nullptr, nullptr, 0, &n),
            DP_ERR_BAD_STRUCT_SIZE);
  dp_detect_def_init(&def);
  def.time_limit_s = NAN;
  EXPECT_EQ(dp_detect_markers_ex(nullptr, tags.c_str(), &def, nullptr, nullptr, 0, &n),
            DP_ERR_NOT_FINITE);
  dp_detect_def_init(&def);
  EXPECT_EQ(dp_detect_markers_ex(nullptr, nullptr, &def, nullptr, nullptr, 0, &n),
            DP_ERR_INVALID_ARGUMENT);
  const uint8_t pixels[64] = {0};
  const dp_image img{pixels, 8, 8, 8, DP_PIXEL_GRAY8};
  EXPECT_EQ(dp_detect_markers_ex(&img, tags.c_str(), &def, nullptr, nullptr, 0, &n),
            DP_ERR_INVALID_ARGUMENT);
  ASSERT_EQ(dp_detect_markers_ex(&img, nullptr, &def, nullptr, nullptr, 0, &n), DP_OK);
  EXPECT_EQ(n, 0u);
  // A def from before the field: the library where it can (the default).
  def.dictionary = "tag36h11";
  def.struct_size = static_cast<uint32_t>(offsetof(dp_detect_def, detector));
  def.detector = 9;
  ASSERT_EQ(dp_detect_markers_ex(nullptr, tags.c_str(), &def, nullptr, nullptr, 0, &n), DP_OK);
  EXPECT_EQ(n, 25u);
}

TEST(CapiVision, MarkerPosesNeedACameraAndASide) {
  DP_SHARED_FILE(path, "markers/opencv_contrib_4.6.0/img_01.jpg");
  DP_SHARED_FILE(calib, "markers/opencv_contrib_4.6.0/tutorial_camera_charuco.yml");
  dp_detect_def def;
  dp_detect_def_init(&def);
  def.camera_file = calib.c_str();
  def.marker_side = 0.02;
  std::vector<dp_marker> m(64);
  size_t n = 0;
  ASSERT_EQ(dp_detect_markers_file(path.c_str(), &def, m.data(), m.size(), &n), DP_OK)
      << dp_last_error();
  ASSERT_GE(n, 10u);
  for (size_t i = 0; i < n; ++i) {
    EXPECT_EQ(m[i].has_pose, 1);
    EXPECT_GT(m[i].pose[2], 0.1);  // in front of the camera
    EXPECT_LT(m[i].rms_px, 1.5);
    EXPECT_GE(m[i].alternative_rms_px, m[i].rms_px);
  }
  def.marker_side = -1;
  EXPECT_EQ(dp_detect_markers_file(path.c_str(), &def, m.data(), m.size(), &n),
            DP_ERR_OUT_OF_RANGE);
}

TEST(CapiVision, TrackerMatchesTheCppTrackerAndBuildsADemo) {
  const auto &r = test::insertion_frames();
  const auto &s = r.scenario;
  const Files files = write_files(s, "push");
  const auto names = c_strings(files.cameras);
  dp_tracker *t = nullptr;
  ASSERT_EQ(dp_tracker_create(names.data(), files.poses7.data(), names.size(),
                              files.objects.c_str(), nullptr, &t),
            DP_OK)
      << dp_last_error();
  Tracker cpp(s.cameras, s.layout);
  const size_t frames = 4;
  for (size_t f = 0; f < frames; ++f)
    for (size_t c = 0; c < 3; ++c) {
      const dp_image img = image_of(r.images[f][c]);
      ASSERT_EQ(dp_tracker_push_frame(t, static_cast<uint32_t>(c), s.times[f], &img), DP_OK)
          << dp_last_error();
      cpp.push_frame(c, s.times[f], r.images[f][c]);
    }
  ASSERT_EQ(dp_tracker_flush(t), DP_OK);
  cpp.flush();
  EXPECT_EQ(dp_tracker_camera_count(t), 3u);
  ASSERT_EQ(dp_tracker_object_count(t), 2u);
  EXPECT_STREQ(dp_tracker_object_name(t, 1), "G");
  EXPECT_EQ(dp_tracker_object_name(t, 2), nullptr);
  ASSERT_EQ(dp_tracker_frame_count(t), frames);
  for (size_t f = 0; f < frames; ++f)
    for (size_t o = 0; o < 2; ++o) {
      dp_object_pose p;
      double time = -1;
      ASSERT_EQ(dp_tracker_object_pose(t, f, o, &time, &p), DP_OK);
      EXPECT_DOUBLE_EQ(time, s.times[f]);
      ASSERT_EQ(p.found, 1);
      const Isometry a = pose_from7(p.pose, "pose");
      // The files round-trip the calibration exactly, so the poses agree closely.
      EXPECT_LT((a.translation() - cpp.frames()[f].objects[o].world_T_object.translation()).norm(),
                1e-9);
      EXPECT_GT(p.confidence, 0.5);
    }
  dp_object_pose p;
  EXPECT_EQ(dp_tracker_object_pose(t, frames, 0, nullptr, &p), DP_ERR_OUT_OF_RANGE);
  size_t seen = 0;
  ASSERT_EQ(dp_tracker_sightings(t, 0, 1, &seen), DP_OK);
  EXPECT_EQ(seen, frames);

  // Bad images leave the tracker usable.
  const cv::Mat small(100, 100, CV_8UC1, cv::Scalar(0));
  dp_image bad = image_of(small);
  EXPECT_EQ(dp_tracker_push_frame(t, 0, 1.0, &bad), DP_ERR_INVALID_ARGUMENT);
  bad.format = 42;
  EXPECT_EQ(dp_tracker_push_frame(t, 0, 1.0, &bad), DP_ERR_UNKNOWN_NAME);
  EXPECT_EQ(dp_tracker_push_frame(t, 9, 1.0, &bad),
            DP_ERR_UNKNOWN_NAME);  // format is checked first
  EXPECT_EQ(dp_tracker_push_file(t, 0, 1.0, "/nonexistent.png"), DP_ERR_IO);
  EXPECT_EQ(dp_tracker_frame_count(t), frames);

  dp_demo *demo = nullptr;
  ASSERT_EQ(dp_tracker_demo(t, "L", "G", 0.0, &demo), DP_OK) << dp_last_error();
  EXPECT_EQ(dp_demo_count(demo), frames);
  dp_demo_destroy(demo);
  EXPECT_EQ(dp_tracker_demo(t, "L", "nope", 0.0, &demo), DP_ERR_UNKNOWN_NAME);
  EXPECT_EQ(demo, nullptr);
  dp_tracker_destroy(t);
  dp_tracker_destroy(nullptr);
}

TEST(CapiVision, CreateRejectsBadRigs) {
  render::ScenarioOptions o;
  o.frames = 2;
  const Files files = write_files(render::insertion_scenario(o), "bad");
  const auto names = c_strings(files.cameras);
  dp_tracker *t = reinterpret_cast<dp_tracker *>(1);
  EXPECT_EQ(dp_tracker_create(names.data(), nullptr, 3, files.objects.c_str(), nullptr, &t),
            DP_ERR_NULL_POINTER);
  EXPECT_EQ(t, nullptr);
  EXPECT_EQ(
      dp_tracker_create(names.data(), files.poses7.data(), 0, files.objects.c_str(), nullptr, &t),
      DP_ERR_OUT_OF_RANGE);
  std::vector<double> nan = files.poses7;
  nan[9] = NAN;
  EXPECT_EQ(dp_tracker_create(names.data(), nan.data(), 3, files.objects.c_str(), nullptr, &t),
            DP_ERR_NOT_FINITE);
  EXPECT_NE(std::string(dp_last_error()).find("world_T_cameras7[1]"), std::string::npos)
      << dp_last_error();
  const std::string corrupt = test::write_temp("corrupt_cam.yml", "camera_matrix: [");
  std::vector<const char *> with_corrupt = names;
  with_corrupt[2] = corrupt.c_str();
  EXPECT_EQ(dp_tracker_create(with_corrupt.data(), files.poses7.data(), 3, files.objects.c_str(),
                              nullptr, &t),
            DP_ERR_PARSE);
  dp_tracker_def def;
  dp_tracker_def_init(&def);
  def.huber_px = 0;
  EXPECT_EQ(
      dp_tracker_create(names.data(), files.poses7.data(), 3, files.objects.c_str(), &def, &t),
      DP_ERR_OUT_OF_RANGE);
  def.struct_size = 3;
  EXPECT_EQ(
      dp_tracker_create(names.data(), files.poses7.data(), 3, files.objects.c_str(), &def, &t),
      DP_ERR_BAD_STRUCT_SIZE);
}

int stop_after_two(void *user) { return ++*static_cast<int *>(user) > 2; }

TEST(CapiVision, CaptureRunsARigOfImageFolders) {
  const auto &r = test::insertion_frames();
  const auto &s = r.scenario;
  const Files files = write_files(s, "rig");
  json cams = json::array();
  const size_t frames = 4;
  for (size_t c = 0; c < 3; ++c) {
    const std::string dir = test::temp_path("rig_images_" + std::to_string(c));
    std::filesystem::create_directories(dir);
    for (size_t f = 0; f < frames; ++f)
      cv::imwrite(dir + "/frame_" + std::to_string(1000 + f) + ".png", r.images[f][c]);
    cams.push_back(
        {{"calibration", files.cameras[c]},
         {"world_T_camera",
          {{"xyz", {files.poses7[7 * c], files.poses7[7 * c + 1], files.poses7[7 * c + 2]}},
           {"quat_wxyz",
            {files.poses7[7 * c + 3], files.poses7[7 * c + 4], files.poses7[7 * c + 5],
             files.poses7[7 * c + 6]}}}},
         {"images", dir},
         {"fps", 30}});
  }
  const std::string rig = test::write_temp("rig.json", json({{"cameras", cams}}).dump(1));
  dp_tracker *t = nullptr;
  ASSERT_EQ(dp_capture(rig.c_str(), files.objects.c_str(), nullptr, nullptr, nullptr, nullptr, &t),
            DP_OK)
      << dp_last_error();
  ASSERT_EQ(dp_tracker_frame_count(t), frames);
  dp_demo *demo = nullptr;
  ASSERT_EQ(dp_tracker_demo(t, "L", "G", 0.0, &demo), DP_OK) << dp_last_error();
  for (size_t f = 0; f < frames; ++f) {
    double pose[7], time;
    ASSERT_EQ(dp_demo_pose(demo, f, pose, &time), DP_OK);
    EXPECT_NEAR(time, static_cast<double>(f) / 30.0, 1e-12);
    EXPECT_LT((pose_from7(pose, "pose").translation() - s.truth_G_T_L(f).translation()).norm(),
              0.001);
  }
  dp_demo_destroy(demo);
  dp_tracker_destroy(t);

  int polls = 0;
  EXPECT_EQ(
      dp_capture(rig.c_str(), files.objects.c_str(), nullptr, nullptr, stop_after_two, &polls, &t),
      DP_ERR_CANCELLED);
  EXPECT_EQ(t, nullptr);
  const std::string no_images = test::write_temp(
      "rig_bad.json",
      R"({"cameras": [{"calibration": "x.yml", "world_T_camera": {"xyz": [0,0,0]}}]})");
  EXPECT_EQ(
      dp_capture(no_images.c_str(), files.objects.c_str(), nullptr, nullptr, nullptr, nullptr, &t),
      DP_ERR_IO);
}

}  // namespace
}  // namespace dp::vision
