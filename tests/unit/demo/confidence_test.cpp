// Per-pose confidence: weighted fits (against identities that must hold exactly), and
// ranking that skips or down-weights poorly tracked poses -- checked on a tracker-like
// demonstration with glitch frames that an unweighted ranking falls for.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "demo/curve_fit.hpp"
#include "demo/ranking.hpp"
#include "demo_data.hpp"

namespace {

using dp_test::expect_error;

std::vector<double> linspace(double a, double b, size_t n) {
  std::vector<double> v(n);
  for (size_t i = 0; i < n; ++i)
    v[i] = a + (b - a) * static_cast<double>(i) / static_cast<double>(n - 1);
  return v;
}

std::vector<double> noisy_wave(const std::vector<double> &t, uint64_t seed) {
  dp_test::Gaussian g(seed);
  std::vector<double> y(t.size());
  for (size_t i = 0; i < t.size(); ++i) y[i] = std::sin(2.0 * t[i]) + 0.3 * t[i] + g(0.05);
  return y;
}

// ------------------------------------------------------------------ weighted fits ---

// A weight of 2 is the same point given twice: the least-squares problems are equal.
TEST(WeightedPolynomial, IntegerWeightEqualsRepeatedPoints) {
  const std::vector<double> t = linspace(0, 3, 40);
  const std::vector<double> y = noisy_wave(t, 3);
  std::vector<double> w(t.size(), 1.0);
  w[5] = 2, w[17] = 3, w[30] = 2;
  // The repeated points as separate points (time shifted by 1e-12 s: times must grow;
  // a degree-5 polynomial moves by about 1e-11 over that).
  std::vector<double> tr, yr;
  for (size_t i = 0; i < t.size(); ++i)
    for (int k = 0; k < static_cast<int>(w[i]); ++k)
      tr.push_back(t[i] + 1e-12 * k), yr.push_back(y[i]);
  const auto weighted = dp::fit_polynomial(t, y, 5, {}, w);
  const auto repeated = dp::fit_polynomial(tr, yr, 5);
  const auto plain = dp::fit_polynomial(t, y, 5);
  double differs_from_plain = 0;
  for (double x : linspace(0, 3, 31)) {
    EXPECT_NEAR(weighted->evaluate(x, 0), repeated->evaluate(x, 0), 1e-9) << x;
    EXPECT_NEAR(weighted->evaluate(x, 1), repeated->evaluate(x, 1), 1e-8) << x;
    differs_from_plain =
        std::max(differs_from_plain, std::abs(weighted->evaluate(x, 0) - plain->evaluate(x, 0)));
  }
  EXPECT_GT(differs_from_plain, 1e-4);  // the weights did change the fit
}

// Equal weights c scale the data term: the minimiser is the unweighted one of lambda / c.
TEST(WeightedSpline, ConstantWeightEqualsScaledSmoothing) {
  const std::vector<double> t = linspace(0, 3, 60);
  const std::vector<double> y = noisy_wave(t, 4);
  for (double lambda : {1e-3, 0.5, 20.0}) {
    const double c = 4.0;
    const auto weighted =
        dp::fit_smoothing_spline(t, y, lambda, {}, std::vector<double>(t.size(), c));
    const auto scaled = dp::fit_smoothing_spline(t, y, lambda / c);
    for (double x : linspace(0, 3, 25)) {
      EXPECT_NEAR(weighted->evaluate(x, 0), scaled->evaluate(x, 0), 1e-9) << lambda << " " << x;
      EXPECT_NEAR(weighted->evaluate(x, 1), scaled->evaluate(x, 1), 1e-7) << lambda << " " << x;
    }
  }
}

// Unit weights are the unweighted fit bit for bit (existing results do not move).
TEST(WeightedFits, UnitWeightsAreBitIdentical) {
  const std::vector<double> t = linspace(0, 2, 50);
  const std::vector<double> y = noisy_wave(t, 5);
  const std::vector<double> ones(t.size(), 1.0);
  const auto s1 = dp::fit_smoothing_spline(t, y, 0.01),
             s2 = dp::fit_smoothing_spline(t, y, 0.01, {}, ones);
  for (double x : linspace(0, 2, 17)) EXPECT_EQ(s1->evaluate(x, 1), s2->evaluate(x, 1)) << x;
}

// The weighted spline minimises its weighted objective: nudging the fitted values
// (as a spline through the nudged values would) never lowers it. Checked through the
// normal equations' consequence at the knots: residuals w_i (y_i - f_i) sum to zero
// and are orthogonal to t (the linear part the penalty does not see).
TEST(WeightedSpline, WeightedResidualsAreOrthogonalToLines) {
  const std::vector<double> t = linspace(0, 3, 45);
  const std::vector<double> y = noisy_wave(t, 6);
  dp_test::Gaussian g(7);
  std::vector<double> w(t.size());
  for (double &v : w) v = 0.05 + g.uniform();
  const auto f = dp::fit_smoothing_spline(t, y, 0.2, {}, w);
  double s0 = 0, s1 = 0, scale = 0;
  for (size_t i = 0; i < t.size(); ++i) {
    const double r = w[i] * (y[i] - f->evaluate(t[i], 0));
    s0 += r, s1 += r * t[i], scale += std::abs(r) * (1 + t[i]);
  }
  EXPECT_LT(std::abs(s0), 1e-9 * scale);
  EXPECT_LT(std::abs(s1), 1e-9 * scale);
  // Unweighted residuals of the weighted fit are not orthogonal: the weights matter.
  double u0 = 0;
  for (size_t i = 0; i < t.size(); ++i) u0 += y[i] - f->evaluate(t[i], 0);
  EXPECT_GT(std::abs(u0), 1e-6);
}

TEST(WeightedFits, BadWeightsAreNamed) {
  const std::vector<double> t = linspace(0, 1, 10), y(10, 1.0);
  std::vector<double> w(10, 1.0);
  expect_error([&] { dp::fit_polynomial(t, y, 2, {}, std::vector<double>(9, 1.0)); },
               DP_ERR_INVALID_ARGUMENT, "9 weights for 10 points");
  w[4] = 0;
  expect_error([&] { dp::fit_smoothing_spline(t, y, 0.1, {}, w); }, DP_ERR_OUT_OF_RANGE,
               "weight 4 is not > 0");
  w[4] = NAN;
  expect_error([&] { dp::fit_polynomial(t, y, 2, {}, w); }, DP_ERR_NOT_FINITE, "weight 4");
}

// ------------------------------------------------------------------ ranking ---

// A real tracker's recording of the L insertion (paper, Fig. 4): the fast pitch turn
// near 43 % of the motion, plus four glitch frames early on where a mirrored marker
// solution flips pitch by 0.5 rad (what an ambiguous planar pose does), each reported
// with a low confidence as the tracker halves it for ambiguous fits.
struct GlitchedDemo {
  dp::Demo demo;
  std::vector<size_t> glitches;
  double turn_t;
};

GlitchedDemo glitched_insertion() {
  const double T = 4.0;
  const std::vector<double> t = dp_test::uniform_times(120);
  dp::Demo clean = dp_test::demo_from_profile(t, dp_test::l_insertion(T, 2e-4, 2e-3, 9));
  GlitchedDemo g{clean, {20, 21, 35, 36}, 0.43 * T};
  std::vector<double> confidence(t.size());
  dp_test::Gaussian noise(11);
  for (double &c : confidence) c = 0.8 + 0.15 * noise.uniform();
  for (size_t i : g.glitches) {
    double *p = &g.demo.poses7[7 * i + 3];
    const Eigen::Quaterniond q(p[0], p[1], p[2], p[3]);
    const Eigen::Quaterniond flipped =
        q * Eigen::Quaterniond(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitY()));
    p[0] = flipped.w(), p[1] = flipped.x(), p[2] = flipped.y(), p[3] = flipped.z();
    confidence[i] = 0.1;
  }
  g.demo = dp::make_demo(g.demo.poses7.data(), t.data(), t.size(), "poses7", confidence.data());
  return g;
}

