// Curve fits: exact recovery and conditioning of the Legendre/QR polynomial, and the
// smoothing spline against its defining properties (interpolation, the least-squares
// line limit, optimality of its objective, derivatives).
#include "demo/curve_fit.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <vector>

#include "core/error.hpp"
#include "demo_data.hpp"

namespace {

using dp::FittedCurve;
using dp_test::expect_error;

std::vector<double> linspace(double a, double b, size_t n) {
  std::vector<double> v(n);
  for (size_t i = 0; i < n; ++i) v[i] = a + (b - a) * static_cast<double>(i) / (n - 1);
  return v;
}

std::vector<double> map(const std::vector<double> &t, const std::function<double(double)> &f) {
  std::vector<double> v(t.size());
  for (size_t i = 0; i < t.size(); ++i) v[i] = f(t[i]);
  return v;
}

// sum a_k u^k with u = (t - c) / w, and its first two derivatives in t (Horner).
struct Poly {
  std::vector<double> a;
  double c, w;
  double operator()(double t, int order) const {
    const double u = (t - c) / w;
    double v = 0, d = 0, dd = 0;
    for (size_t k = a.size(); k-- > 0;) {
      dd = dd * u + 2 * d;
      d = d * u + v;
      v = v * u + a[k];
    }
    return order == 0 ? v : order == 1 ? d / w : dd / (w * w);
  }
};

Poly random_poly(int degree, double c, double w, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  Poly p{std::vector<double>(degree + 1), c, w};
  for (double &a : p.a) a = u(rng);
  return p;
}

double max_abs_error(const FittedCurve &f, const Poly &p, const std::vector<double> &t, int order) {
  std::vector<double> v(t.size());
  f.evaluate(t.data(), t.size(), order, v.data());
  double e = 0;
  for (size_t i = 0; i < t.size(); ++i) e = std::max(e, std::abs(v[i] - p(t[i], order)));
  return e;
}

// ---------------------------------------------------------------- polynomial ----

TEST(Polynomial, RecoversEveryPolynomialUpToItsDegree) {
  const auto t = linspace(0.0, 5.0, 60);
  const auto probe = linspace(-0.5, 5.5, 37);  // includes extrapolation
  for (int fit_degree : {1, 2, 3, 5, 7, 12}) {
    for (int true_degree = 0; true_degree <= fit_degree; ++true_degree) {
      const Poly p = random_poly(true_degree, 2.0, 2.5, 100 * fit_degree + true_degree);
      const auto fit = dp::fit_polynomial(t, map(t, [&](double x) { return p(x, 0); }), fit_degree);
      SCOPED_TRACE("fit degree " + std::to_string(fit_degree) + ", data degree " +
                   std::to_string(true_degree));
      EXPECT_LT(max_abs_error(*fit, p, probe, 0), 1e-10);
      EXPECT_LT(max_abs_error(*fit, p, probe, 1), 1e-9);
      EXPECT_LT(max_abs_error(*fit, p, probe, 2), 1e-8);
    }
  }
}

TEST(Polynomial, DerivativesMatchAnalyticOnes) {
  // A cubic with known coefficients: y = 2 - 3t + 0.5t^2 + 0.25t^3.
  const auto t = linspace(-1.0, 3.0, 25);
  const auto y = map(t, [](double x) { return 2 - 3 * x + 0.5 * x * x + 0.25 * x * x * x; });
  const auto fit = dp::fit_polynomial(t, y, 3);
  for (double x : {-1.0, 0.0, 0.7, 2.2, 3.0}) {
    EXPECT_NEAR(fit->evaluate(x, 0), 2 - 3 * x + 0.5 * x * x + 0.25 * x * x * x, 1e-12);
    EXPECT_NEAR(fit->evaluate(x, 1), -3 + x + 0.75 * x * x, 1e-12);
    EXPECT_NEAR(fit->evaluate(x, 2), 1 + 1.5 * x, 1e-12);
  }
}

TEST(Polynomial, DegreeOneIsTheLeastSquaresLine) {
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0, 0.3);
  const auto t = linspace(10.0, 14.0, 41);
  std::vector<double> y = map(t, [&](double x) { return 1.5 * x - 4 + noise(rng); });
  // Closed form: slope = cov(t, y) / var(t).
  double mt = 0, my = 0;
  for (size_t i = 0; i < t.size(); ++i) mt += t[i] / t.size(), my += y[i] / t.size();
  double sty = 0, stt = 0;
  for (size_t i = 0; i < t.size(); ++i)
    sty += (t[i] - mt) * (y[i] - my), stt += (t[i] - mt) * (t[i] - mt);
  const double slope = sty / stt, intercept = my - slope * mt;
  const auto fit = dp::fit_polynomial(t, y, 1);
  for (double x : {10.0, 12.3, 14.0})
    EXPECT_NEAR(fit->evaluate(x, 0), intercept + slope * x, 1e-12);
  EXPECT_NEAR(fit->evaluate(11.0, 1), slope, 1e-12);
  EXPECT_EQ(fit->evaluate(11.0, 2), 0.0);
}

