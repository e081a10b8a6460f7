// AprilTag detection through the AprilTag 3 library (Debian's libapriltag), for the
// four classic families OpenCV also has (tag16h5, tag25h9, tag36h10, tag36h11).
//
// Why: on real photos OpenCV 4.6's candidate search finds far fewer AprilTags than the
// library (20 of the 47 tags of the shared photos; the library all of them): the
// library's quads come from clustering gradient edges, not from OpenCV's adaptive
// threshold contours, and survive blur, low contrast and tags that touch.
//
// The ids and bit layouts of these families are the same in both libraries, so a tag
// found here is confirmed and refined by the rest of the detector with OpenCV's
// dictionary of the same name (vision/detector.hpp).
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "vision/aruco_stages.hpp"

namespace dp::vision {

struct AprilTagDetection {
  int id = 0;
  int hamming = 0;                   // bits corrected (0..2)
  float decision_margin = 0;         // the library's decode quality (higher is better)
  std::vector<cv::Point2f> corners;  // OpenCV's order and pixel convention (see .cpp)
};

struct AprilTagSettings {
  // The library's quad_decimate: quads are searched on the image shrunk by this, then
  // fitted at full resolution. 1: full resolution.
  float decimate = 1.0f;
  // The library's own edge refinement of each quad (refine_edges).
  bool refine_edges = false;
};

// True for the dictionaries the library detects ("DICT_APRILTAG_16h5", "_25h9", "_36h10",
// "_36h11": the canonical names of vision/dictionary.hpp).
bool apriltag_library_detects(const std::string &dictionary_name);

// The tags of the family of `dictionary_name` in an 8-bit single-channel image, in the
// library's order. One library call (it cannot be interrupted); `stop` is asked before
// and after it. Throws INVALID_ARGUMENT (another image type or family), CANCELLED.
// Thread-safe: detectors are pooled per family and used by one call at a time.
std::vector<AprilTagDetection> detect_apriltags(const cv::Mat &gray,
                                                const std::string &dictionary_name,
                                                const AprilTagSettings &settings,
                                                const DetectionStop &stop = {});

}  // namespace dp::vision