dp_rank_def pitch_spline() {
  dp_rank_def def;
  dp_rank_def_init(&def);
  def.coordinate = DP_COORD_PITCH;
  def.fit = DP_FIT_SPLINE;
  return def;  // the default smoothing, 1e-2
}

bool is_glitch(const GlitchedDemo &g, size_t i) {
  return std::find(g.glitches.begin(), g.glitches.end(), i) != g.glitches.end();
}

// What the feature is for: unweighted, the glitches rank first; left out or weighted
// down, the best key pose is the real turn.
TEST(ConfidenceRanking, GlitchFramesNoLongerRankFirst) {
  const GlitchedDemo g = glitched_insertion();
  dp_rank_def def = pitch_spline();
  def.weight_by_confidence = 0;
  const dp::Ranking plain = dp::rank_demo(g.demo, def);
  // Fooled: its best pose lies next to the glitches (t = 1.37 s here), not at the turn.
  EXPECT_GT(std::abs(plain.keyposes[0].t - g.turn_t), 0.25)
      << "unweighted best at t = " << plain.keyposes[0].t;
  def.fit = DP_FIT_POLYNOMIAL;  // the paper's fit is fooled too (it ranks an end first)
  EXPECT_GT(std::abs(dp::rank_demo(g.demo, def).keyposes[0].t - g.turn_t), 0.25);
  def.weight_by_confidence = 1;
  EXPECT_NEAR(dp::rank_demo(g.demo, def).keyposes[0].t, g.turn_t, 0.1);
  def.fit = DP_FIT_SPLINE;
  def.weight_by_confidence = 0;

  def.min_confidence = 0.5;
  const dp::Ranking skipped = dp::rank_demo(g.demo, def);
  ASSERT_EQ(skipped.keyposes.size(), g.demo.size() - g.glitches.size());
  for (const dp::KeyPose &k : skipped.keyposes) EXPECT_FALSE(is_glitch(g, k.index)) << k.index;
  EXPECT_NEAR(skipped.keyposes[0].t, g.turn_t, 0.1);

  def.min_confidence = 0;
  def.weight_by_confidence = 1;
  const dp::Ranking weighted = dp::rank_demo(g.demo, def);
  EXPECT_EQ(weighted.keyposes.size(), g.demo.size());
  EXPECT_NEAR(weighted.keyposes[0].t, g.turn_t, 0.1);
}