TEST(Polynomial, WellConditionedAtDegree20FarFromTimeZero) {
  // Monomials in raw t over [1000, 1010] s are hopeless at degree 20 (t^20 ~ 1e60);
  // the scaled Legendre basis recovers the polynomial almost to rounding.
  const auto t = linspace(1000.0, 1010.0, 300);
  const Poly p = random_poly(20, 1005.0, 5.0, 2020);
  const auto fit = dp::fit_polynomial(t, map(t, [&](double x) { return p(x, 0); }), 20);
  const auto probe = linspace(1000.0, 1010.0, 101);
  EXPECT_LT(max_abs_error(*fit, p, probe, 0), 1e-9);
  EXPECT_LT(max_abs_error(*fit, p, probe, 1), 1e-7);
  EXPECT_LT(max_abs_error(*fit, p, probe, 2), 1e-5);

  // And a smooth non-polynomial signal is approximated to the truncation error.
  const auto fit_sin =
      dp::fit_polynomial(t, map(t, [](double x) { return std::sin(x - 1000); }), 20);
  for (double x : probe) {
    EXPECT_NEAR(fit_sin->evaluate(x, 0), std::sin(x - 1000), 1e-9);
    EXPECT_NEAR(fit_sin->evaluate(x, 1), std::cos(x - 1000), 1e-7);
  }
}

TEST(Polynomial, RejectsBadArguments) {
  const auto t = linspace(0, 1, 10);
  const auto y = map(t, [](double x) { return x * x; });
  expect_error([&] { dp::fit_polynomial(t, y, 0); }, DP_ERR_OUT_OF_RANGE, "degree is 0");
  expect_error([&] { dp::fit_polynomial(t, y, -3); }, DP_ERR_OUT_OF_RANGE, "degree is -3");
  expect_error([&] { dp::fit_polynomial(t, y, 31); }, DP_ERR_OUT_OF_RANGE, "1..30");
  expect_error([&] { dp::fit_polynomial(t, y, 10); }, DP_ERR_TOO_FEW_POSES, "got 10");
  expect_error([&] { dp::fit_polynomial({}, {}, 1); }, DP_ERR_TOO_FEW_POSES, "got 0");
  expect_error([&] { dp::fit_polynomial(t, {1, 2}, 1); }, DP_ERR_INVALID_ARGUMENT, "values");
  auto bad = y;
  bad[4] = std::nan("");
  expect_error([&] { dp::fit_polynomial(t, bad, 2); }, DP_ERR_NOT_FINITE, "point 4");
  auto back = t;
  back[6] = back[5];
  expect_error([&] { dp::fit_polynomial(back, y, 2); }, DP_ERR_BAD_TIMESTAMPS, "time 6");
  const auto fit = dp::fit_polynomial(t, y, 2);
  expect_error([&] { fit->evaluate(0.5, 3); }, DP_ERR_OUT_OF_RANGE, "order is 3");
}

