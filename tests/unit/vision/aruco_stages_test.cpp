// vision/aruco_stages.hpp against OpenCV 4.6's cv::aruco::detectMarkers: the same ids
// and corners bit for bit on the shared real photos, rendered frames, noise and
// a textured image of many small squares, for every refinement it replaces; the stages
// stop when asked, and a detection abandoned on its worker ends (core/worker.hpp).
#include "vision/aruco_stages.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cstring>
#include <opencv2/aruco.hpp>

#include "core/worker.hpp"
#include "test_support.hpp"
#include "vision/detector.hpp"
#include "vision/image_input.hpp"

namespace dp::vision {
namespace {

const std::string kContrib = "markers/opencv_contrib_4.6.0/";

// The fuzz finding of issue 15 (branch issue15b, tests/fuzz/findings/
// image_opencv_detect_85s_at_1024px): its 50-byte pixel pattern repeated over rows of
// side + 7 bytes, a texture of small squares (5*10^3 candidates at 512 px, 2*10^4 at
// 1024 px, where OpenCV's detectMarkers took 85 s).
cv::Mat textured_squares(int side) {
  static const unsigned char pattern[50] = {
      0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0x29, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff,
      0xff, 0x69, 0x4d, 0x72, 0x97, 0xbc, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,
      0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x73, 0x73, 0x73, 0x73, 0x73, 0x73, 0x73,
      0x73, 0x73, 0x73, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xff, 0xff};
  const size_t stride = static_cast<size_t>(side) + 7;
  cv::Mat m(side, side, CV_8UC1);
  for (int y = 0; y < side; ++y)
    for (int x = 0; x < side; ++x)
      m.at<uint8_t>(y, x) = pattern[(static_cast<size_t>(y) * stride + x) % 50];
  return m;
}

cv::Mat noise(int side) {
  cv::Mat m(side, side, CV_8UC1);
  cv::RNG rng(static_cast<uint64_t>(side));
  rng.fill(m, cv::RNG::UNIFORM, 0, 256);
  return m;
}

// The detector's parameters (detector.cpp make_params) for one OpenCV refinement.
cv::Ptr<cv::aruco::DetectorParameters> params(int method) {
  auto p = cv::aruco::DetectorParameters::create();
  p->cornerRefinementMethod = method;
  p->cornerRefinementMinAccuracy = 0.01;
  return p;
}

// Same ids, same order, same corners to the last bit; returns the markers found.
size_t expect_same_as_opencv(const cv::Mat &gray, const cv::Ptr<cv::aruco::Dictionary> &dict,
                             int method, const std::string &what) {
  std::vector<std::vector<cv::Point2f>> corners;
  std::vector<int> ids;
  cv::aruco::detectMarkers(gray, dict, corners, ids, params(method));
  const ArucoDetections mine = detect_aruco(gray, dict, *params(method));
  EXPECT_EQ(mine.ids, ids) << what << ", refinement " << method;
  EXPECT_EQ(mine.corners.size(), corners.size()) << what;
  for (size_t i = 0; i < std::min(corners.size(), mine.corners.size()); ++i) {
    EXPECT_EQ(mine.corners[i].size(), 4u);
    EXPECT_EQ(std::memcmp(mine.corners[i].data(), corners[i].data(), 4 * sizeof(cv::Point2f)), 0)
        << what << ", refinement " << method << ", marker " << i << " (id " << ids[i] << "): ("
        << mine.corners[i][0].x << ", " << mine.corners[i][0].y << ") against OpenCV's ("
        << corners[i][0].x << ", " << corners[i][0].y << ")";
  }
  return ids.size();
}

TEST(ArucoStages, SameMarkersAsOpenCVOnTheRealPhotos) {
  DP_SHARED_FILE(custom, kContrib + "tutorial_dict.yml");
  const cv::Ptr<cv::aruco::Dictionary> d6 =
      cv::aruco::getPredefinedDictionary(cv::aruco::DICT_6X6_250);
  const cv::Ptr<cv::aruco::Dictionary> tutorial = dictionary_from_file(custom).dict;
  const cv::Ptr<cv::aruco::Dictionary> april =
      cv::aruco::getPredefinedDictionary(cv::aruco::DICT_APRILTAG_36h11);
  const std::vector<std::pair<std::string, cv::Ptr<cv::aruco::Dictionary>>> photos = {
      {kContrib + "singlemarkersoriginal.jpg", d6},
      {kContrib + "gboriginal.png", tutorial},
      {kContrib + "choriginal.jpg", d6},
      {kContrib + "chocclusion_original.jpg", d6},
      {kContrib + "diamondmarkers.png", tutorial},
      {kContrib + "img_00.jpg", d6},
      {kContrib + "img_02.jpg", d6},
      {kContrib + "img_03.jpg", d6},
      {kContrib + "board.jpg", d6},
      {kContrib + "charucoboard.jpg", d6},
      {"markers/apriltag/33369213973_9d9bb4cc96_c.jpg", april},
      {"markers/apriltag/34085369442_304b6bafd9_c.jpg", april},
      {"markers/apriltag/34139872896_defdb2f8d9_c.jpg", april}};
  size_t markers = 0;
  for (const auto &[relative, dict] : photos) {
    DP_SHARED_FILE(path, relative);
    const cv::Mat gray = load_gray_image(path);
    for (int method : {cv::aruco::CORNER_REFINE_NONE, cv::aruco::CORNER_REFINE_SUBPIX,
                       cv::aruco::CORNER_REFINE_CONTOUR})
      markers += expect_same_as_opencv(gray, dict, method, relative);
  }
  // 6 + 35 + 17 + 13 + 10 + 17 + 16 + 17 + 35 + 17 + 11 + 4 + 7 markers, three times.
  EXPECT_EQ(markers, 3u * 205);
}

TEST(ArucoStages, SameMarkersAsOpenCVOnRenderedFrames) {
  // The example recording (examples/recordings/l_insertion): rendered frames of two
  // cameras with noise, blur and the occluding hand.
  const cv::Ptr<cv::aruco::Dictionary> d5 =
      cv::aruco::getPredefinedDictionary(cv::aruco::DICT_5X5_100);
  size_t markers = 0;
  for (const char *camera : {"camera0", "camera1"})
    for (const char *frame :
         {"frame_0002.jpg", "frame_0039.jpg", "frame_0056.jpg", "frame_0080.jpg"}) {
      const std::string path = std::string(DEMOPLAN_SOURCE_DIR) +
                               "/examples/recordings/l_insertion/" + camera + "/" + frame;
      const cv::Mat gray = load_gray_image(path);
      for (int method : {cv::aruco::CORNER_REFINE_NONE, cv::aruco::CORNER_REFINE_SUBPIX,
                         cv::aruco::CORNER_REFINE_CONTOUR})
        markers += expect_same_as_opencv(gray, d5, method, path);
    }
  EXPECT_GT(markers, 50u);
}

TEST(ArucoStages, SameResultAsOpenCVOnNoiseAndTexture) {
  const cv::Ptr<cv::aruco::Dictionary> d6 =
      cv::aruco::getPredefinedDictionary(cv::aruco::DICT_6X6_250);
  const cv::Ptr<cv::aruco::Dictionary> april =
      cv::aruco::getPredefinedDictionary(cv::aruco::DICT_APRILTAG_36h11);
  for (int method : {cv::aruco::CORNER_REFINE_NONE, cv::aruco::CORNER_REFINE_CONTOUR}) {
    expect_same_as_opencv(noise(256), d6, method, "noise");
    // 256 px: OpenCV itself takes a fraction of a second here (minutes at 1024).
    expect_same_as_opencv(textured_squares(256), april, method, "textured squares");
  }
}

TEST(ArucoStages, StopsWhenAsked) {
  const cv::Ptr<cv::aruco::Dictionary> april =
      cv::aruco::getPredefinedDictionary(cv::aruco::DICT_APRILTAG_36h11);
  const cv::Mat texture = textured_squares(512);
  for (int method : {cv::aruco::CORNER_REFINE_NONE, cv::aruco::CORNER_REFINE_APRILTAG}) {
    // The candidate stages ask thousands of times on this image (its contours and
    // candidates): a stop from the 20th question on ends them. The AprilTag search is
    // one OpenCV call, asked before and after it: a stop from the 2nd question ends it
    // there.
    const int at = method == cv::aruco::CORNER_REFINE_APRILTAG ? 2 : 20;
    std::atomic<int> asked{0};
    const DetectionStop stop = [&asked, at] { return ++asked >= at; };
    try {
      detect_aruco(texture, april, *params(method), stop);
      ADD_FAILURE() << "refinement " << method << ": not stopped (asked " << asked << " times)";
    } catch (const Error &e) {
      EXPECT_EQ(e.status(), DP_ERR_CANCELLED);
      EXPECT_NE(std::string(e.what()).find("abandoned"), std::string::npos);
    }
    if (method == cv::aruco::CORNER_REFINE_APRILTAG)
      EXPECT_EQ(asked, 2);
    else
      EXPECT_GE(asked, 20);
  }
  // The tracker's detector passes the stop on (and keeps its tracks): to these stages
  // with OpenCV's search, to the one AprilTag library call (asked before and after it).
  DetectorOptions with_opencv;
  with_opencv.finder = MarkerFinder::opencv;
  MarkerDetector detector(dictionary_by_name("DICT_APRILTAG_36h11"), with_opencv);
  std::atomic<int> asked{0};
  EXPECT_THROW(detector.detect(texture, [&asked] { return ++asked >= 20; }), Error);
  EXPECT_GE(asked, 20);
  MarkerDetector library(dictionary_by_name("DICT_APRILTAG_36h11"));
  asked = 0;
  EXPECT_THROW(library.detect(texture, [&asked] { return ++asked >= 2; }), Error);
  EXPECT_EQ(asked, 2);
}

// A detection abandoned by its caller ends by itself: the worker count drops back.
TEST(DetectionWorker, AbandonedDetectionEnds) {
  using Found = std::vector<MarkerDetection>;
  wait_for_workers();
  ASSERT_EQ(workers_running(), 0u);
  const Dictionary dict = dictionary_by_name("DICT_APRILTAG_36h11");
  const cv::Mat texture = textured_squares(1024);
  int polls = 0, on_poll = 0;
  // A should_stop that says stop at its third call; the detection needs far longer.
  CallLimits limits(SteadyClock::time_point::max(), [&polls] { return ++polls >= 3; });
  std::function<Found(const Abandoned &)> work = [texture, dict](const Abandoned &abandoned) {
    DetectorOptions o;
    o.tracking = false;
    return MarkerDetector(dict, o).detect(texture, abandoned);
  };
  try {
    run_on_worker(std::move(work), limits, "detecting markers", [&on_poll] { ++on_poll; });
    ADD_FAILURE() << "not cancelled";
  } catch (const Error &e) {
    EXPECT_EQ(e.status(), DP_ERR_CANCELLED);
    EXPECT_NE(std::string(e.what()).find("detecting markers"), std::string::npos) << e.what();
  }
  EXPECT_EQ(polls, 3);
  EXPECT_GE(on_poll, 2);  // at every poll but the first (before the start)
  wait_for_workers();     // returns: the abandoned worker stopped at a step
  EXPECT_EQ(workers_running(), 0u);

  // Its result and its errors come back when it is not stopped; on_poll runs once after.
  CallLimits none;
  on_poll = 0;
  const Found found = run_on_worker(
      std::function<Found(const Abandoned &)>([](const Abandoned &) { return Found(3); }), none,
      "counting", [&on_poll] { ++on_poll; });
  EXPECT_EQ(found.size(), 3u);
  EXPECT_GE(on_poll, 1);
  EXPECT_THROW(
      run_on_worker(std::function<Found(const Abandoned &)>([](const Abandoned &) -> Found {
                      throw Error(DP_ERR_PARSE, "from the worker");
                    }),
                    none, "failing"),
      Error);
  wait_for_workers();
  EXPECT_EQ(workers_running(), 0u);
}

}  // namespace
}  // namespace dp::vision
