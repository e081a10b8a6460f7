#include "vision/detector.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/error.hpp"
#include "vision/apriltag_library.hpp"

namespace dp::vision {

namespace {

cv::Point2f centre(const Quad &q) { return 0.25f * (q[0] + q[1] + q[2] + q[3]); }

double mean_side(const Quad &q) {
  double s = 0;
  for (int i = 0; i < 4; ++i) s += cv::norm(q[(i + 1) % 4] - q[i]);
  return s / 4;
}

// Search window around a predicted quad; `grow` widens it for markers missed lately.
cv::Rect window_around(const Quad &q, const DetectorOptions &o, cv::Size image, int grow) {
  float x0 = q[0].x, x1 = q[0].x, y0 = q[0].y, y1 = q[0].y;
  for (const auto &p : q) {
    x0 = std::min(x0, p.x), x1 = std::max(x1, p.x);
    y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  }
  const double size = std::max(x1 - x0, y1 - y0);
  const double m = std::max<double>(o.roi_min_margin_px, o.roi_margin * size) * (1 + grow);
  const cv::Rect r(
      cv::Point(static_cast<int>(std::floor(x0 - m)), static_cast<int>(std::floor(y0 - m))),
      cv::Point(static_cast<int>(std::ceil(x1 + m)) + 1, static_cast<int>(std::ceil(y1 + m)) + 1));
  return r & cv::Rect(cv::Point(0, 0), image);
}

// Unions overlapping windows until none overlap, so that no marker is searched twice.
std::vector<cv::Rect> merge_windows(std::vector<cv::Rect> w) {
  bool merged = true;
  while (merged) {
    merged = false;
    for (size_t i = 0; i < w.size() && !merged; ++i)
      for (size_t j = i + 1; j < w.size() && !merged; ++j)
        if ((w[i] & w[j]).area() > 0) {
          w[i] |= w[j];
          w.erase(w.begin() + static_cast<std::ptrdiff_t>(j));
          merged = true;
        }
  }
  return w;
}

cv::Ptr<cv::aruco::DetectorParameters> make_params(CornerRefinement r) {
  auto p = cv::aruco::DetectorParameters::create();
  switch (r) {
    case CornerRefinement::edges:
    case CornerRefinement::none:
      p->cornerRefinementMethod = cv::aruco::CORNER_REFINE_NONE;
      break;
    case CornerRefinement::subpix:
      p->cornerRefinementMethod = cv::aruco::CORNER_REFINE_SUBPIX;
      break;
    case CornerRefinement::contour:
      p->cornerRefinementMethod = cv::aruco::CORNER_REFINE_CONTOUR;
      break;
    case CornerRefinement::apriltag:
      p->cornerRefinementMethod = cv::aruco::CORNER_REFINE_APRILTAG;
      break;
  }
  // cornerSubPix stops when a step is below this; OpenCV's 0.1 px default is coarse.
  p->cornerRefinementMinAccuracy = 0.01;
  return p;
}

// The same physical marker found twice (overlapping windows, a direct fit and a window
// search): same id, centres closer than a third of its size. Several markers may share
// an id; only such twins are merged, keeping a refined one, then the first.
std::vector<MarkerDetection> merge_twins(std::vector<MarkerDetection> found) {
  std::stable_sort(found.begin(), found.end(),
                   [](const MarkerDetection &a, const MarkerDetection &b) {
                     return a.id != b.id ? a.id < b.id : a.refined > b.refined;
                   });
  std::vector<MarkerDetection> out;
  for (const MarkerDetection &d : found) {
    const bool twin = std::any_of(out.begin(), out.end(), [&](const MarkerDetection &o) {
      return o.id == d.id &&
             cv::norm(centre(o.corners) - centre(d.corners)) < mean_side(o.corners) / 3;
    });
    if (!twin) out.push_back(d);
  }
  return out;
}

}  // namespace

CornerRefinement corner_refinement_from_name(const std::string &name) {
  if (name == "edges") return CornerRefinement::edges;
  if (name == "none") return CornerRefinement::none;
  if (name == "subpix") return CornerRefinement::subpix;
  if (name == "contour") return CornerRefinement::contour;
  if (name == "apriltag") return CornerRefinement::apriltag;
  throw Error(DP_ERR_UNKNOWN_NAME, "unknown corner refinement '" + name +
                                       "'; expected edges, none, subpix, contour or apriltag");
}

MarkerDetector::MarkerDetector(const Dictionary &dictionary, const DetectorOptions &options)
    : dictionary_(dictionary), options_(options) {
  require(dictionary_.dict != nullptr, DP_ERR_INTERNAL, "MarkerDetector: null dictionary");
  require(options_.full_frame_interval >= 1 && options_.lost_full_frame_interval >= 1 &&
              options_.max_missed >= 0 && options_.roi_margin >= 0 &&
              options_.roi_min_margin_px >= 0 && options_.full_frame_max_side >= 64,
          DP_ERR_OUT_OF_RANGE,
          "detector options: intervals must be >= 1, max_missed and margins >= 0, "
          "full_frame_max_side >= 64");
  coarse_ = make_params(CornerRefinement::none);
  fine_ = make_params(options_.refinement);
  const CornerRefinement r = options_.refinement;
  const bool library_refines = r == CornerRefinement::edges || r == CornerRefinement::none ||
                               r == CornerRefinement::apriltag;
  const bool library_family = dictionary_.apriltag && apriltag_library_detects(dictionary_.name);
  switch (options_.finder) {
    case MarkerFinder::automatic:
      library_ = library_family && library_refines;
      break;
    case MarkerFinder::opencv:
      library_ = false;
      break;
    case MarkerFinder::apriltag_library:
      require(library_family, DP_ERR_INVALID_ARGUMENT,
              "the AprilTag library detects DICT_APRILTAG_16h5, _25h9, _36h10 and _36h11, not " +
                  dictionary_.name);
      require(library_refines, DP_ERR_INVALID_ARGUMENT,
              "the subpix and contour refinements are OpenCV's and need its detector; with the "
              "AprilTag library "
              "use edges, none or apriltag");
      library_ = true;
      break;
  }
}

void MarkerDetector::reset() {
  tracks_.clear();
  frames_since_full_ = 0;
  lost_ = false;
}

bool MarkerDetector::refine(const cv::Mat &gray, MarkerDetection &d, double search_px) const {
  const EdgeFit fit = refine_quad(gray, d.corners, search_px);
  if (!fit.ok) return false;
  int id = -1, rotation = -1;
  if (!read_marker(gray, fit.corners, dictionary_, id, rotation) || id != d.id || rotation != 0)
    return false;
  d.corners = fit.corners;
  d.refined = true;
  return true;
}

static void stop_if(const DetectionStop &stop) {
  if (stop && stop()) throw Error(DP_ERR_CANCELLED, "marker detection abandoned");
}

std::vector<MarkerDetection> MarkerDetector::run(
    const cv::Mat &image, const cv::Ptr<cv::aruco::DetectorParameters> &params, cv::Point2f offset,
    const DetectionStop &stop, float decimate) const {
  if (library_) {
    AprilTagSettings settings;
    settings.decimate = decimate;
    // Quads found at a reduced size are fitted again at full resolution by the library.
    settings.refine_edges = options_.refinement == CornerRefinement::apriltag || decimate > 1;
    const std::vector<AprilTagDetection> tags =
        detect_apriltags(image, dictionary_.name, settings, stop);
    std::vector<MarkerDetection> out(tags.size());
    for (size_t i = 0; i < tags.size(); ++i) {
      out[i].id = tags[i].id;
      out[i].refined = options_.refinement != CornerRefinement::edges;
      out[i].by_library = true;
      out[i].hamming = tags[i].hamming;
      out[i].decision_margin = tags[i].decision_margin;
      for (int c = 0; c < 4; ++c) out[i].corners[c] = tags[i].corners[c] + offset;
    }
    return out;
  }
  const ArucoDetections a = detect_aruco(image, dictionary_.dict, *params, stop);
  const std::vector<std::vector<cv::Point2f>> &corners = a.corners;
  const std::vector<int> &ids = a.ids;
  if (params->cornerRefinementMethod == cv::aruco::CORNER_REFINE_APRILTAG)
    offset -= cv::Point2f(0.5f, 0.5f);  // OpenCV 4.6's AprilTag corners sit +0.5 px off
  std::vector<MarkerDetection> out(ids.size());
  for (size_t i = 0; i < ids.size(); ++i) {
    out[i].id = ids[i];
    out[i].refined = options_.refinement != CornerRefinement::edges;
    for (int c = 0; c < 4; ++c) out[i].corners[c] = corners[i][c] + offset;
  }
  return out;
}

std::vector<MarkerDetection> MarkerDetector::search_windows(const cv::Mat &gray,
                                                            const std::vector<Quad> &quads,
                                                            const std::vector<int> &grow,
                                                            const DetectionStop &stop) {
  std::vector<cv::Rect> windows;
  for (size_t i = 0; i < quads.size(); ++i) {
    const cv::Rect r = window_around(quads[i], options_, gray.size(), grow.empty() ? 0 : grow[i]);
    if (r.area() > 0) windows.push_back(r);
  }
  std::vector<MarkerDetection> found;
  for (const cv::Rect &r : merge_windows(windows)) {
    ++stats_.window_searches;
    auto part =
        run(gray(r), fine_, cv::Point2f(static_cast<float>(r.x), static_cast<float>(r.y)), stop);
    // OpenCV's raw corners are within ~1.5 px: a short search suffices.
    if (options_.refinement == CornerRefinement::edges)
      for (MarkerDetection &d : part) {
        stop_if(stop);
        refine(gray, d, 3.0);
      }
    found.insert(found.end(), part.begin(), part.end());
  }
  return found;
}

std::vector<MarkerDetection> MarkerDetector::search_full(const cv::Mat &gray,
                                                         const DetectionStop &stop) {
  ++stats_.full_searches;
  const int longest = std::max(gray.cols, gray.rows);
  const int scale =
      std::max(1, (longest + options_.full_frame_max_side - 1) / options_.full_frame_max_side);
  if (scale == 1 || library_) {
    // The library searches the whole image itself (at half size when it is large).
    std::vector<MarkerDetection> found = run(gray, fine_, {0, 0}, stop, scale == 1 ? 1.0f : 2.0f);
    if (options_.refinement == CornerRefinement::edges)
      for (MarkerDetection &d : found) {
        stop_if(stop);
        refine(gray, d, 3.0);
      }
    return found;
  }
  cv::Mat small;
  cv::resize(gray, small, cv::Size(gray.cols / scale, gray.rows / scale), 0, 0, cv::INTER_AREA);
  std::vector<MarkerDetection> coarse = run(small, coarse_, {0, 0}, stop);
  std::vector<MarkerDetection> found;
  std::vector<Quad> retry;
  for (MarkerDetection &d : coarse) {
    stop_if(stop);
    // INTER_AREA by an integer factor: small pixel i is the mean of full pixels
    // i*s .. i*s+s-1, whose centre is (i + 0.5) * s - 0.5.
    for (auto &p : d.corners)
      p = (p + cv::Point2f(0.5f, 0.5f)) * static_cast<float>(scale) - cv::Point2f(0.5f, 0.5f);
    if (options_.refinement == CornerRefinement::edges && refine(gray, d, 1.5 * scale + 1.0))
      found.push_back(d);
    else
      retry.push_back(d.corners);
  }
  // Markers not confirmed at full resolution are searched again there, in windows.
  const auto again = search_windows(gray, retry, {}, stop);
  found.insert(found.end(), again.begin(), again.end());
  return found;
}

void MarkerDetector::update_tracks(const std::vector<MarkerDetection> &found) {
  // Each detection continues the nearest old track of its id within two marker sizes.
  std::vector<Track> next;
  std::vector<bool> continued(tracks_.size(), false);
  lost_ = false;
  for (const MarkerDetection &d : found) {
    Track t;
    t.last = d;
    size_t best = tracks_.size();
    double best_d = 2 * mean_side(d.corners);
    for (size_t i = 0; i < tracks_.size(); ++i) {
      if (tracks_[i].last.id != d.id || continued[i]) continue;
      const double dist = cv::norm(centre(tracks_[i].last.corners) - centre(d.corners));
      if (dist < best_d) best_d = dist, best = i;
    }
    if (best < tracks_.size()) {
      continued[best] = true;
      const Track &old = tracks_[best];
      for (int c = 0; c < 4; ++c)
        t.velocity[c] = (d.corners[c] - old.last.corners[c]) / static_cast<float>(old.missed + 1);
    }
    next.push_back(t);
  }
  for (size_t i = 0; i < tracks_.size(); ++i) {
    const Track &old = tracks_[i];
    if (continued[i]) continue;
    if (old.missed == 0) lost_ = true;
    if (old.missed + 1 > options_.max_missed) continue;
    Track t = old;
    ++t.missed;
    next.push_back(t);
  }
  tracks_ = std::move(next);
}

std::vector<MarkerDetection> MarkerDetector::detect(const cv::Mat &gray,
                                                    const DetectionStop &stop) {
  require(!gray.empty() && gray.type() == CV_8UC1, DP_ERR_INVALID_ARGUMENT,
          "marker detection needs a non-empty 8-bit single-channel image");
  ++stats_.frames;
  const int interval = lost_ ? options_.lost_full_frame_interval : options_.full_frame_interval;
  const bool full = !options_.tracking || tracks_.empty() || frames_since_full_ >= interval;
  std::vector<MarkerDetection> found;
  if (full) {
    found = search_full(gray, stop);
    frames_since_full_ = 0;
  } else {
    std::vector<Quad> quads;
    std::vector<int> grow;
    for (const Track &t : tracks_) {
      stop_if(stop);
      MarkerDetection d = t.last;
      for (int c = 0; c < 4; ++c) d.corners[c] += t.velocity[c] * static_cast<float>(t.missed + 1);
      // Direct: re-fit the edges around the prediction, within 0.4 bit (no other
      // rising edge is that close), and confirm the code.
      const double bit = mean_side(d.corners) / (dictionary_.dict->markerSize + 2);
      if (options_.refinement == CornerRefinement::edges && t.missed == 0 &&
          refine(gray, d, std::clamp(0.4 * bit, 2.0, 8.0))) {
        ++stats_.tracked;
        found.push_back(d);
        continue;
      }
      quads.push_back(d.corners);
      grow.push_back(t.missed);
    }
    const auto more = search_windows(gray, quads, grow, stop);
    found.insert(found.end(), more.begin(), more.end());
    ++frames_since_full_;
  }
  found = merge_twins(std::move(found));
  if (options_.tracking) update_tracks(found);
  return found;
}

}  // namespace dp::vision
