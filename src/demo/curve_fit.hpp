// Smooth curves fitted to one pose coordinate over time, evaluated with derivatives.
// Two fits: a least-squares polynomial (Legendre basis on time scaled to [-1, 1],
// solved by Householder QR, so it stays well conditioned at high degree and never
// forms normal equations) and a cubic smoothing spline (Reinsch form, a pentadiagonal
// system solved by a banded Cholesky factorization, so cost grows linearly with the
// number of poses). Both call an optional checkpoint every few thousand points.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <vector>

namespace dp {

class FittedCurve {
 public:
  virtual ~FittedCurve() = default;
  // Value (order 0), first (1) or second (2) derivative with respect to t (seconds)
  // at each of n times; times outside the data range are extrapolated (the spline
  // linearly). Any other order throws dp::Error(OUT_OF_RANGE). Sorted times are
  // cheapest for the spline (one sweep instead of a binary search per time).
  virtual void evaluate(const double *t, size_t n, int order, double *out) const = 0;
  double evaluate(double t, int order) const {
    double v;
    evaluate(&t, 1, order, &v);
    return v;
  }
};

// t strictly increasing, y.size() == t.size(), 1 <= degree <= 30, degree < t.size().
// Throws dp::Error: OUT_OF_RANGE (degree), TOO_FEW_POSES (degree >= t.size()),
// INVALID_ARGUMENT (sizes differ), NOT_FINITE, BAD_TIMESTAMPS. checkpoint (optional) is
// called every 4096 points (the QR runs over chunks of them); it may throw to end the fit.
// weights (optional: empty is unweighted) are n values > 0: the fit minimises
// sum w_i (y_i - f(t_i))^2 (a weight of 2 counts a point twice).
std::unique_ptr<FittedCurve> fit_polynomial(const std::vector<double> &t,
                                            const std::vector<double> &y, int degree,
                                            const std::function<void()> &checkpoint = {},
                                            const std::vector<double> &weights = {});

// Minimises sum (y_i - f(t_i))^2 + lambda * integral f''(t)^2 dt over natural cubic
// splines with knots at t. lambda >= 0 (0 interpolates); t.size() >= 3. O(n) time.
// Throws dp::Error: OUT_OF_RANGE (lambda negative or not finite, or so large for this
// many points that the system is numerically singular), TOO_FEW_POSES, INVALID_ARGUMENT,
// NOT_FINITE, BAD_TIMESTAMPS, OUT_OF_MEMORY. checkpoint (optional) is called every
// 4096 points of every pass (checks, factorization, back substitution, result); it may
// throw to end the fit.
// weights (optional, as for the polynomial): minimises
// sum w_i (y_i - f(t_i))^2 + lambda * integral f''(t)^2 dt.
std::unique_ptr<FittedCurve> fit_smoothing_spline(const std::vector<double> &t,
                                                  const std::vector<double> &y, double lambda,
                                                  const std::function<void()> &checkpoint = {},
                                                  const std::vector<double> &weights = {});

}  // namespace dp
