// The accuracy requirement on rendered ground truth: three cameras about 0.5 m from the
// parts, 30-50 mm markers, noise, blur, lighting changes and an occluding hand; the
// relative pose fixed_T_moving (G_T_L) within 1 mm and 0.5 degree (median).
#include <gtest/gtest.h>

#include <algorithm>

#include "synthetic_frames.hpp"
#include "test_support.hpp"
#include "vision/tracker.hpp"

namespace dp::vision {
namespace {

constexpr double kDeg = 180.0 / 3.14159265358979323846;

struct Errors {
  std::vector<double> mm, deg;
  double median(std::vector<double> v) const {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  }
  double max(const std::vector<double> &v) const { return *std::max_element(v.begin(), v.end()); }
};

Errors relative_errors(const Tracker &t, const render::Scenario &s) {
  Errors e;
  const RelativePoses rel = t.relative_poses("L", "G");
  for (size_t i = 0; i < rel.frames.size(); ++i) {
    const Isometry truth = s.truth_G_T_L(rel.frames[i]);
    e.mm.push_back(1000 * (rel.fixed_T_moving[i].translation() - truth.translation()).norm());
    e.deg.push_back(kDeg * rotation_distance(rel.fixed_T_moving[i], truth));
  }
  return e;
}

TEST(SyntheticAccuracy, ThreeCamerasGiveTheRelativePoseWithinAMillimetre) {
  const auto &r = test::insertion_frames();
  const auto &s = r.scenario;
  Tracker t(s.cameras, s.layout);
  for (size_t f = 0; f < r.images.size(); ++f)
    for (size_t c = 0; c < s.cameras.size(); ++c) t.push_frame(c, s.times[f], r.images[f][c]);
  t.flush();
  ASSERT_EQ(t.frames().size(), r.images.size());
  for (size_t f = 0; f < t.frames().size(); ++f) {
    const FrameResult &fr = t.frames()[f];
    EXPECT_EQ(fr.cameras.size(), 3u);
    EXPECT_DOUBLE_EQ(fr.t, s.times[f]);
    for (const ObjectEstimate &o : fr.objects) {
      ASSERT_TRUE(o.found) << "frame " << f;
      EXPECT_GE(o.cameras, 2) << "frame " << f;
      EXPECT_LT(o.rms_px, 1.0) << "frame " << f;
      EXPECT_GT(o.confidence, 0.5) << "frame " << f;
    }
  }
  const Errors e = relative_errors(t, s);
  ASSERT_EQ(e.mm.size(), r.images.size());
  EXPECT_LE(e.median(e.mm), 1.0);
  EXPECT_LE(e.median(e.deg), 0.5);
  // Far inside the requirement on clean synthetic data; a bound that catches a
  // regression long before the requirement would.
  EXPECT_LE(e.max(e.mm), 0.3);
  EXPECT_LE(e.max(e.deg), 0.2);
  RecordProperty("median_mm", std::to_string(e.median(e.mm)));
  RecordProperty("median_deg", std::to_string(e.median(e.deg)));
  RecordProperty("max_mm", std::to_string(e.max(e.mm)));
  RecordProperty("max_deg", std::to_string(e.max(e.deg)));

  // The demonstration holds the same poses with the frames' times.
  const Demo d = t.demo("L", "G");
  ASSERT_EQ(d.size(), r.images.size());
  EXPECT_TRUE(d.has_times);
  EXPECT_DOUBLE_EQ(d.times.back(), s.times.back());
}

TEST(SyntheticAccuracy, OneCameraAloneReportsOnlyWhatItSees) {
  const auto &r = test::insertion_frames();
  const auto &s = r.scenario;
  for (size_t c = 0; c < s.cameras.size(); ++c) {
    Tracker t({s.cameras[c]}, s.layout);
    for (size_t f = 0; f < r.images.size(); ++f) t.push_frame(0, s.times[f], r.images[f][c]);
    t.flush();
    for (size_t f = 0; f < t.frames().size(); ++f)
      for (size_t o = 0; o < 2; ++o) {
        const ObjectEstimate &est = t.frames()[f].objects[o];
        if (!est.found) continue;
        // A pose from one view: looser, but never made up.
        const Isometry truth = o == 0 ? s.world_T_L[f] : s.world_T_G[f];
        EXPECT_LT((est.world_T_object.translation() - truth.translation()).norm(), 0.003)
            << "camera " << c << " frame " << f;
        EXPECT_LT(rotation_distance(est.world_T_object, truth) * kDeg, 1.5)
            << "camera " << c << " frame " << f;
      }
    EXPECT_EQ(t.sightings(0, 1), r.images.size()) << "every camera sees G throughout";
  }
}

}  // namespace
}  // namespace dp::vision
