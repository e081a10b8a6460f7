// AprilTag recall, corner agreement and time on the shared real photos
// (../shared/markers/apriltag: 3 photos, 47 tag36h11 tags, apriltag 3's reference
// detections), demoplan's detector through the AprilTag library beside plain
// cv::aruco::detectMarkers (OpenCV 4.6, default parameters and with its AprilTag corner
// refinement) on the same images in the same run. Prints one JSON object.
// Usage: bench_apriltag [repetitions >= 1] (the photos from DEMOPLAN_SHARED_DIR: the
// environment's, else the build's).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <nlohmann/json.hpp>
#include <opencv2/aruco.hpp>
#include <string>
#include <vector>

#include "apriltag_reference.hpp"
#include "vision/dictionary.hpp"
#include "vision/image_input.hpp"

namespace {

using namespace dp::vision;
using Clock = std::chrono::steady_clock;

struct Method {
  std::string name;
  std::function<std::vector<MarkerDetection>(const cv::Mat &)> detect;
};

std::vector<MarkerDetection> demoplan_detect(const cv::Mat &gray, CornerRefinement r,
                                             MarkerFinder f) {
  DetectorOptions o;
  o.tracking = false;
  o.refinement = r;
  o.finder = f;
  MarkerDetector d(dictionary_by_name("DICT_APRILTAG_36h11"), o);
  return d.detect(gray);
}

std::vector<MarkerDetection> opencv_detect(const cv::Mat &gray, int refinement) {
  auto params = cv::aruco::DetectorParameters::create();
  params->cornerRefinementMethod = refinement;
  std::vector<std::vector<cv::Point2f>> corners;
  std::vector<int> ids;
  cv::aruco::detectMarkers(gray, cv::aruco::getPredefinedDictionary(cv::aruco::DICT_APRILTAG_36h11),
                           corners, ids, params);
  std::vector<MarkerDetection> out(ids.size());
  // OpenCV's AprilTag refinement sits +0.5 px off its own convention (../shared/markers).
  const float shift = refinement == cv::aruco::CORNER_REFINE_APRILTAG ? 0.5f : 0.0f;
  for (size_t i = 0; i < ids.size(); ++i) {
    out[i].id = ids[i];
    for (int k = 0; k < 4; ++k) out[i].corners[k] = corners[i][k] - cv::Point2f(shift, shift);
  }
  return out;
}

}  // namespace

int main(int argc, char **argv) {
  const int reps = argc > 1 ? std::atoi(argv[1]) : 5;
  if (reps < 1) {
    std::fprintf(stderr, "usage: bench_apriltag [repetitions >= 1]\n");
    return 2;
  }
  const char *env = std::getenv("DEMOPLAN_SHARED_DIR");
  const std::string shared = env && *env ? env : DEMOPLAN_SHARED_DIR;
  std::vector<cv::Mat> images;
  std::vector<std::vector<AprilTagReference>> references;
  for (const char *name : kAprilTagPhotos) {
    const std::string base = shared + "/markers/apriltag/" + name;
    try {
      images.push_back(load_gray_image(base + ".jpg"));
    } catch (const std::exception &e) {
      std::fprintf(stderr, "bench_apriltag: %s (set DEMOPLAN_SHARED_DIR)\n", e.what());
      return 1;
    }
    references.push_back(read_reference(base + ".txt"));
  }
  const std::vector<Method> methods = {
      {"demoplan, AprilTag library, corners as found (DP_CORNERS_NONE)",
       [](const cv::Mat &g) {
         return demoplan_detect(g, CornerRefinement::none, MarkerFinder::automatic);
       }},
      {"demoplan, AprilTag library, edge fit (default)",
       [](const cv::Mat &g) {
         return demoplan_detect(g, CornerRefinement::edges, MarkerFinder::automatic);
       }},
      {"demoplan, OpenCV's search, edge fit (DP_DETECTOR_OPENCV)",
       [](const cv::Mat &g) {
         return demoplan_detect(g, CornerRefinement::edges, MarkerFinder::opencv);
       }},
      {"cv::aruco::detectMarkers, default parameters",
       [](const cv::Mat &g) { return opencv_detect(g, cv::aruco::CORNER_REFINE_NONE); }},
      {"cv::aruco::detectMarkers, CORNER_REFINE_APRILTAG",
       [](const cv::Mat &g) { return opencv_detect(g, cv::aruco::CORNER_REFINE_APRILTAG); }},
  };
  nlohmann::json out = {
      {"benchmark", "apriltag_real_photos"}, {"photos", images.size()}, {"repetitions", reps}};
  nlohmann::json rows = nlohmann::json::array();
  for (const Method &m : methods) {
    size_t found = 0, reference = 0, unmatched = 0;
    double worst = 0, ms = 0;
    for (size_t i = 0; i < images.size(); ++i) {
      std::vector<double> times;
      std::vector<MarkerDetection> d;
      for (int r = 0; r < reps; ++r) {
        const Clock::time_point t0 = Clock::now();
        d = m.detect(images[i]);
        times.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
      }
      std::sort(times.begin(), times.end());
      ms += times[times.size() / 2];
      const Recall rc = recall_of(d, references[i]);
      found += rc.found;
      reference += rc.reference;
      unmatched += rc.unmatched_detections;
      worst = std::max(worst, rc.worst_corner_px);
    }
    rows.push_back({{"method", m.name},
                    {"found", found},
                    {"reference_tags", reference},
                    {"detections_without_reference", unmatched},
                    {"worst_corner_px_vs_reference", worst},
                    {"ms_all_photos_median", ms}});
  }
  out["methods"] = rows;
  std::printf("%s\n", out.dump(2).c_str());
  return 0;
}
