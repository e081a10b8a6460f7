// Issue 13: the slips a user makes with a capture rig end with a specific status and a
// message naming the camera, file or object; a good recording still captures
// accurately; a camera that disagrees in a few frames is dropped there, not trusted.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "demoplan.h"
#include "io/pose_csv.hpp"
#include "small_recording.hpp"
#include "test_support.hpp"
#include "vision/capture.hpp"
#include "vision/rig.hpp"

namespace dp::vision {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

struct Outcome {
  dp_status status = DP_OK;
  std::string message;
  dp_tracker *tracker = nullptr;
  ~Outcome() { dp_tracker_destroy(tracker); }
};

// dp_capture of a rig and objects file written from JSON.
void capture(const json &rig, const json &objects, Outcome &out,
             const dp_tracker_def *def = nullptr, const std::string &tag = "case") {
  const std::string rig_path = test::write_json(tag + "_rig.json", rig);
  const std::string objects_path = test::write_json(tag + "_objects.json", objects);
  dp_tracker_destroy(out.tracker);  // an Outcome may be reused: free the last capture's
  out.tracker = nullptr;
  out.status = dp_capture(rig_path.c_str(), objects_path.c_str(), def, nullptr, nullptr, nullptr,
                          &out.tracker);
  out.message = out.status == DP_OK ? "" : dp_last_error();
}

bool has(const std::string &message, const std::string &text) {
  return message.find(text) != std::string::npos;
}

// The image files of camera c of the small recording, in name (= frame) order.
std::vector<fs::path> frames_of(size_t c) {
  std::vector<fs::path> files;
  for (const auto &e : fs::directory_iterator(
           test::small_recording().rig["cameras"][c]["images"].get<std::string>()))
    files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

// A copy of camera c's folder without frame `skip` (or with frame `skip` replaced by
// frame `with`).
std::string edited_folder(size_t c, const std::string &tag, size_t skip, long with = -1) {
  const fs::path dst = fs::path(test::small_recording().scratch) / tag;
  fs::create_directories(dst);
  const std::vector<fs::path> files = frames_of(c);
  for (size_t i = 0; i < files.size(); ++i) {
    if (i == skip && with < 0) continue;
    const fs::path from = i == skip ? files[static_cast<size_t>(with)] : files[i];
    fs::copy_file(from, dst / files[i].filename(), fs::copy_options::overwrite_existing);
  }
  return dst.string();
}

size_t frame_count() {
  size_t n = 0;
  for (const auto &e : fs::directory_iterator(
           test::small_recording().rig["cameras"][0]["images"].get<std::string>()))
    n += e.is_regular_file();
  return n;
}

dp_camera_report report(const Outcome &o, size_t c) {
  dp_camera_report r;
  EXPECT_EQ(dp_tracker_camera_report(o.tracker, c, &r), DP_OK) << dp_last_error();
  return r;
}

// Median position error (m) of the captured G_T_L against truth.csv, matched by time.
double median_error(const Outcome &o) {
  dp_demo *demo = nullptr;
  EXPECT_EQ(dp_tracker_demo(o.tracker, "L", "G", 0, &demo), DP_OK) << dp_last_error();
  const Demo truth = load_pose_csv(test::small_recording().dir + "/truth.csv");
  std::vector<double> err;
  for (size_t i = 0; i < dp_demo_count(demo); ++i) {
    double p[7], t;
    EXPECT_EQ(dp_demo_pose(demo, i, p, &t), DP_OK);
    for (size_t k = 0; k < truth.size(); ++k)
      if (std::abs(truth.times[k] - t) < 1e-6)
        err.push_back((pose_from7(p, "captured").translation() -
                       pose_from7(&truth.poses7[7 * k], "truth").translation())
                          .norm());
  }
  dp_demo_destroy(demo);
  EXPECT_GE(err.size(), truth.size() - 1);
  std::sort(err.begin(), err.end());
  return err.empty() ? HUGE_VAL : err[err.size() / 2];
}

TEST(CaptureChecks, AGoodRecordingPassesEveryGate) {
  const auto &r = test::small_recording();
  Outcome o;
  capture(r.rig, r.objects, o);
  ASSERT_EQ(o.status, DP_OK) << o.message;
  EXPECT_EQ(dp_tracker_check(o.tracker), DP_OK) << dp_last_error();
  EXPECT_EQ(dp_tracker_frame_count(o.tracker), frame_count());
  for (size_t c = 0; c < 3; ++c) {
    const dp_camera_report rep = report(o, c);
    EXPECT_EQ(rep.images, static_cast<int64_t>(frame_count()));
    EXPECT_EQ(rep.frames_without, 0);
    EXPECT_GT(rep.compared, 0);
    EXPECT_EQ(rep.disagreed, 0) << "camera " << c;
    EXPECT_EQ(rep.implausible_markers, 0);
  }
  EXPECT_LT(median_error(o), 0.001);
  uint64_t used = 0, dropped = 9;
  int32_t rejected = 9;
  ASSERT_EQ(dp_tracker_object_cameras(o.tracker, 0, 1, &used, &dropped, &rejected), DP_OK)
      << dp_last_error();
  EXPECT_EQ(used, 0b111u);  // G, seen by all three
  EXPECT_EQ(dropped, 0u);
  EXPECT_EQ(rejected, 0);
  EXPECT_EQ(dp_tracker_object_cameras(o.tracker, frame_count(), 0, nullptr, nullptr, nullptr),
            DP_ERR_OUT_OF_RANGE);
}

TEST(CaptureChecks, AnInvertedExtrinsicFailsNamingTheCameraAndTheCause) {
  const auto &r = test::small_recording();
  json rig = r.rig;
  double p[7], inv[7];
  test::rig_pose(rig, 1, p);
  pose_to7(pose_from7(p, "camera 1").inverse(), inv);
  test::set_rig_pose(rig, 1, inv);
  Outcome o;
  capture(rig, r.objects, o);
  EXPECT_EQ(o.status, DP_ERR_INCONSISTENT) << o.message;
  EXPECT_EQ(o.tracker, nullptr);
  EXPECT_TRUE(has(o.message, "camera 1 (") && has(o.message, "inverted")) << o.message;
  EXPECT_FALSE(has(o.message, "camera 0 (") || has(o.message, "camera 2 (")) << o.message;
}

TEST(CaptureChecks, AMovedCameraFailsWithThePoseTheOthersImply) {
  const auto &r = test::small_recording();
  json rig = r.rig;
  double p[7];
  test::rig_pose(rig, 2, p);
  p[0] += 0.03;  // 3 cm off
  test::set_rig_pose(rig, 2, p);
  Outcome o;
  capture(rig, r.objects, o);
  EXPECT_EQ(o.status, DP_ERR_INCONSISTENT) << o.message;
  EXPECT_TRUE(has(o.message, "camera 2 (") && has(o.message, "world_T_camera is wrong") &&
              has(o.message, "the other cameras put it at"))
      << o.message;
}

TEST(CaptureChecks, ACameraPositionInMillimetresIsNamed) {
  const auto &r = test::small_recording();
  json rig = r.rig;
  double p[7];
  test::rig_pose(rig, 0, p);
  for (int k = 0; k < 3; ++k) p[k] *= 1000;
  test::set_rig_pose(rig, 0, p);
  Outcome o;
  capture(rig, r.objects, o);
  EXPECT_EQ(o.status, DP_ERR_INCONSISTENT) << o.message;
  EXPECT_TRUE(has(o.message, "camera 0 (") && has(o.message, "1000 times") &&
              has(o.message, "in mm"))
      << o.message;
}

TEST(CaptureChecks, WrongIntrinsicsFailNamingTheCameraFile) {
  const auto &r = test::small_recording();
  Camera cam = load_camera(r.rig["cameras"][1]["calibration"].get<std::string>());
  cam.K(0, 0) *= 1.3;
  cam.K(1, 1) *= 1.3;
  const std::string wrong = r.scratch + "/wrong_intrinsics.yml";
  save_camera(cam, wrong);
  json rig = r.rig;
  rig["cameras"][1]["calibration"] = wrong;
  Outcome o;
  capture(rig, r.objects, o);
  EXPECT_EQ(o.status, DP_ERR_INCONSISTENT) << o.message;
  EXPECT_TRUE(has(o.message, "camera 1 (") && has(o.message, "wrong_intrinsics.yml") &&
              has(o.message, "intrinsics"))
      << o.message;
}

TEST(CaptureChecks, MarkerSidesInMillimetresInAMetreLayoutAreNamed) {
  const auto &r = test::small_recording();
  json objects = r.objects;
  for (auto &ob : objects["objects"])
    for (auto &m : ob["markers"]) {
      m["side"] = m["side"].get<double>() * 1000;
      for (auto &x : m["pose"]["xyz"]) x = x.get<double>() * 1000;
    }
  Outcome o;
  capture(r.rig, objects, o);
  EXPECT_EQ(o.status, DP_ERR_INCONSISTENT) << o.message;
  EXPECT_TRUE(has(o.message, "object 'L'") && has(o.message, "\"units\": \"mm\"")) << o.message;

  // The other way round: metre sides in a file that says mm.
  objects = r.objects;
  objects["units"] = "mm";
  capture(r.rig, objects, o, nullptr, "small");
  EXPECT_EQ(o.status, DP_ERR_INCONSISTENT) << o.message;
  EXPECT_TRUE(has(o.message, "object 'L'") && has(o.message, "too small")) << o.message;
}

TEST(CaptureChecks, ADroppedFrameWithoutTimestampsNamesThatCamera) {
  const auto &r = test::small_recording();
  json rig = r.rig;
  rig["cameras"][2]["images"] = edited_folder(2, "cam2_dropped", 5);
  Outcome o;
  capture(rig, r.objects, o);
  EXPECT_EQ(o.status, DP_ERR_BAD_TIMESTAMPS) << o.message;
  const std::string odd = o.message.substr(0, o.message.find("(the others"));
  EXPECT_TRUE(has(odd, "camera 2 (") && has(odd, "cam2_dropped") &&
              has(odd, std::to_string(frame_count() - 1) + " frames"))
      << o.message;
  EXPECT_FALSE(has(odd, "camera 0 (") || has(odd, "camera 1 (")) << o.message;
  EXPECT_TRUE(has(o.message, "timestamps")) << o.message;
}

// Times of frames 0..n-1 at the recording's rate, without frame `skip`.
std::string timestamps_file(const std::string &name, double fps, size_t n, long skip) {
  const std::string path = test::small_recording().scratch + "/" + name;
  std::ofstream f(path);
  f << "# seconds\n";
  for (size_t i = 0; i < n; ++i)
    if (static_cast<long>(i) != skip) f << static_cast<double>(i) / fps << "\n";
  return path;
}

TEST(CaptureChecks, WithTimestampsADroppedFrameIsPairedByTimeAndCounted) {
  const auto &r = test::small_recording();
  json rig = r.rig;
  const double fps = rig["cameras"][0]["fps"].get<double>();
  const size_t n = frame_count();
  rig["cameras"][2]["images"] = edited_folder(2, "cam2_dropped_timed", 5);
  for (size_t c = 0; c < 3; ++c)
    rig["cameras"][c]["timestamps"] =
        timestamps_file("times" + std::to_string(c) + ".txt", fps, n, c == 2 ? 5 : -1);
  Outcome o;
  capture(rig, r.objects, o);
  ASSERT_EQ(o.status, DP_OK) << o.message;
  EXPECT_EQ(dp_tracker_frame_count(o.tracker), n);
  EXPECT_EQ(report(o, 2).frames_without, 1);
  EXPECT_EQ(report(o, 2).disagreed, 0);
  EXPECT_EQ(report(o, 0).frames_without, 0);
  EXPECT_LT(median_error(o), 0.001);

  // A timestamps file that does not match its folder, or goes backwards.
  rig["cameras"][1]["timestamps"] = timestamps_file("short.txt", fps, n, 3);
  capture(rig, r.objects, o, nullptr, "short");
  EXPECT_EQ(o.status, DP_ERR_BAD_TIMESTAMPS) << o.message;
  EXPECT_TRUE(has(o.message, "camera 1 (") && has(o.message, std::to_string(n) + " frames") &&
              has(o.message, std::to_string(n - 1) + " times"))
      << o.message;
  std::ofstream(r.scratch + "/backwards.txt") << "0\n0.5\n0.4\n";
  rig["cameras"][1]["timestamps"] = r.scratch + "/backwards.txt";
  capture(rig, r.objects, o, nullptr, "backwards");
  EXPECT_EQ(o.status, DP_ERR_BAD_TIMESTAMPS) << o.message;
  EXPECT_TRUE(has(o.message, "backwards.txt' line 3") && has(o.message, "cameras[1]")) << o.message;
}

// Camera c's frames copied as NAME(i, file) into a new folder, without frame `skip`.
template <class Name>
std::string renamed_folder(size_t c, const std::string &tag, long skip, Name name) {
  const fs::path dst = fs::path(test::small_recording().scratch) / tag;
  fs::remove_all(dst);
  fs::create_directories(dst);
  const std::vector<fs::path> files = frames_of(c);
  for (size_t i = 0; i < files.size(); ++i)
    if (static_cast<long>(i) != skip) fs::copy_file(files[i], dst / name(i, files[i]));
  return dst.string();
}

// Issue 13: times from the images' names, as capture programs write them (a clock in
// ms here, camera 2 missing a frame): paired by time as with timestamps files.
TEST(CaptureChecks, TimesFromFileNamesPairADroppedFrame) {
  const auto &r = test::small_recording();
  json rig = r.rig;
  const double fps = rig["cameras"][0]["fps"].get<double>();
  const size_t n = frame_count();
  for (size_t c = 0; c < 3; ++c) {
    rig["cameras"][c]["images"] = renamed_folder(
        c, "cam" + std::to_string(c) + "_clock", c == 2 ? 5 : -1, [&](size_t i, const fs::path &f) {
          // e.g. cam0_1702890000125.jpg: a millisecond clock that starts far from 0.
          return "cam" + std::to_string(c) + "_" +
                 std::to_string(1702890000000LL + std::llround(1000.0 * i / fps)) +
                 f.extension().string();
        });
    rig["cameras"][c]["timestamps"] = {{"from", "file_names"}, {"unit", "ms"}};
  }
  Outcome o;
  capture(rig, r.objects, o);
  ASSERT_EQ(o.status, DP_OK) << o.message;
  EXPECT_EQ(dp_tracker_frame_count(o.tracker), n);
  EXPECT_EQ(report(o, 2).frames_without, 1);
  EXPECT_EQ(report(o, 0).frames_without, 0);
  EXPECT_EQ(report(o, 2).disagreed, 0);
  double t0 = 0, t1 = 0;
  dp_object_pose p;
  ASSERT_EQ(dp_tracker_object_pose(o.tracker, 0, 0, &t0, &p), DP_OK);
  ASSERT_EQ(dp_tracker_object_pose(o.tracker, 1, 0, &t1, &p), DP_OK);
  EXPECT_NEAR(t0, 1702890000.0, 1e-6);
  EXPECT_NEAR(t1 - t0, std::llround(1000.0 / fps) * 1e-3, 1e-6);

  // Names whose numbers are not zero-padded: name order is not time order.
  rig["cameras"][1]["images"] =
      renamed_folder(1, "cam1_unpadded", -1, [&](size_t i, const fs::path &f) {
        return "t_" + std::to_string(95 + i) + f.extension().string();
      });
  rig["cameras"][1]["timestamps"] = {{"from", "file_names"}};
  capture(rig, r.objects, o, nullptr, "unpadded");
  EXPECT_EQ(o.status, DP_ERR_BAD_TIMESTAMPS) << o.message;
  EXPECT_TRUE(has(o.message, "cameras[1]") && has(o.message, "then 't_95") &&
              has(o.message, "pad the numbers"))
      << o.message;
  // A name without a number; a unit, a source and an image folder that do not fit.
  rig["cameras"][1]["images"] =
      renamed_folder(1, "cam1_words", -1, [&](size_t i, const fs::path &f) {
        return std::string(i == 3 ? "frame" : "frame_") + (i == 3 ? "" : std::to_string(10 + i)) +
               f.extension().string();
      });
  capture(rig, r.objects, o, nullptr, "words");
  EXPECT_EQ(o.status, DP_ERR_PARSE) << o.message;
  EXPECT_TRUE(has(o.message, "'frame.") && has(o.message, "no number")) << o.message;
  rig["cameras"][1]["images"] = r.rig["cameras"][1]["images"];
  rig["cameras"][1]["timestamps"] = {{"from", "file_names"}, {"unit", "min"}};
  capture(rig, r.objects, o, nullptr, "unit");
  EXPECT_EQ(o.status, DP_ERR_UNKNOWN_NAME) << o.message;
  EXPECT_TRUE(has(o.message, "'min'")) << o.message;
  rig["cameras"][1]["timestamps"] = {{"from", "clock"}};
  capture(rig, r.objects, o, nullptr, "from");
  EXPECT_EQ(o.status, DP_ERR_UNKNOWN_NAME) << o.message;
  EXPECT_TRUE(has(o.message, "'clock'") && has(o.message, "file_names or video")) << o.message;
  rig["cameras"][1]["timestamps"] = {{"from", "video"}};
  capture(rig, r.objects, o, nullptr, "video_of_folder");
  EXPECT_EQ(o.status, DP_ERR_PARSE) << o.message;
  EXPECT_TRUE(has(o.message, "\"video\"")) << o.message;
}

// Issue 13: a video's own frame times ("timestamps": {"from": "video"}); here constant
// rate MJPEG files written from the recording's frames, so the times are index / fps
// and the capture is that of the image folders.
TEST(CaptureChecks, TimesFromVideoContainers) {
  const auto &r = test::small_recording();
  json rig = r.rig;
  const double fps = rig["cameras"][0]["fps"].get<double>();
  for (size_t c = 0; c < 3; ++c) {
    const std::vector<fs::path> files = frames_of(c);
    const std::string video = r.scratch + "/cam" + std::to_string(c) + ".avi";
    const cv::Mat first = cv::imread(files[0].string());
    cv::VideoWriter writer(video, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), fps, first.size());
    ASSERT_TRUE(writer.isOpened()) << video;
    for (const fs::path &f : files) writer.write(cv::imread(f.string()));
    writer.release();
    rig["cameras"][c].erase("images");
    rig["cameras"][c]["video"] = video;
    rig["cameras"][c]["timestamps"] = {{"from", "video"}};
  }
  Outcome o;
  capture(rig, r.objects, o, nullptr, "videos");
  ASSERT_EQ(o.status, DP_OK) << o.message;
  EXPECT_EQ(dp_tracker_frame_count(o.tracker), frame_count());
  double t = -1;
  dp_object_pose p;
  ASSERT_EQ(dp_tracker_object_pose(o.tracker, 3, 0, &t, &p), DP_OK);
  EXPECT_NEAR(t, 3 / fps, 1e-6);
  EXPECT_LT(median_error(o), 0.001);
}

TEST(CaptureChecks, AWrongFrameRateNamesThatCamera) {
  const auto &r = test::small_recording();
  json rig = r.rig;
  rig["cameras"][0]["fps"] = rig["cameras"][0]["fps"].get<double>() * 2;
  Outcome o;
  capture(rig, r.objects, o);
  EXPECT_EQ(o.status, DP_ERR_BAD_TIMESTAMPS) << o.message;
  const std::string odd = o.message.substr(0, o.message.find("(the others"));
  EXPECT_TRUE(has(odd, "camera 0 (") && has(o.message, "fps")) << o.message;
  EXPECT_FALSE(has(odd, "camera 1 (") || has(odd, "camera 2 (")) << o.message;
}

TEST(CaptureChecks, AHalfRateCameraOverTheSameSecondsPairsEveryOtherFrame) {
  const auto &r = test::small_recording();
  json rig = r.rig;
  const fs::path dst = fs::path(r.scratch) / "cam1_half";
  fs::create_directories(dst);
  const std::vector<fs::path> files = frames_of(1);
  size_t kept = 0;
  for (size_t i = 0; i < files.size(); i += 2, ++kept)
    fs::copy_file(files[i], dst / files[i].filename());
  // Odd counts: the halved camera lasts (n+1)/2 frames at half rate, within a frame.
  rig["cameras"][1]["images"] = dst.string();
  rig["cameras"][1]["fps"] = rig["cameras"][1]["fps"].get<double>() / 2;
  Outcome o;
  capture(rig, r.objects, o);
  ASSERT_EQ(o.status, DP_OK) << o.message;
  EXPECT_EQ(dp_tracker_frame_count(o.tracker), files.size());
  EXPECT_EQ(report(o, 1).images, static_cast<int64_t>(kept));
  EXPECT_EQ(report(o, 1).frames_without, static_cast<int64_t>(files.size() - kept));
  EXPECT_EQ(report(o, 1).disagreed, 0);
}

TEST(CaptureChecks, ObjectNamesAreCheckedBeforeAnyFrameIsOpened) {
  const auto &r = test::small_recording();
  json rig = r.rig;
  rig["cameras"][0]["images"] = r.scratch + "/no_such_folder";  // would be DP_ERR_IO
  dp_tracker_def def;
  dp_tracker_def_init(&def);
  def.moving = "X";
  def.fixed = "G";
  Outcome o;
  capture(rig, r.objects, o, &def);
  EXPECT_EQ(o.status, DP_ERR_UNKNOWN_NAME) << o.message;
  EXPECT_TRUE(has(o.message, "def->moving") && has(o.message, "'X'") && has(o.message, "L, G"))
      << o.message;
  def.moving = "G";
  capture(rig, r.objects, o, &def);
  EXPECT_EQ(o.status, DP_ERR_INVALID_ARGUMENT) << o.message;
  EXPECT_TRUE(has(o.message, "both 'G'")) << o.message;
  def.moving = "L";
  def.fixed = "Y";
  capture(rig, r.objects, o, &def);
  EXPECT_EQ(o.status, DP_ERR_UNKNOWN_NAME) << o.message;
  EXPECT_TRUE(has(o.message, "def->fixed") && has(o.message, "'Y'")) << o.message;
  // Known names: now the missing folder is found.
  def.fixed = "G";
  capture(rig, r.objects, o, &def);
  EXPECT_EQ(o.status, DP_ERR_IO) << o.message;
  EXPECT_TRUE(has(o.message, "no_such_folder")) << o.message;

  // dp_tracker_demo refuses the identity demonstration too.
  capture(r.rig, r.objects, o);
  ASSERT_EQ(o.status, DP_OK) << o.message;
  dp_demo *demo = reinterpret_cast<dp_demo *>(1);
  EXPECT_EQ(dp_tracker_demo(o.tracker, "G", "G", 0, &demo), DP_ERR_INVALID_ARGUMENT);
  EXPECT_EQ(demo, nullptr);
  EXPECT_TRUE(has(dp_last_error(), "both 'G'")) << dp_last_error();
}

TEST(CaptureChecks, GateFieldsAreValidatedAndOldDefsGetTheirDefaults) {
  const auto &r = test::small_recording();
  dp_tracker_def def;
  dp_tracker_def_init(&def);
  EXPECT_EQ(def.reprojection_gate_px, 4.0);
  EXPECT_EQ(def.max_marker_distance_m, 10.0);
  EXPECT_EQ(def.moving, nullptr);
  Outcome o;
  def.reprojection_gate_px = 0;
  capture(r.rig, r.objects, o, &def);
  EXPECT_EQ(o.status, DP_ERR_OUT_OF_RANGE);
  EXPECT_TRUE(has(o.message, "reprojection_gate_px")) << o.message;
  def.reprojection_gate_px = NAN;
  capture(r.rig, r.objects, o, &def);
  EXPECT_EQ(o.status, DP_ERR_NOT_FINITE) << o.message;
  dp_tracker_def_init(&def);
  def.max_marker_distance_m = 0.005;
  capture(r.rig, r.objects, o, &def);
  EXPECT_EQ(o.status, DP_ERR_OUT_OF_RANGE);
  EXPECT_TRUE(has(o.message, "max_marker_distance_m")) << o.message;

  // A caller built against the header before issue 13: its struct_size ends at
  // outlier_marker_px, and the gates take their defaults (an inverted camera fails).
  json rig = r.rig;
  double p[7], inv[7];
  test::rig_pose(rig, 1, p);
  pose_to7(pose_from7(p, "camera 1").inverse(), inv);
  test::set_rig_pose(rig, 1, inv);
  dp_tracker_def_init(&def);
  def.struct_size = offsetof(dp_tracker_def, reprojection_gate_px);
  def.reprojection_gate_px = 1e9;  // beyond the old struct: not read
  capture(rig, r.objects, o, &def, "v1");
  EXPECT_EQ(o.status, DP_ERR_INCONSISTENT) << o.message;
}

// The C++ pipeline, for the per-frame record of who was dropped.
std::unique_ptr<Tracker> run(const json &rig) {
  const std::string path = test::write_json("cpp_rig.json", rig);
  return run_capture(load_rig(path),
                     load_marker_layout(test::small_recording().dir + "/objects.json"), {});
}

TEST(CaptureChecks, ACameraOutOfStepInOneFrameIsDroppedThereAndReported) {
  const auto &r = test::small_recording();
  json rig = r.rig;
  // Camera 1's frame 4 is its frame 8: L has moved, G has not.
  rig["cameras"][1]["images"] = edited_folder(1, "cam1_swapped", 4, 8);
  const auto tracker = run(rig);
  const FrameResult &f = tracker->frames()[4];
  ASSERT_TRUE(f.objects[0].found);
  EXPECT_EQ(f.objects[0].cameras, 2);
  bool dropped = false;
  for (const CameraCheck &c : f.quality[0].checks)
    if (c.camera == 1) {
      dropped = c.dropped;
      EXPECT_GT(c.rms_px, 4.0);
    }
  EXPECT_TRUE(dropped);
  EXPECT_FALSE(f.quality[1].rejected);
  EXPECT_EQ(f.objects[1].cameras, 3);  // G agrees in every camera
  EXPECT_EQ(tracker->camera_stats(1).disagreed, 1u);
  EXPECT_EQ(tracker->camera_stats(0).disagreed, 0u);
  const Demo truth = load_pose_csv(r.dir + "/truth.csv");
  const Isometry G_T_L = f.objects[1].world_T_object.inverse() * f.objects[0].world_T_object;
  EXPECT_LT((G_T_L.translation() - pose_from7(&truth.poses7[7 * 4], "truth").translation()).norm(),
            0.001);

  // The same through the C API: the capture passes, frame 4 names who was left out.
  Outcome o;
  capture(rig, r.objects, o);
  ASSERT_EQ(o.status, DP_OK) << o.message;
  uint64_t used = 0, left_out = 0;
  int32_t rejected = 9;
  ASSERT_EQ(dp_tracker_object_cameras(o.tracker, 4, 0, &used, &left_out, &rejected), DP_OK)
      << dp_last_error();
  EXPECT_EQ(left_out, 0b010u);
  EXPECT_EQ(used & 0b010u, 0u);
  EXPECT_NE(used, 0u);
  EXPECT_EQ(rejected, 0);
  EXPECT_EQ(report(o, 1).disagreed, 1);
}

TEST(CaptureChecks, TwoCamerasThatDisagreeLeaveTheObjectMissing) {
  const auto &r = test::small_recording();
  json rig = r.rig;
  rig["cameras"] = json::array({rig["cameras"][0], rig["cameras"][1]});
  rig["cameras"][1]["images"] = edited_folder(1, "cam1_swapped2", 4, 8);
  const auto tracker = run(rig);
  const FrameResult &f = tracker->frames()[4];
  EXPECT_FALSE(f.objects[0].found);  // nobody can tell which camera is right
  EXPECT_TRUE(f.quality[0].rejected);
  EXPECT_TRUE(f.objects[1].found);
  EXPECT_TRUE(tracker->frames()[3].objects[0].found);
  const RelativePoses rel = tracker->relative_poses("L", "G");
  EXPECT_EQ(rel.missing, 1u);

  Outcome o;
  capture(rig, r.objects, o);
  ASSERT_EQ(o.status, DP_OK) << o.message;
  uint64_t used = 9, dropped = 0;
  int32_t rejected = 0;
  ASSERT_EQ(dp_tracker_object_cameras(o.tracker, 4, 0, &used, &dropped, &rejected), DP_OK)
      << dp_last_error();
  EXPECT_EQ(rejected, 1);
  EXPECT_EQ(used, 0u);
  EXPECT_EQ(dropped, 0b11u);
}

TEST(CaptureChecks, PushedFramesOfADisagreeingPairAreRejectedAndTheVerdictSaysWhy) {
  const auto &r = test::small_recording();
  json rig = r.rig;
  rig["cameras"] = json::array({rig["cameras"][0], rig["cameras"][1]});
  double p[7], inv[7];
  test::rig_pose(rig, 1, p);
  pose_to7(pose_from7(p, "camera 1").inverse(), inv);
  test::set_rig_pose(rig, 1, inv);
  const std::vector<RigCamera> cams = load_rig(test::write_json("pair_rig.json", rig));
  Tracker t({cams[0].camera, cams[1].camera}, load_marker_layout(r.dir + "/objects.json"));
  std::vector<fs::path> files[2];
  for (size_t c = 0; c < 2; ++c) {
    for (const auto &e : fs::directory_iterator(cams[c].images)) files[c].push_back(e.path());
    std::sort(files[c].begin(), files[c].end());
  }
  for (size_t k = 0; k < files[0].size(); ++k)
    for (size_t c = 0; c < 2; ++c)
      t.push_image_file(c, static_cast<double>(k) / cams[c].fps, files[c][k].string());
  t.flush();
  // G is seen by both cameras in every frame, so it is rejected in every frame.
  EXPECT_DP_ERROR(t.demo("L", "G"), DP_ERR_TOO_FEW_POSES, "rejected by the consistency gate in");
  EXPECT_DP_ERROR(t.check_consistency(), DP_ERR_INCONSISTENT, "inverted");
  EXPECT_DP_ERROR(t.check_consistency(), DP_ERR_INCONSISTENT, "camera 1 (");
}

}  // namespace
}  // namespace dp::vision