// ------------------------------------------------------------------- spline -----

// The spline objective for given knot values: the interpolating (lambda = 0) natural
// spline through f is the unique natural spline with those values, and the integral of
// its piecewise-linear second derivative squared is exact per interval.
double spline_objective(const std::vector<double> &t, const std::vector<double> &y,
                        const std::vector<double> &f, double lambda) {
  const auto s = dp::fit_smoothing_spline(t, f, 0.0);
  std::vector<double> g(t.size());
  s->evaluate(t.data(), t.size(), 2, g.data());
  double j = 0;
  for (size_t i = 0; i < t.size(); ++i) j += (y[i] - f[i]) * (y[i] - f[i]);
  for (size_t i = 0; i + 1 < t.size(); ++i)
    j += lambda * (t[i + 1] - t[i]) / 3 * (g[i] * g[i] + g[i] * g[i + 1] + g[i + 1] * g[i + 1]);
  return j;
}

struct Noisy {
  std::vector<double> t, y;
};

Noisy noisy_data(size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(0.6, 1.4);
  std::normal_distribution<double> noise(0, 0.05);
  Noisy d;
  double t = 0;
  for (size_t i = 0; i < n; ++i) {
    d.t.push_back(t);
    d.y.push_back(std::sin(2 * t) + 0.3 * t + noise(rng));
    t += 0.05 * jitter(rng);  // non-uniform spacing
  }
  return d;
}

TEST(Spline, ZeroSmoothingInterpolates) {
  const Noisy d = noisy_data(57, 1);
  const auto s = dp::fit_smoothing_spline(d.t, d.y, 0.0);
  std::vector<double> f(d.t.size()), g(d.t.size());
  s->evaluate(d.t.data(), d.t.size(), 0, f.data());
  s->evaluate(d.t.data(), d.t.size(), 2, g.data());
  for (size_t i = 0; i < d.t.size(); ++i) EXPECT_NEAR(f[i], d.y[i], 1e-12) << i;
  // Natural end conditions.
  EXPECT_NEAR(g.front(), 0.0, 1e-12);
  EXPECT_NEAR(g.back(), 0.0, 1e-12);
  // C2 at interior knots: first and second derivative continuous across each knot.
  for (size_t i = 1; i + 1 < d.t.size(); ++i) {
    const double e = 1e-7;
    EXPECT_NEAR(s->evaluate(d.t[i] - e, 1), s->evaluate(d.t[i] + e, 1), 1e-4) << i;
    EXPECT_NEAR(s->evaluate(d.t[i] - e, 2), s->evaluate(d.t[i] + e, 2), 1e-3) << i;
  }
}

TEST(Spline, ReproducesLinesForAnySmoothing) {
  const auto t = linspace(2.0, 3.0, 30);
  const auto y = map(t, [](double x) { return 4 - 2.5 * x; });
  for (double lambda : {0.0, 1e-3, 1.0, 1e3, 1e9}) {
    const auto s = dp::fit_smoothing_spline(t, y, lambda);
    for (double x : {1.5, 2.0, 2.41, 3.0, 3.7}) {
      EXPECT_NEAR(s->evaluate(x, 0), 4 - 2.5 * x, 1e-9) << lambda;
      EXPECT_NEAR(s->evaluate(x, 1), -2.5, 1e-8) << lambda;
      EXPECT_NEAR(s->evaluate(x, 2), 0.0, 1e-6) << lambda;
    }
  }
}

