// Key-pose ranking: coordinate series (unwrapping, geodesic angle), DP_COORD_AUTO,
// ordering and tie break, the filled Ranking, and every bad dp_rank_def field.
#include "demo/ranking.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/log.hpp"
#include "demo_data.hpp"

namespace {

using dp_test::kPi;

// Collects the library's warnings while it lives (the log sink is process-wide; the
// tests of this program run one at a time).
class WarningCapture {
 public:
  WarningCapture() {
    lines().clear();
    dp::set_log_sink(&WarningCapture::sink, nullptr, DP_LOG_WARNING);
  }
  ~WarningCapture() { dp::set_log_sink(nullptr, nullptr, DP_LOG_WARNING); }
  std::vector<std::string> take() {
    std::lock_guard<std::mutex> lock(mutex());
    return std::move(lines());
  }

 private:
  static std::mutex &mutex() {
    static std::mutex m;
    return m;
  }
  static std::vector<std::string> &lines() {
    static std::vector<std::string> v;
    return v;
  }
  static void sink(int32_t, const char *message, void *) {
    std::lock_guard<std::mutex> lock(mutex());
    lines().emplace_back(message);
  }
};

dp_rank_def defaults() {
  dp_rank_def def;
  dp_rank_def_init(&def);
  return def;
}

// Holds every coordinate still (at 0.1, 0.2, ...) except coordinate `index` (0 = x .. 5 = yaw),
// which follows f.
dp_test::Profile one_coordinate(int index, std::function<double(double)> f) {
  return [=](double t, double c[6]) {
    for (int k = 0; k < 6; ++k) c[k] = 0.1 * (k + 1);
    c[index] = f(t);
  };
}

void expect_descending_with_ties_by_index(const dp::Ranking &r) {
  for (size_t i = 1; i < r.keyposes.size(); ++i) {
    const double a = std::abs(r.keyposes[i - 1].derivative), b = std::abs(r.keyposes[i].derivative);
    ASSERT_GE(a, b) << "rank " << i;
    if (a == b) {
      ASSERT_LT(r.keyposes[i - 1].index, r.keyposes[i].index) << "rank " << i;
    }
  }
}

// ------------------------------------------------------------ coordinate series ---

TEST(CoordinateSeries, PositionsAreCopied) {
  const auto demo = dp_test::demo_from_profile(dp_test::uniform_times(20), dp_test::l_insertion(1));
  for (int c = DP_COORD_X; c <= DP_COORD_Z; ++c) {
    const auto v = dp::coordinate_series(demo, c);
    for (size_t i = 0; i < demo.size(); ++i) EXPECT_EQ(v[i], demo.poses7[7 * i + c - 1]);
  }
}

TEST(CoordinateSeries, RpyMatchesTheProfileAwayFromWraps) {
  const auto t = dp_test::uniform_times(50);
  const auto demo = dp_test::demo_from_profile(t, dp_test::l_insertion(t.back()));
  const auto truth = dp_test::l_insertion(t.back());
  for (int c = DP_COORD_ROLL; c <= DP_COORD_YAW; ++c) {
    const auto v = dp::coordinate_series(demo, c);
    for (size_t i = 0; i < t.size(); ++i) {
      double p[6];
      truth(t[i], p);
      EXPECT_NEAR(v[i], p[c - 1], 1e-12) << "coordinate " << c << " pose " << i;
    }
  }
}

TEST(CoordinateSeries, YawAcrossPlusMinusPiIsUnwrapped) {
  // Yaw ramps from 2.6 to 3.8 rad: dp_quat_to_rpy jumps from +pi to -pi halfway.
  const auto t = dp_test::uniform_times(90);
  const double rate = 1.2 / t.back();
  for (double sign : {1.0, -1.0}) {
    const auto demo = dp_test::demo_from_profile(
        t, one_coordinate(5, [=](double x) { return sign * (2.6 + rate * x); }));
    const auto v = dp::coordinate_series(demo, DP_COORD_YAW);
    for (size_t i = 1; i < t.size(); ++i)
      EXPECT_NEAR(v[i] - v[i - 1], sign * rate * (t[i] - t[i - 1]), 1e-12) << i;

    // No derivative spike: the fitted rate is the ramp's everywhere.
    dp_rank_def def = defaults();
    def.coordinate = DP_COORD_YAW;
    for (int fit : {DP_FIT_POLYNOMIAL, DP_FIT_SPLINE}) {
      def.fit = fit;
      const auto r = dp::rank_demo(demo, def);
      for (const auto &k : r.keyposes) EXPECT_NEAR(k.derivative, sign * rate, 1e-6 * rate);
    }
  }
}

TEST(CoordinateSeries, SeveralTurnsOfRollAreUnwrapped) {
  const auto t = dp_test::uniform_times(300);
  const auto demo =
      dp_test::demo_from_profile(t, one_coordinate(3, [](double x) { return -1.0 + 3.0 * x; }));
  const auto v = dp::coordinate_series(demo, DP_COORD_ROLL);
  for (size_t i = 0; i < t.size(); ++i) EXPECT_NEAR(v[i], -1.0 + 3.0 * t[i], 1e-9) << i;
  EXPECT_GT(v.back() - v.front(), 4 * kPi);
}

TEST(CoordinateSeries, AngleIsGeodesicFromTheFirstPoseWhateverTheQuaternionSign) {
  const Eigen::Vector3d axis = Eigen::Vector3d(1, -2, 0.5).normalized();
  const Eigen::Quaterniond q0(Eigen::AngleAxisd(0.7, Eigen::Vector3d(0, 0, 1)));
  const size_t n = 40;
  std::vector<double> poses(7 * n), times(n), expected(n);
  for (size_t i = 0; i < n; ++i) {
    expected[i] = kPi * static_cast<double>(i) / (n - 1);  // 0 .. pi
    Eigen::Quaterniond q = q0 * Eigen::Quaterniond(Eigen::AngleAxisd(expected[i], axis));
    if (i % 3 == 1) q.coeffs() = -q.coeffs();  // the same rotation, other sign
    double *p = &poses[7 * i];
    p[0] = p[1] = p[2] = 0;
    p[3] = q.w(), p[4] = q.x(), p[5] = q.y(), p[6] = q.z();
    times[i] = 0.1 * i;
  }
  const auto demo = dp::make_demo(poses.data(), times.data(), n);
  const auto v = dp::coordinate_series(demo, DP_COORD_ANGLE);
  for (size_t i = 0; i < n; ++i) {
    EXPECT_NEAR(v[i], expected[i], 1e-7) << i;
    EXPECT_GE(v[i], 0.0);
    EXPECT_LE(v[i], kPi);
  }
}

TEST(CoordinateSeries, AutoHasNoSeries) {
  const auto demo = dp_test::demo_from_profile(dp_test::uniform_times(5), dp_test::l_insertion(1));
  EXPECT_THROW(dp::coordinate_series(demo, DP_COORD_AUTO), dp::Error);
}

// ----------------------------------------------------------------------- auto ---

TEST(Auto, PicksPitchForAnLInsertion) {
  for (int fit : {DP_FIT_POLYNOMIAL, DP_FIT_SPLINE}) {
    for (uint64_t seed : {1, 2, 3}) {
      const auto t = dp_test::uniform_times(240);
      const auto demo =
          dp_test::demo_from_profile(t, dp_test::l_insertion(t.back(), 0.0005, 0.005, seed));
      dp_rank_def def = defaults();
      def.fit = fit;
      def.smoothing = 1e-2;
      const auto r = dp::rank_demo(demo, def);
      EXPECT_EQ(r.coordinate, DP_COORD_PITCH) << "fit " << fit << " seed " << seed;
      // The first key pose lies in the sharp rotation (u = 0.43 +- 0.1).
      const double u = r.keyposes[0].t / t.back();
      EXPECT_NEAR(u, 0.43, 0.1) << "fit " << fit << " seed " << seed;
    }
  }
}

TEST(Auto, PicksZWhenTheInsertionIsTheSharpPart) {
  const auto t = dp_test::uniform_times(200);
  const auto demo = dp_test::demo_from_profile(t, [&](double x, double c[6]) {
    const double u = x / t.back();
    c[0] = 0.05 * u, c[1] = 0.0, c[2] = 0.04 * dp_test::sigmoid((0.6 - u) / 0.02);
    c[3] = 0.0, c[4] = 0.2 * u, c[5] = 0.1;
  });
  EXPECT_EQ(dp::rank_demo(demo, defaults()).coordinate, DP_COORD_Z);
}

TEST(Auto, SkipsCoordinatesThatBarelyMove) {
  // Yaw changes abruptly but only by 0.03 rad (< min_range_rad): x wins.
  const auto t = dp_test::uniform_times(100);
  const auto demo = dp_test::demo_from_profile(t, [&](double x, double c[6]) {
    const double u = x / t.back();
    c[0] = 0.05 * u * u, c[1] = c[2] = c[3] = c[4] = 0.0;
    c[5] = 0.03 * dp_test::sigmoid((u - 0.5) / 0.02);
  });
  dp_rank_def def = defaults();
  EXPECT_EQ(dp::rank_demo(demo, def).coordinate, DP_COORD_X);
  def.min_range_rad = 0.01;  // now yaw qualifies, and its change is far more concentrated
  EXPECT_EQ(dp::rank_demo(demo, def).coordinate, DP_COORD_YAW);
}

TEST(Auto, FallsBackToTheWidestSpanWhenNothingQualifies) {
  // x spans 4 mm (0.04 "rad" at 0.1 m/rad), yaw 0.03 rad, both under the thresholds.
  const auto t = dp_test::uniform_times(60);
  const auto demo = dp_test::demo_from_profile(t, [&](double x, double c[6]) {
    const double u = x / t.back();
    c[0] = 0.004 * u, c[1] = c[2] = c[3] = c[4] = 0.0, c[5] = 0.03 * u * u * u;
  });
  dp_rank_def def = defaults();
  WarningCapture warnings;
  EXPECT_EQ(dp::rank_demo(demo, def).coordinate, DP_COORD_X);
  def.min_range_m = 0.5;
  def.min_range_rad = 0.5;
  EXPECT_EQ(dp::rank_demo(demo, def).coordinate, DP_COORD_X);
  // The ranking of a demonstration this still reflects noise: each call says so, naming
  // the thresholds and the coordinate it fell back to.
  const std::vector<std::string> lines = warnings.take();
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_NE(lines[0].find("no coordinate of the demonstration spans min_range_m (0.005 m)"),
            std::string::npos)
      << lines[0];
  EXPECT_NE(lines[1].find("ranked by the widest, x (span 0.004 m)"), std::string::npos) << lines[1];
}

TEST(Auto, NoWarningWhenACoordinateQualifies) {
  const auto t = dp_test::uniform_times(60);
  const auto demo = dp_test::demo_from_profile(t, [&](double x, double c[6]) {
    c[0] = 0.05 * x / t.back(), c[1] = c[2] = c[3] = c[4] = c[5] = 0.0;
  });
  WarningCapture warnings;
  EXPECT_EQ(dp::rank_demo(demo, defaults()).coordinate, DP_COORD_X);
  EXPECT_TRUE(warnings.take().empty());
}

TEST(Auto, TiesGoToTheEarlierCoordinate) {
  const auto t = dp_test::uniform_times(50);
  const auto demo = dp_test::demo_from_profile(t, [](double x, double c[6]) {
    c[0] = c[1] = c[2] = 0.02 * std::sin(x);
    c[3] = c[4] = c[5] = 0.0;
  });
  EXPECT_EQ(dp::rank_demo(demo, defaults()).coordinate, DP_COORD_X);
  // A motionless demonstration: nothing qualifies, all spans are 0, x it is.
  const auto still = dp_test::demo_from_profile(
      t, [](double, double c[6]) { c[0] = c[1] = c[2] = c[3] = c[4] = c[5] = 0; });
  EXPECT_EQ(dp::rank_demo(still, defaults()).coordinate, DP_COORD_X);
}

// -------------------------------------------------------------------- ranking ---

TEST(Ranking, EqualDerivativesKeepTheirIndexOrder) {
  // A straight ramp fitted with degree 1 (first derivative) or a parabola with degree 2
  // (second derivative) has exactly the same D_n at every pose.
  const auto t = dp_test::jittered_times(33, 4);
  dp_rank_def def = defaults();
  def.coordinate = DP_COORD_Y;
  for (int order : {1, 2}) {
    const auto demo = dp_test::demo_from_profile(
        t, one_coordinate(1, [&](double x) { return order == 1 ? 0.3 * x : 0.2 * x * x; }));
    def.degree = order;
    def.derivative = order;
    const auto r = dp::rank_demo(demo, def);
    ASSERT_EQ(r.keyposes.size(), t.size());
    for (size_t i = 0; i < t.size(); ++i) {
      EXPECT_EQ(r.keyposes[i].index, i) << "order " << order;
      EXPECT_EQ(r.keyposes[i].derivative, r.keyposes[0].derivative);
    }
    EXPECT_NEAR(r.keyposes[0].derivative, order == 1 ? 0.3 : 0.4, 1e-9);
  }
}

TEST(Ranking, OrderIsByDescendingMagnitudeThenIndex) {
  const auto t = dp_test::uniform_times(120);
  const auto demo = dp_test::demo_from_profile(t, dp_test::l_insertion(t.back(), 0.001, 0.01, 9));
  for (int fit : {DP_FIT_POLYNOMIAL, DP_FIT_SPLINE})
    for (int order : {1, 2}) {
      dp_rank_def def = defaults();
      def.fit = fit;
      def.derivative = order;
      expect_descending_with_ties_by_index(dp::rank_demo(demo, def));
    }
}

TEST(Ranking, FillsEveryField) {
  const auto t = dp_test::jittered_times(150, 5);
  const auto demo = dp_test::demo_from_profile(t, dp_test::l_insertion(t.back(), 0.001, 0.01, 6));
  for (int fit : {DP_FIT_POLYNOMIAL, DP_FIT_SPLINE}) {
    dp_rank_def def = defaults();
    def.fit = fit;
    def.coordinate = DP_COORD_PITCH;
    def.derivative = 2;
    const auto r = dp::rank_demo(demo, def);
    EXPECT_EQ(r.coordinate, DP_COORD_PITCH);
    EXPECT_EQ(r.derivative_order, 2);
    EXPECT_EQ(r.times, demo.times);
    EXPECT_EQ(r.values, dp::coordinate_series(demo, DP_COORD_PITCH));
    ASSERT_TRUE(r.curve);
    ASSERT_EQ(r.keyposes.size(), demo.size());
    std::vector<bool> seen(demo.size(), false);
    double sq = 0;
    for (const auto &k : r.keyposes) {
      ASSERT_LT(k.index, demo.size());
      EXPECT_FALSE(seen[k.index]);
      seen[k.index] = true;
      EXPECT_EQ(k.t, t[k.index]);
      EXPECT_EQ(k.value, r.values[k.index]);
      EXPECT_DOUBLE_EQ(k.fitted, r.curve->evaluate(k.t, 0));
      EXPECT_DOUBLE_EQ(k.derivative, r.curve->evaluate(k.t, 2));
      sq += (k.value - k.fitted) * (k.value - k.fitted);
    }
    EXPECT_NEAR(r.fit_rms, std::sqrt(sq / demo.size()), 1e-15);
    EXPECT_GT(r.fit_rms, 0.002);  // the 0.01 rad noise is not interpolated
    EXPECT_LT(r.fit_rms, 0.05);
    expect_descending_with_ties_by_index(r);
  }
}

TEST(Ranking, SplineWorksWhereThePolynomialDegreeDoesNot) {
  // 5 poses: the default degree 7 is too high for a polynomial, irrelevant to a spline.
  const auto t = dp_test::uniform_times(5);
  const auto demo = dp_test::demo_from_profile(t, dp_test::l_insertion(t.back()));
  dp_rank_def def = defaults();
  def.fit = DP_FIT_SPLINE;
  EXPECT_EQ(dp::rank_demo(demo, def).keyposes.size(), 5u);
}

// -------------------------------------------------------------- bad def fields ---

void expect_rank_error(const dp::Demo &demo, const dp_rank_def &def, dp_status status,
                       const std::string &text) {
  try {
    dp::rank_demo(demo, def);
    ADD_FAILURE() << "expected status " << status << " mentioning '" << text << "'";
  } catch (const dp::Error &e) {
    EXPECT_EQ(e.status(), status) << e.what();
    EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
  }
}

TEST(RankDef, EveryBadFieldGivesItsStatus) {
  const auto t = dp_test::uniform_times(10);
  const auto demo = dp_test::demo_from_profile(t, dp_test::l_insertion(t.back()));
  const double nan = std::nan(""), inf = HUGE_VAL;
  struct Case {
    std::function<void(dp_rank_def &)> set;
    dp_status status;
    const char *text;
  };
  const Case cases[] = {
      {[](dp_rank_def &d) { d.coordinate = 8; }, DP_ERR_UNKNOWN_NAME, "def->coordinate is 8"},
      {[](dp_rank_def &d) { d.coordinate = -1; }, DP_ERR_UNKNOWN_NAME, "def->coordinate is -1"},
      {[](dp_rank_def &d) { d.fit = 0; }, DP_ERR_UNKNOWN_NAME, "def->fit is 0"},
      {[](dp_rank_def &d) { d.fit = 3; }, DP_ERR_UNKNOWN_NAME, "def->fit is 3"},
      {[](dp_rank_def &d) { d.degree = 0; }, DP_ERR_OUT_OF_RANGE, "def->degree is 0"},
      {[](dp_rank_def &d) { d.degree = 31; }, DP_ERR_OUT_OF_RANGE, "def->degree is 31"},
      {[](dp_rank_def &d) { d.degree = 12; }, DP_ERR_TOO_FEW_POSES,
       "def->degree is 12 but the demonstration has only 10 poses"},
      {[](dp_rank_def &d) { d.degree = 10; }, DP_ERR_TOO_FEW_POSES, "def->degree is 10"},
      {[](dp_rank_def &d) { d.derivative = 0; }, DP_ERR_OUT_OF_RANGE, "def->derivative is 0"},
      {[](dp_rank_def &d) { d.derivative = 3; }, DP_ERR_OUT_OF_RANGE, "def->derivative is 3"},
      {[](dp_rank_def &d) { d.smoothing = -1e-6; }, DP_ERR_OUT_OF_RANGE, "def->smoothing"},
      {[&](dp_rank_def &d) { d.smoothing = nan; }, DP_ERR_NOT_FINITE, "def->smoothing is NaN"},
      {[&](dp_rank_def &d) { d.smoothing = inf; }, DP_ERR_NOT_FINITE, "def->smoothing is infinite"},
      {[](dp_rank_def &d) { d.min_range_m = -0.1; }, DP_ERR_OUT_OF_RANGE, "def->min_range_m"},
      {[&](dp_rank_def &d) { d.min_range_m = nan; }, DP_ERR_NOT_FINITE, "def->min_range_m is NaN"},
      {[&](dp_rank_def &d) { d.min_range_m = -inf; }, DP_ERR_NOT_FINITE, "def->min_range_m"},
      {[](dp_rank_def &d) { d.min_range_rad = -1; }, DP_ERR_OUT_OF_RANGE, "def->min_range_rad"},
      {[&](dp_rank_def &d) { d.min_range_rad = nan; }, DP_ERR_NOT_FINITE, "def->min_range_rad"},
  };
  for (const Case &c : cases) {
    dp_rank_def def = defaults();
    c.set(def);
    SCOPED_TRACE(c.text);
    expect_rank_error(demo, def, c.status, c.text);
  }
  // Too few poses for a spline.
  const auto pair = dp_test::demo_from_profile(dp_test::uniform_times(2), dp_test::l_insertion(1));
  dp_rank_def def = defaults();
  def.fit = DP_FIT_SPLINE;
  expect_rank_error(pair, def, DP_ERR_TOO_FEW_POSES, "only 2 poses");
  def.fit = DP_FIT_POLYNOMIAL;
  def.degree = 1;
  EXPECT_EQ(dp::rank_demo(pair, def).keyposes.size(), 2u);  // a line through 2 poses is fine
}

}  // namespace
