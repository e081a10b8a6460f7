// Real photographs with reference corners (../shared/markers, see its README):
// OpenCV's own aruco test images and their gold corners, the ChArUco calibration views
// with their calibration, and AprilTag photos with apriltag 3's detections.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "apriltag_reference.hpp"
#include "test_support.hpp"
#include "vision/camera.hpp"
#include "vision/charuco.hpp"
#include "vision/detector.hpp"
#include "vision/image_input.hpp"

namespace dp::vision {
namespace {

const std::string kContrib = "markers/opencv_contrib_4.6.0/";

std::vector<MarkerDetection> detect_once(const cv::Mat &gray, const Dictionary &d,
                                         CornerRefinement r = CornerRefinement::edges) {
  DetectorOptions o;
  o.tracking = false;
  o.refinement = r;
  MarkerDetector det(d, o);
  return det.detect(gray);
}

// The gold corners are OpenCV's unrefined ones (integers from the thresholded
// contour). With CornerRefinement::none the detector reproduces them within OpenCV's
// own 1 px; the default edge refinement moves corners by up to ~1.5 px from them,
// towards the truth (next test): thresholding shrinks the quad by ~0.8 px.
void check_gold(CornerRefinement refinement, double tolerance_px) {
  DP_SHARED_FILE(gold_path, kContrib + "gold_corners_from_opencv_tests.json");
  DP_SHARED_FILE(custom_dict, kContrib + "tutorial_dict.yml");
  std::ifstream f(gold_path);
  const nlohmann::json gold = nlohmann::json::parse(f);
  size_t images = 0, corners = 0;
  for (const auto &[file, entry] : gold.items()) {
    if (file[0] == '_' || !entry.contains("markers") || entry["markers"].empty()) continue;
    const std::string name = entry["dictionary"].get<std::string>();
    const Dictionary dict =
        name.rfind("DICT_", 0) == 0 ? dictionary_by_name(name) : dictionary_from_file(custom_dict);
    DP_SHARED_FILE(image_path, kContrib + file);
    const auto found = detect_once(load_gray_image(image_path), dict, refinement);
    ++images;
    for (const auto &m : entry["markers"]) {
      const int id = m["id"].get<int>();
      const auto it = std::find_if(found.begin(), found.end(),
                                   [&](const MarkerDetection &d) { return d.id == id; });
      ASSERT_NE(it, found.end()) << file << ": marker " << id << " not found";
      for (int k = 0; k < 4; ++k) {
        EXPECT_NEAR(it->corners[k].x, m["corners_xy"][k][0].get<double>(), tolerance_px)
            << file << " id " << id << " corner " << k;
        EXPECT_NEAR(it->corners[k].y, m["corners_xy"][k][1].get<double>(), tolerance_px)
            << file << " id " << id << " corner " << k;
        ++corners;
      }
    }
  }
  EXPECT_EQ(images, 4u);
  EXPECT_EQ(corners, 4u * (6 + 35 + 17 + 13));
}

TEST(RealImages, EveryGoldCornerOfOpenCvsTestsIsFound) {
  check_gold(CornerRefinement::none, 1.0);
  check_gold(CornerRefinement::edges, 1.6);
}

TEST(RealImages, RefinedMarkerCornersAreCloserToTheBoardThanOpenCvs) {
  // The ChArUco views: the board pose from its chessboard corners (sub-pixel saddle
  // points, 0.1-0.25 px RMS) projects the true marker corners; compare each method.
  DP_SHARED_FILE(calib, kContrib + "tutorial_camera_charuco.yml");
  const Camera camera = load_camera(calib);
  CharucoSpec spec;
  spec.dictionary = dictionary_by_name("DICT_6X6_250");
  const auto board = make_charuco_board(spec);
  for (const char *name : {"img_00.jpg", "img_01.jpg", "img_02.jpg", "img_03.jpg"}) {
    DP_SHARED_FILE(path, kContrib + name);
    const cv::Mat gray = load_gray_image(path);
    const RefinedPose pose = charuco_pose(camera, detect_charuco(gray, spec, &camera));
    auto measure = [&](CornerRefinement r, double &rms, double &inward) {
      double sq = 0, in = 0;
      size_t n = 0;
      for (const MarkerDetection &m : detect_once(gray, spec.dictionary, r)) {
        const size_t k = static_cast<size_t>(std::find(board->ids.begin(), board->ids.end(), m.id) -
                                             board->ids.begin());
        if (k >= board->ids.size()) continue;
        std::vector<Eigen::Vector3d> pc;
        for (const auto &p : board->objPoints[k])
          pc.push_back(pose.world_T_object * Eigen::Vector3d(p.x, p.y, p.z));
        const auto truth = project(camera, pc);
        const cv::Point2f c = 0.25f * (m.corners[0] + m.corners[1] + m.corners[2] + m.corners[3]);
        for (int i = 0; i < 4; ++i) {
          const Eigen::Vector2d e(m.corners[i].x - truth[i].x(), m.corners[i].y - truth[i].y());
          const Eigen::Vector2d out =
              Eigen::Vector2d(m.corners[i].x - c.x, m.corners[i].y - c.y).normalized();
          sq += e.squaredNorm();
          in -= e.dot(out);
          ++n;
        }
      }
      rms = std::sqrt(sq / static_cast<double>(n));
      inward = in / static_cast<double>(n);
    };
    double rms_edges, in_edges, rms_raw, in_raw;
    measure(CornerRefinement::edges, rms_edges, in_edges);
    measure(CornerRefinement::none, rms_raw, in_raw);
    EXPECT_LT(rms_edges, rms_raw - 0.15) << name;
    EXPECT_LT(std::abs(in_edges), 0.3) << name;  // measured 0.08-0.13 px
    EXPECT_GT(in_raw, 0.5) << name;              // measured ~0.8 px
    RecordProperty(std::string(name) + "_edges_rms_px", std::to_string(rms_edges));
    RecordProperty(std::string(name) + "_opencv_rms_px", std::to_string(rms_raw));
  }
}

TEST(RealImages, ChArUcoBoardPoseFitsItsCalibration) {
  DP_SHARED_FILE(calib, kContrib + "tutorial_camera_charuco.yml");
  const Camera camera = load_camera(calib);
  CharucoSpec spec;  // 5x7 squares of 40 mm, 20 mm markers, DICT_6X6_250
  spec.dictionary = dictionary_by_name("DICT_6X6_250");
  for (int i = 0; i < 4; ++i) {
    DP_SHARED_FILE(path, kContrib + "img_0" + std::to_string(i) + ".jpg");
    const cv::Mat gray = load_gray_image(path);
    require_image_size(camera, gray.size(), path);
    const CharucoView view = detect_charuco(gray, spec, &camera);
    EXPECT_GE(view.pixels.size(), 12u) << path;
    const RefinedPose pose = charuco_pose(camera, view);
    EXPECT_LE(pose.rms_px, 0.5) << path;
    // In front of the camera, at a plausible distance for a 20x28 cm board.
    EXPECT_GT(pose.world_T_object.translation().z(), 0.1) << path;
    EXPECT_LT(pose.world_T_object.translation().z(), 1.5) << path;
    RecordProperty("img_0" + std::to_string(i) + "_rms_px", std::to_string(pose.rms_px));
  }
}

std::vector<MarkerDetection> detect_with(const cv::Mat &gray, const Dictionary &d,
                                         CornerRefinement r, MarkerFinder finder) {
  DetectorOptions o;
  o.tracking = false;
  o.refinement = r;
  o.finder = finder;
  MarkerDetector det(d, o);
  return det.detect(gray);
}

// Issue 13: the AprilTag library finds every reference tag of the three photos (47), its
// corners those of the reference (made by apriltag 3 with the settings used here); OpenCV's
// own search, in the same run, finds fewer. Three of the 47 tags differ from the reference
// by 0.11-0.14 px: the library called directly on the pixels OpenCV decodes gives the same
// corners as demoplan (a throwaway probe), so the difference is in the pixels (the
// reference was made from another JPEG decode), not in the wrapper.
TEST(RealImages, AprilTagLibraryFindsEveryReferenceTag) {
  const Dictionary dict = dictionary_by_name("DICT_APRILTAG_36h11");
  Recall library_total, opencv_total, edges_total;
  for (const char *name : kAprilTagPhotos) {
    DP_SHARED_FILE(image, std::string("markers/apriltag/") + name + ".jpg");
    DP_SHARED_FILE(text, std::string("markers/apriltag/") + name + ".txt");
    const auto reference = read_reference(text);
    const cv::Mat gray = load_gray_image(image);
    const auto library = detect_with(gray, dict, CornerRefinement::none, MarkerFinder::automatic);
    for (const MarkerDetection &d : library) {
      EXPECT_TRUE(d.by_library);
      EXPECT_GE(d.hamming, 0);
      EXPECT_LE(d.hamming, 2);
      EXPECT_GT(d.decision_margin, 0.f);
    }
    const Recall lib = recall_of(library, reference);
    EXPECT_EQ(lib.found, reference.size()) << name;
    EXPECT_EQ(lib.unmatched_detections, 0u) << name;
    EXPECT_LT(lib.worst_corner_px, 0.15) << name;
    const auto opencv = detect_with(gray, dict, CornerRefinement::apriltag, MarkerFinder::opencv);
    for (const MarkerDetection &d : opencv) EXPECT_FALSE(d.by_library);
    const Recall cv_recall = recall_of(opencv, reference);
    EXPECT_LE(cv_recall.found, lib.found) << name;
    // The default refinement from the library's quads: the same tags, corners moved by
    // demoplan's edge fit (a different estimate, not a worse one: no ground truth here).
    const Recall edges = recall_of(
        detect_with(gray, dict, CornerRefinement::edges, MarkerFinder::automatic), reference);
    EXPECT_EQ(edges.found, reference.size()) << name;
    for (Recall *t : {&library_total, &opencv_total, &edges_total})
      t->reference += reference.size();
    library_total.found += lib.found;
    opencv_total.found += cv_recall.found;
    edges_total.found += edges.found;
    library_total.worst_corner_px = std::max(library_total.worst_corner_px, lib.worst_corner_px);
    opencv_total.worst_corner_px =
        std::max(opencv_total.worst_corner_px, cv_recall.worst_corner_px);
    edges_total.worst_corner_px = std::max(edges_total.worst_corner_px, edges.worst_corner_px);
  }
  EXPECT_EQ(library_total.reference, 47u);
  EXPECT_LT(opencv_total.found, library_total.found);
  RecordProperty("library_found", std::to_string(library_total.found));
  RecordProperty("library_worst_corner_px", std::to_string(library_total.worst_corner_px));
  RecordProperty("opencv_found", std::to_string(opencv_total.found));
  RecordProperty("opencv_worst_corner_px", std::to_string(opencv_total.worst_corner_px));
  RecordProperty("edges_worst_corner_px", std::to_string(edges_total.worst_corner_px));
}

TEST(RealImages, AprilTagLibraryOnlyWhereItCan) {
  DetectorOptions o;
  o.finder = MarkerFinder::apriltag_library;
  EXPECT_DP_ERROR(MarkerDetector(dictionary_by_name("DICT_6X6_250"), o), DP_ERR_INVALID_ARGUMENT,
                  "DICT_6X6_250");
  o.refinement = CornerRefinement::subpix;
  EXPECT_DP_ERROR(MarkerDetector(dictionary_by_name("DICT_APRILTAG_36h11"), o),
                  DP_ERR_INVALID_ARGUMENT, "need its detector");
  // Automatic: OpenCV where the library cannot serve.
  o.finder = MarkerFinder::automatic;
  DP_SHARED_FILE(image, std::string("markers/apriltag/") + kAprilTagPhotos[2] + ".jpg");
  MarkerDetector subpix(dictionary_by_name("DICT_APRILTAG_36h11"), o);
  for (const MarkerDetection &d : subpix.detect(load_gray_image(image))) EXPECT_FALSE(d.by_library);
}

// OpenCV's own search and AprilTag corner refinement (DP_DETECTOR_OPENCV): its corners,
// corrected for its +0.5 px offset, are the reference's.
TEST(RealImages, AprilTagCornersMatchTheApriltagLibrary) {
  const Dictionary dict = dictionary_by_name("DICT_APRILTAG_36h11");
  size_t matched = 0;
  for (const char *name :
       {"33369213973_9d9bb4cc96_c", "34085369442_304b6bafd9_c", "34139872896_defdb2f8d9_c"}) {
    DP_SHARED_FILE(image, std::string("markers/apriltag/") + name + ".jpg");
    DP_SHARED_FILE(text, std::string("markers/apriltag/") + name + ".txt");
    const auto reference = read_reference(text);
    ASSERT_FALSE(reference.empty()) << text;
    const auto found =
        detect_with(load_gray_image(image), dict, CornerRefinement::apriltag, MarkerFinder::opencv);
    for (const MarkerDetection &d : found) {
      // Every tag in these photos has id 0: match by id, then by the nearest centre.
      const cv::Point2d c =
          0.25 * cv::Point2d(d.corners[0] + d.corners[1] + d.corners[2] + d.corners[3]);
      const AprilTagReference *best = nullptr;
      double best_d = 1e9;
      for (const auto &r : reference) {
        if (r.id != d.id) continue;
        const cv::Point2d rc = 0.25 * (r.corners[0] + r.corners[1] + r.corners[2] + r.corners[3]);
        if (cv::norm(rc - c) < best_d) best_d = cv::norm(rc - c), best = &r;
      }
      ASSERT_NE(best, nullptr) << name << ": detected id " << d.id << " is not in the reference";
      ASSERT_LT(best_d, 3.0) << name << ": a detection with no reference tag near it";
      // OpenCV's order = apriltag's reversed, then rolled by 2: k -> (5 - k) % 4. The
      // reference's pixel convention is OpenCV's plus 0.5 px.
      for (int k = 0; k < 4; ++k) {
        const cv::Point2d ref = best->corners[(5 - k) % 4] - cv::Point2d(0.5, 0.5);
        EXPECT_LT(cv::norm(cv::Point2d(d.corners[k]) - ref), 0.5)
            << name << " tag at " << c << " corner " << k;
      }
      ++matched;
    }
  }
  // OpenCV finds only some of the 47 reference tags; enough to make the check mean something.
  EXPECT_GE(matched, 10u);
  RecordProperty("apriltag_matched", std::to_string(matched));
}

}  // namespace
}  // namespace dp::vision
