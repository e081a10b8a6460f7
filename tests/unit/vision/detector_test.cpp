// Marker detection on rendered images with exact ground truth: corner accuracy of the
// edge refinement against OpenCV's refinements, the AprilTag offset correction, and
// tracking that agrees with searching every frame whole.
#include "vision/detector.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "synthetic_frames.hpp"
#include "test_support.hpp"
#include "vision/render/renderer.hpp"

namespace dp::vision {
namespace {

using test::insertion_frames;

struct CornerStats {
  std::vector<double> errors;  // px, one per corner
  size_t markers = 0, unrefined = 0;
  double mean_dx = 0, mean_dy = 0;
  double rms() const {
    double s = 0;
    for (double e : errors) s += e * e;
    return std::sqrt(s / static_cast<double>(errors.size()));
  }
  double quantile(double q) const {
    std::vector<double> v = errors;
    std::sort(v.begin(), v.end());
    return v[static_cast<size_t>(q * static_cast<double>(v.size() - 1))];
  }
};

// Errors of every detected layout marker over the given frames and cameras; markers
// the hand may cover (on L's -y face, id 13) are left out: their true corners are hidden.
CornerStats corner_errors(CornerRefinement refinement, size_t frames) {
  const auto &r = insertion_frames();
  const auto &s = r.scenario;
  CornerStats st;
  size_t n = 0;
  // Markers whose refinement was refused (grazing views) are counted, not measured.
  for (size_t f = 0; f < frames; ++f)
    for (size_t c = 0; c < s.cameras.size(); ++c) {
      DetectorOptions o;
      o.tracking = false;
      o.refinement = refinement;
      MarkerDetector d(s.layout.dictionaries[0], o);
      for (const MarkerDetection &m : d.detect(r.images[f][c])) {
        const auto it = s.layout.by_id.find({0, m.id});
        EXPECT_NE(it, s.layout.by_id.end()) << "unexpected id " << m.id;
        if (it == s.layout.by_id.end() || m.id == 13) continue;
        ++st.markers;
        if (!m.refined) {
          ++st.unrefined;
          continue;
        }
        const auto truth = test::truth_corners(s, f, c, it->second.first, it->second.second);
        for (int k = 0; k < 4; ++k) {
          const double dx = m.corners[k].x - truth[k].x(), dy = m.corners[k].y - truth[k].y();
          st.errors.push_back(std::hypot(dx, dy));
          st.mean_dx += dx, st.mean_dy += dy, ++n;
        }
      }
    }
  st.mean_dx /= static_cast<double>(n);
  st.mean_dy /= static_cast<double>(n);
  return st;
}

TEST(Detector, EdgeRefinedCornersMatchTheProjection) {
  const CornerStats edges = corner_errors(CornerRefinement::edges, 4);
  ASSERT_GT(edges.errors.size(), 150u);
  EXPECT_LE(edges.unrefined * 20, edges.markers);  // at most 5% refused
  EXPECT_LT(edges.rms(), 0.12);
  EXPECT_LT(edges.quantile(0.99), 0.35);
  EXPECT_LT(std::abs(edges.mean_dx), 0.03);
  EXPECT_LT(std::abs(edges.mean_dy), 0.03);
  // The reason for the default: OpenCV's cornerSubPix is several times worse here.
  const CornerStats subpix = corner_errors(CornerRefinement::subpix, 4);
  EXPECT_GT(subpix.rms(), 2 * edges.rms());
  RecordProperty("edges_rms_px", std::to_string(edges.rms()));
  RecordProperty("subpix_rms_px", std::to_string(subpix.rms()));
}

TEST(Detector, AprilTagRefinementOffsetIsCorrected) {
  // OpenCV 4.6 puts CORNER_REFINE_APRILTAG corners +0.5 px off; the detector removes it.
  const CornerStats a = corner_errors(CornerRefinement::apriltag, 1);
  ASSERT_GT(a.errors.size(), 40u);
  EXPECT_LT(std::abs(a.mean_dx), 0.15);
  EXPECT_LT(std::abs(a.mean_dy), 0.15);
  EXPECT_LT(a.rms(), 0.35);
}

TEST(Detector, TrackingAgreesWithSearchingEveryFrame) {
  const auto &r = insertion_frames();
  const auto &dict = r.scenario.layout.dictionaries[0];
  size_t whole_total = 0, recalled = 0;
  for (size_t c = 0; c < r.scenario.cameras.size(); ++c) {
    MarkerDetector tracked(dict);
    DetectorOptions whole;
    whole.tracking = false;
    MarkerDetector untracked(dict, whole);
    std::vector<MarkerDetection> previous;
    for (size_t f = 0; f < r.images.size(); ++f) {
      const auto a = tracked.detect(r.images[f][c]);
      const auto b = untracked.detect(r.images[f][c]);
      auto find = [](const std::vector<MarkerDetection> &v, int id) {
        return std::find_if(v.begin(), v.end(),
                            [&](const MarkerDetection &x) { return x.id == id; });
      };
      for (const MarkerDetection &m : b) {
        ++whole_total;
        const auto it = find(a, m.id);
        // A marker tracked in the previous frame is never lost while the full search
        // sees it; one that (re)appears may wait for the next full search.
        if (find(previous, m.id) != previous.end()) {
          ASSERT_NE(it, a.end()) << "camera " << c << " frame " << f << ": tracking lost marker "
                                 << m.id;
        }
        if (it == a.end()) continue;
        ++recalled;
        if (!it->refined || !m.refined) continue;
        for (int k = 0; k < 4; ++k) EXPECT_LT(cv::norm(it->corners[k] - m.corners[k]), 0.1) << m.id;
      }
      for (const MarkerDetection &m : a)
        EXPECT_NE(r.scenario.layout.by_id.count({0, m.id}), 0u) << m.id;
      previous = a;
    }
    // 12 frames: full searches at frames 0 and 10, plus a few after a loss. This
    // sequence is fast (the whole insertion in 0.4 s), so L's markers often move more
    // than the 0.4 bit a direct fit may, and go to windows; G's are tracked directly.
    EXPECT_LE(tracked.stats().full_searches, 5u) << "camera " << c;
    EXPECT_GE(tracked.stats().tracked, 2 * r.images.size()) << "camera " << c;
    EXPECT_EQ(untracked.stats().full_searches, r.images.size());
  }
  // The rest are markers (re)appearing from behind the hand, found at the next full search.
  EXPECT_GE(recalled * 100, whole_total * 90);
}

// A small camera and one moving marker, cheap to render frame by frame.
struct OneMarker {
  Camera camera;
  Dictionary dict = dictionary_by_name("DICT_4X4_50");
  OneMarker() {
    camera.name = "small";
    camera.K = cv::Matx33d(600, 0, 319.5, 0, 600, 239.5, 0, 0, 1);
    camera.dist = {-0.05, 0.01, 0, 0, 0};
    camera.size = {640, 480};
  }
  cv::Mat frame(double x, bool hidden, const render::Renderer &r) const {
    Isometry T = Isometry::Identity();
    T.linear() = rpy_to_matrix(3.14159265358979323846 + 0.3, 0.1, 0.2);
    T.translation() = Eigen::Vector3d(x, 0.01, 0.45);
    std::vector<render::Plane> planes = {render::marker_plane(dict, 5, 0.05, T)};
    Isometry front = Isometry::Identity();
    front.translation() = Eigen::Vector3d(x, 0.01, 0.3);
    if (hidden) planes.push_back(render::solid_plane(front, 0.08, 0.08, 0.4f));
    render::RenderOptions o;
    o.noise_sigma = 1.5;
    o.blur_sigma_px = 0.6;
    return r.render(planes, o);
  }
};

TEST(Detector, FastMotionFallsBackToAWindowAndALostMarkerIsFoundAgain) {
  const OneMarker m;
  const render::Renderer r(m.camera);
  MarkerDetector d(m.dict);
  // x positions: slow, a 20 px jump, hidden for two frames, back.
  const double xs[] = {0.0, 0.002, 0.004, 0.02, 0.022, 0.024, 0.026, 0.028, 0.030};
  const bool hidden[] = {false, false, false, false, false, true, true, false, false};
  std::vector<size_t> found;
  for (int i = 0; i < 9; ++i) found.push_back(d.detect(m.frame(xs[i], hidden[i], r)).size());
  EXPECT_EQ(found, (std::vector<size_t>{1, 1, 1, 1, 1, 0, 0, 1, 1}));
  EXPECT_GE(d.stats().window_searches, 1u);
  EXPECT_GE(d.stats().tracked, 3u);
}

TEST(Detector, NeedsAGreyImage) {
  MarkerDetector d(dictionary_by_name("DICT_4X4_50"));
  EXPECT_DP_ERROR(d.detect(cv::Mat(10, 10, CV_8UC3)), DP_ERR_INVALID_ARGUMENT, "single-channel");
  EXPECT_DP_ERROR(d.detect(cv::Mat()), DP_ERR_INVALID_ARGUMENT, "non-empty");
  EXPECT_DP_ERROR(corner_refinement_from_name("sub-pixel"), DP_ERR_UNKNOWN_NAME, "edges, none");
}

TEST(Detector, BlankFramesHaveNoMarkers) {
  MarkerDetector d(dictionary_by_name("DICT_4X4_50"));
  EXPECT_TRUE(d.detect(cv::Mat(480, 640, CV_8UC1, cv::Scalar(128))).empty());
  EXPECT_TRUE(d.detect(cv::Mat(480, 640, CV_8UC1, cv::Scalar(0))).empty());
}

}  // namespace
}  // namespace dp::vision
