// cv::aruco::detectMarkers of OpenCV 4.6, done here in stages that can be stopped.
//
// OpenCV's call cannot be interrupted, and on textured or noisy images it can run for
// minutes: every quadrilateral contour of three adaptive thresholds is a candidate, and
// OpenCV compares every pair of candidates (a 1024 px image of tiny squares gives
// 2*10^4 candidates, 2*10^8 pairs, 85 s). The stages below give the same markers and
// corners as OpenCV 4.6 (tests/unit/vision/aruco_stages_test.cpp compares them bit for
// bit on the shared real photos, rendered frames and noise) for the parameters the
// detector uses (no Aruco3, no inverted markers), with two differences in how, not in
// what:
//  - near candidate pairs are found through a grid of candidate centres (a pair can only
//    be "too close" when its centres are within the distance that test allows), then
//    processed in OpenCV's order; it is linear in the candidates instead of quadratic;
//  - `stop` is polled between the threshold scales, between contours, candidates and
//    markers, so that a caller can abandon the work.
// What is not split: one adaptiveThreshold and one findContours over the image (linear
// in its pixels; about 0.1 s for a 1 MP noise image), and, with CORNER_REFINE_APRILTAG,
// OpenCV's whole call (its AprilTag quad search replaces the candidate stages; about 1 s
// for a 1 MP noise image).
#pragma once

#include <functional>
#include <opencv2/aruco.hpp>
#include <opencv2/core.hpp>
#include <vector>

namespace dp::vision {

// Asked between the steps of a detection, also from OpenCV's worker threads (so it must
// be thread-safe and cheap, e.g. an atomic flag); true abandons it. Empty: never stops.
using DetectionStop = std::function<bool()>;

struct ArucoDetections {
  std::vector<std::vector<cv::Point2f>> corners;  // per marker, clockwise from its top-left
  std::vector<int> ids;
};

// What cv::aruco::detectMarkers(gray, dictionary, corners, ids, params) returns, for an
// 8-bit single-channel image and params with useAruco3Detection and detectInvertedMarker
// false. Throws INVALID_ARGUMENT otherwise, and CANCELLED ("abandoned") once stop says so.
ArucoDetections detect_aruco(const cv::Mat &gray, const cv::Ptr<cv::aruco::Dictionary> &dictionary,
                             const cv::aruco::DetectorParameters &params,
                             const DetectionStop &stop = {});

}  // namespace dp::vision
