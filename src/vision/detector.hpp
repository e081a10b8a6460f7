// Marker detection with tracking from frame to frame.
//
// A full 1080p cv::aruco::detectMarkers costs ~100 ms on one core. So, per camera
// stream:
//  - full search (the first frame, every `full_frame_interval` frames, and sooner when
//    a marker was lost): detectMarkers on the image downscaled to at most
//    `full_frame_max_side`, each marker then refined at full resolution;
//  - tracking (the other frames): each marker seen in the previous frame is predicted
//    with its pixel velocity, its edges are re-fitted directly around the prediction
//    and its code is read back to confirm the id (tens of microseconds); a marker that
//    fails this is searched with detectMarkers in a window around its prediction.
// Markers that enter the view are found at the next full search.
//
// The searches run cv::aruco::detectMarkers' stages (vision/aruco_stages.hpp: the same
// markers, without its quadratic candidate filter, and stoppable between steps).
//
// Corner refinement (DetectorOptions::refinement):
//  - edges (default): line fits to the four outer edges (quad_refine.hpp). On rendered
//    1080p frames with noise and blur: 0.03-0.1 px RMS against projectPoints, where
//    OpenCV 4.6 gives SUBPIX 0.41 px (max 2 px: cornerSubPix is made for chessboard
//    X-corners), CONTOUR 0.79 px, APRILTAG 0.17 px but ~20 ms per window.
//  - subpix, contour, apriltag, none: OpenCV's own, applied in windows (no direct
//    tracking), for comparison or preference. OpenCV 4.6's APRILTAG corners sit +0.5 px
//    off its own pixel-centre convention; that is subtracted, so all modes report
//    corners in the convention of projectPoints.
#pragma once

#include <array>
#include <opencv2/aruco.hpp>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "vision/aruco_stages.hpp"
#include "vision/dictionary.hpp"
#include "vision/quad_refine.hpp"

namespace dp::vision {

enum class CornerRefinement { edges, none, subpix, contour, apriltag };

// What finds the candidates: OpenCV's search (aruco_stages.hpp) or, for the AprilTag
// families both have, the AprilTag library (apriltag_library.hpp). automatic: the library
// where it can (an AprilTag family with the edges, none or apriltag refinement).
enum class MarkerFinder { automatic, opencv, apriltag_library };

struct DetectorOptions {
  CornerRefinement refinement = CornerRefinement::edges;
  bool tracking = true;              // false: every image is searched whole
  int full_frame_interval = 10;      // frames between full searches while tracking
  int lost_full_frame_interval = 3;  // ... after a tracked marker was lost
  int max_missed = 3;                // frames a lost marker keeps its search window
  double roi_margin = 0.6;           // window = marker box grown by this x its size per side
  int roi_min_margin_px = 12;
  int full_frame_max_side = 1024;  // longer images are downscaled for the full search
                                   // (the AprilTag library: its quads found at half size)
  MarkerFinder finder = MarkerFinder::automatic;
};

struct MarkerDetection {
  int id = 0;
  Quad corners{};              // detectMarkers' order (clockwise from the marker's top-left)
  bool refined = true;         // false: the chosen refinement failed, corners are OpenCV's raw ones
  bool by_library = false;     // found by the AprilTag library (else by OpenCV)
  int hamming = -1;            // the library's corrected bits; -1: OpenCV
  float decision_margin = -1;  // the library's decode margin; -1: OpenCV
};

class MarkerDetector {
 public:
  explicit MarkerDetector(const Dictionary &dictionary, const DetectorOptions &options = {});

  // Markers of the dictionary in an 8-bit single-channel image, ordered by id (several
  // markers may share an id). Uses and updates the tracks. Throws INVALID_ARGUMENT for
  // another image type; CANCELLED once stop (polled between the steps of every search
  // and between markers; thread-safe, see aruco_stages.hpp) says so, the tracks then
  // left as they were.
  std::vector<MarkerDetection> detect(const cv::Mat &gray, const DetectionStop &stop = {});

  // Forgets the tracks (e.g. after a cut in the video).
  void reset();

  struct Stats {
    size_t frames = 0, full_searches = 0, window_searches = 0, tracked = 0;
  };
  const Stats &stats() const { return stats_; }
  const DetectorOptions &options() const { return options_; }

 private:
  struct Track {
    MarkerDetection last;
    Quad velocity{};  // px per frame
    int missed = 0;
  };

  std::vector<MarkerDetection> search_full(const cv::Mat &gray, const DetectionStop &stop);
  std::vector<MarkerDetection> search_windows(const cv::Mat &gray, const std::vector<Quad> &quads,
                                              const std::vector<int> &grow,
                                              const DetectionStop &stop);
  // One search of `image` (a window of the frame at `offset`, or the whole frame); the
  // AprilTag library finds its quads at 1/decimate of the size.
  std::vector<MarkerDetection> run(const cv::Mat &image,
                                   const cv::Ptr<cv::aruco::DetectorParameters> &params,
                                   cv::Point2f offset, const DetectionStop &stop,
                                   float decimate = 1) const;
  // Edge refinement of a quad believed to be marker `id`; false if it does not hold.
  bool refine(const cv::Mat &gray, MarkerDetection &d, double search_px) const;
  void update_tracks(const std::vector<MarkerDetection> &found);

  Dictionary dictionary_;
  DetectorOptions options_;
  cv::Ptr<cv::aruco::DetectorParameters> coarse_;  // no refinement
  cv::Ptr<cv::aruco::DetectorParameters> fine_;    // windows: OpenCV's refinement, if chosen
  bool library_ = false;                           // the AprilTag library finds the candidates
  std::vector<Track> tracks_;
  int frames_since_full_ = 0;
  bool lost_ = false;
  Stats stats_;
};

// Parses "edges", "none", "subpix", "contour", "apriltag"; throws UNKNOWN_NAME.
CornerRefinement corner_refinement_from_name(const std::string &name);

}  // namespace dp::vision
