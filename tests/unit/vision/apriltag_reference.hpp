// The AprilTag photos of ../shared/markers/apriltag and apriltag 3's reference
// detections: reading them, and matching detections to them (real_images_test.cpp and
// bench/bench_apriltag.cpp).
#pragma once

#include <algorithm>
#include <array>
#include <fstream>
#include <opencv2/core.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "vision/detector.hpp"

namespace dp::vision {

// The photos' base names (NAME.jpg and NAME.txt).
inline const char *const kAprilTagPhotos[] = {
    "33369213973_9d9bb4cc96_c", "34085369442_304b6bafd9_c", "34139872896_defdb2f8d9_c"};

struct AprilTagReference {
  int id;
  std::array<cv::Point2d, 4> corners;  // apriltag's order and pixel convention
};

// "id, (x y), (x y), (x y), (x y)" per line.
inline std::vector<AprilTagReference> read_reference(const std::string &path) {
  std::ifstream f(path);
  std::vector<AprilTagReference> out;
  std::string line;
  while (std::getline(f, line)) {
    if (line.empty()) continue;
    for (char &c : line)
      if (c == ',' || c == '(' || c == ')') c = ' ';
    std::istringstream s(line);
    AprilTagReference r;
    s >> r.id;
    for (auto &p : r.corners) s >> p.x >> p.y;
    if (s) out.push_back(r);
  }
  return out;
}

// Reference tags found (each at most once) and the worst corner distance to them, in
// OpenCV's order and pixel convention.
struct Recall {
  size_t found = 0, reference = 0, unmatched_detections = 0;
  double worst_corner_px = 0;
};

inline Recall recall_of(const std::vector<MarkerDetection> &found,
                        const std::vector<AprilTagReference> &reference) {
  Recall r;
  r.reference = reference.size();
  std::vector<bool> used(reference.size(), false);
  for (const MarkerDetection &d : found) {
    const cv::Point2d c =
        0.25 * cv::Point2d(d.corners[0] + d.corners[1] + d.corners[2] + d.corners[3]);
    size_t best = reference.size();
    double best_d = 3.0;  // px between centres
    for (size_t i = 0; i < reference.size(); ++i) {
      const auto &q = reference[i].corners;
      const cv::Point2d rc = 0.25 * (q[0] + q[1] + q[2] + q[3]) - cv::Point2d(0.5, 0.5);
      if (!used[i] && reference[i].id == d.id && cv::norm(rc - c) < best_d)
        best_d = cv::norm(rc - c), best = i;
    }
    if (best == reference.size()) {
      ++r.unmatched_detections;
      continue;
    }
    used[best] = true;
    ++r.found;
    for (int k = 0; k < 4; ++k) {
      const cv::Point2d ref = reference[best].corners[(5 - k) % 4] - cv::Point2d(0.5, 0.5);
      r.worst_corner_px = std::max(r.worst_corner_px, cv::norm(cv::Point2d(d.corners[k]) - ref));
    }
  }
  return r;
}

}  // namespace dp::vision