TEST(Spline, LargeSmoothingTendsToTheLeastSquaresLine) {
  const Noisy d = noisy_data(80, 2);
  const size_t n = d.t.size();
  double mt = 0, my = 0;
  for (size_t i = 0; i < n; ++i) mt += d.t[i] / n, my += d.y[i] / n;
  double sty = 0, stt = 0;
  for (size_t i = 0; i < n; ++i)
    sty += (d.t[i] - mt) * (d.y[i] - my), stt += (d.t[i] - mt) * (d.t[i] - mt);
  const double slope = sty / stt;
  // The residual sum of squares grows with lambda (the fit gives up detail) and, in
  // the asymptotic regime, the distance to the least-squares line falls like 1/lambda.
  double previous_rss = -1, previous_dist = 1e300;
  for (double lambda : {0.0, 1e-3, 1e-2, 1e-1, 1.0, 1e2, 1e4, 1e6, 1e8}) {
    const auto s = dp::fit_smoothing_spline(d.t, d.y, lambda);
    double rss = 0, dist = 0;
    for (size_t i = 0; i < n; ++i) {
      const double f = s->evaluate(d.t[i], 0);
      rss += (d.y[i] - f) * (d.y[i] - f);
      dist = std::max(dist, std::abs(f - (my + slope * (d.t[i] - mt))));
    }
    EXPECT_GT(rss, previous_rss) << "lambda " << lambda;
    if (lambda >= 1e4) {
      EXPECT_LT(dist, 0.05 * previous_dist) << "lambda " << lambda;
    }
    previous_rss = rss;
    previous_dist = dist;
  }
  EXPECT_LT(previous_dist, 1e-5);
}

TEST(Spline, MinimisesItsObjective) {
  const Noisy d = noisy_data(40, 3);
  std::mt19937 rng(4);
  std::normal_distribution<double> dir(0, 1);
  for (double lambda : {1e-4, 1e-2, 1.0}) {
    const auto s = dp::fit_smoothing_spline(d.t, d.y, lambda);
    std::vector<double> f(d.t.size());
    s->evaluate(d.t.data(), d.t.size(), 0, f.data());
    const double best = spline_objective(d.t, d.y, f, lambda);
    for (int trial = 0; trial < 20; ++trial) {
      std::vector<double> p = f;
      for (double &v : p) v += 1e-3 * dir(rng);
      EXPECT_GT(spline_objective(d.t, d.y, p, lambda), best) << lambda << " trial " << trial;
    }
  }
}

TEST(Spline, DerivativesMatchFiniteDifferences) {
  const Noisy d = noisy_data(60, 5);
  const auto s = dp::fit_smoothing_spline(d.t, d.y, 1e-3);
  std::mt19937 rng(6);
  std::uniform_real_distribution<double> where(d.t.front() - 0.2, d.t.back() + 0.2);
  const double e = 1e-6;
  for (int k = 0; k < 200; ++k) {
    const double x = where(rng);
    const double fd1 = (s->evaluate(x + e, 0) - s->evaluate(x - e, 0)) / (2 * e);
    const double fd2 = (s->evaluate(x + e, 1) - s->evaluate(x - e, 1)) / (2 * e);
    EXPECT_NEAR(s->evaluate(x, 1), fd1, 1e-6 * (1 + std::abs(fd1))) << x;
    EXPECT_NEAR(s->evaluate(x, 2), fd2, 1e-4 * (1 + std::abs(fd2))) << x;
  }
}

TEST(Spline, SecondDerivativeOfACubic) {
  // Interpolating y = t^3 densely: f'' = 6t away from the natural ends, where the
  // end condition's influence has decayed.
  const auto t = linspace(0.0, 2.0, 201);
  const auto s = dp::fit_smoothing_spline(t, map(t, [](double x) { return x * x * x; }), 0.0);
  for (double x : linspace(0.5, 1.5, 41)) {
    EXPECT_NEAR(s->evaluate(x, 2), 6 * x, 2e-3) << x;
    EXPECT_NEAR(s->evaluate(x, 1), 3 * x * x, 1e-4) << x;
  }
}