TEST(ConfidenceRanking, KeyPosesKeepTheirDemonstrationIndexAndValues) {
  const GlitchedDemo g = glitched_insertion();
  dp_rank_def def = pitch_spline();
  def.min_confidence = 0.5;
  const dp::Ranking r = dp::rank_demo(g.demo, def);
  const std::vector<double> pitch = dp::coordinate_series(g.demo, DP_COORD_PITCH);
  for (const dp::KeyPose &k : r.keyposes) {
    ASSERT_LT(k.index, g.demo.size());
    EXPECT_EQ(k.t, g.demo.times[k.index]);
    EXPECT_EQ(k.value, pitch[k.index]);
    EXPECT_NEAR(k.fitted, r.curve->evaluate(k.t, 0), 1e-12);
  }
}

TEST(ConfidenceRanking, WithoutConfidencesTheOptionsChangeNothing) {
  const auto demo =
      dp_test::demo_from_profile(dp_test::uniform_times(90), dp_test::l_insertion(3.0));
  ASSERT_FALSE(demo.has_confidence());
  dp_rank_def def = pitch_spline();
  const dp::Ranking a = dp::rank_demo(demo, def);
  def.min_confidence = 0.9;
  def.weight_by_confidence = 0;
  const dp::Ranking b = dp::rank_demo(demo, def);
  ASSERT_EQ(a.keyposes.size(), b.keyposes.size());
  for (size_t i = 0; i < a.keyposes.size(); ++i) {
    EXPECT_EQ(a.keyposes[i].index, b.keyposes[i].index);
    EXPECT_EQ(a.keyposes[i].derivative, b.keyposes[i].derivative);
  }
}

TEST(ConfidenceRanking, TooFewLeftAndBadThresholdsAreNamed) {
  const GlitchedDemo g = glitched_insertion();
  dp_rank_def def = pitch_spline();
  def.min_confidence = 0.99;  // above every pose
  expect_error([&] { dp::rank_demo(g.demo, def); }, DP_ERR_TOO_FEW_POSES,
               "120 more are below def->min_confidence");
  def.min_confidence = 1.5;
  expect_error([&] { dp::rank_demo(g.demo, def); }, DP_ERR_OUT_OF_RANGE,
               "def->min_confidence is 1.5");
  def.min_confidence = NAN;
  expect_error([&] { dp::rank_demo(g.demo, def); }, DP_ERR_NOT_FINITE, "def->min_confidence");
}

TEST(DemoConfidence, ValuesAreValidated) {
  const double poses[14] = {0, 0, 0, 1, 0, 0, 0, 0.1, 0, 0, 1, 0, 0, 0};
  const double bad[2] = {0.5, 1.2}, nan[2] = {NAN, 0.5}, ok[2] = {0, 1};
  expect_error([&] { dp::make_demo(poses, nullptr, 2, "poses7", bad); }, DP_ERR_OUT_OF_RANGE,
               "confidence[1] (poses7[1]) is 1.2");
  expect_error([&] { dp::make_demo(poses, nullptr, 2, "poses7", nan); }, DP_ERR_NOT_FINITE,
               "confidence[0]");
  const dp::Demo d = dp::make_demo(poses, nullptr, 2, "poses7", ok);
  EXPECT_TRUE(d.has_confidence());
  EXPECT_EQ(d.confidence_at(0), 0.0);
  EXPECT_EQ(d.confidence_at(1), 1.0);
}

}  // namespace