TEST(Spline, SortedAndUnsortedQueriesAgreeAndExtrapolateLinearly) {
  const Noisy d = noisy_data(30, 8);
  const auto s = dp::fit_smoothing_spline(d.t, d.y, 1e-3);
  const std::vector<double> sorted = linspace(d.t.front() - 1, d.t.back() + 1, 97);
  std::vector<double> shuffled = sorted;
  std::shuffle(shuffled.begin(), shuffled.end(), std::mt19937(9));
  for (int order = 0; order <= 2; ++order) {
    std::vector<double> a(sorted.size()), b(sorted.size());
    s->evaluate(sorted.data(), sorted.size(), order, a.data());
    s->evaluate(shuffled.data(), shuffled.size(), order, b.data());
    for (size_t i = 0; i < shuffled.size(); ++i) {
      const size_t j = std::lower_bound(sorted.begin(), sorted.end(), shuffled[i]) - sorted.begin();
      EXPECT_EQ(b[i], a[j]) << order;
    }
  }
  const double t0 = d.t.front(), t1 = d.t.back();
  EXPECT_NEAR(s->evaluate(t0 - 1, 0), s->evaluate(t0, 0) - s->evaluate(t0, 1), 1e-12);
  EXPECT_NEAR(s->evaluate(t1 + 2, 0), s->evaluate(t1, 0) + 2 * s->evaluate(t1, 1), 1e-12);
  EXPECT_EQ(s->evaluate(t1 + 2, 2), 0.0);
}

TEST(Spline, HandlesALargeDemonstration) {
  const size_t n = 100000;
  const auto t = linspace(0.0, n / 30.0, n);
  const auto y = map(t, [](double x) { return std::sin(x / 100); });
  const auto s = dp::fit_smoothing_spline(t, y, 1e-3);
  for (double x : {0.5, 1000.0, 3000.0})
    EXPECT_NEAR(s->evaluate(x, 1), std::cos(x / 100) / 100, 1e-6) << x;
}

TEST(Spline, ExtremeSmoothingIsAnErrorOrALineNeverACrash) {
  // At 10^5 points and lambda >= 1e12, Q'Q (condition ~ n^4) dominates and Cholesky
  // meets a non-positive pivot: that must be a dp::Error, with nothing leaked.
  const Noisy d = noisy_data(100000, 10);
  for (double lambda : {1e6, 1e12, 1e20, 1e300}) {
    try {
      const auto s = dp::fit_smoothing_spline(d.t, d.y, lambda);
      EXPECT_TRUE(std::isfinite(s->evaluate(1.0, 1)));
    } catch (const dp::Error &e) {
      EXPECT_EQ(e.status(), DP_ERR_OUT_OF_RANGE) << e.what();
      EXPECT_NE(std::string(e.what()).find("smoothing"), std::string::npos) << e.what();
    }
  }
}

TEST(Spline, RejectsBadArguments) {
  const auto t = linspace(0, 1, 10);
  const auto y = map(t, [](double x) { return x * x; });
  expect_error([&] { dp::fit_smoothing_spline(t, y, -1e-9); }, DP_ERR_OUT_OF_RANGE, "smoothing");
  expect_error([&] { dp::fit_smoothing_spline(t, y, std::nan("")); }, DP_ERR_OUT_OF_RANGE,
               "smoothing");
  expect_error([&] { dp::fit_smoothing_spline(t, y, HUGE_VAL); }, DP_ERR_OUT_OF_RANGE, "smoothing");
  expect_error(
      [&] {
        dp::fit_smoothing_spline({0, 1}, {0, 1}, 1.0);
      },
      DP_ERR_TOO_FEW_POSES, "at least 3");
  expect_error(
      [&] {
        dp::fit_smoothing_spline(t, {1, 2, 3}, 1.0);
      },
      DP_ERR_INVALID_ARGUMENT, "values");
  auto back = t;
  back[3] = back[2] - 0.01;
  expect_error([&] { dp::fit_smoothing_spline(back, y, 1.0); }, DP_ERR_BAD_TIMESTAMPS, "time 3");
  const auto s = dp::fit_smoothing_spline(t, y, 1.0);
  expect_error([&] { s->evaluate(0.5, -1); }, DP_ERR_OUT_OF_RANGE, "order is -1");
}

}  // namespace
