// Natural cubic smoothing spline by the Reinsch algorithm (Green & Silverman, 1994).
//
// Weighted form: minimising sum w_i (y_i - f(t_i))^2 + lambda integral f''^2 replaces
// Q'Q by Q' W^-1 Q and lambda Q gamma by lambda W^-1 Q gamma below (W = diag(w));
// without weights W = I and every product below is by 1.0, so the result is bit for
// bit the unweighted one.
//
// With knots at every t_i, spacings h_i = t_{i+1} - t_i, the tridiagonal (n-2)x(n-2)
// matrix R (penalty: integral f''^2 = gamma' R gamma) and the n x (n-2) second-
// difference matrix Q, the minimiser of  sum (y_i - f(t_i))^2 + lambda integral f''^2
// has second derivatives gamma at the interior knots solving
//     (R + lambda Q'Q) gamma = Q'y           (pentadiagonal, symmetric positive definite)
// and knot values f = y - lambda Q gamma. The system is banded, so its Cholesky factor
// has no fill beyond the band and everything is O(n).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "core/error.hpp"
#include "demo/curve_fit.hpp"
#include "demo/curve_fit_inputs.hpp"

namespace dp {
namespace {

// Numbers in messages: "1e+12", "-1e-06", not std::to_string's fixed six decimals.
std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// The system (wr R + wq Q'Q) w = Q'y is symmetric positive definite and pentadiagonal,
// so it is solved by a banded Cholesky factorization of our own (L has two
// sub-diagonals, no fill), O(n) like CHOLMOD's simplicial factor in natural order but
// in plain loops that call `checkpoint` every fit_rows_per_checkpoint rows: at 10^6 poses a
// fit can then stop within a fraction of a millisecond instead of after a whole solver
// phase (up to 0.1 s with CHOLMOD, whose phases cannot be interrupted).
// Column j of Q (interior knot j+1) has entries q[0], q[1], q[2] in rows j, j+1, j+2.
struct QColumn {
  double q[3];
  QColumn(const std::vector<double> &t, size_t j) {
    q[0] = 1 / (t[j + 1] - t[j]);
    q[2] = 1 / (t[j + 2] - t[j + 1]);
    q[1] = -q[0] - q[2];
  }
};

// 1 / w_i, or 1 without weights.
struct InverseWeights {
  const std::vector<double> &w;
  double operator()(size_t i) const { return w.empty() ? 1.0 : 1.0 / w[i]; }
};

std::vector<double> solve_reinsch(const std::vector<double> &t, const std::vector<double> &y,
                                  const InverseWeights &iw, double wr, double wq, double lambda,
                                  const std::function<void()> &checkpoint) {
  const size_t m = t.size() - 2;
  // Row j of L: l0[j] = L(j,j), l1[j] = L(j,j-1), l2[j] = L(j,j-2); x holds the
  // forward, then the backward solution. Left uninitialised: zero-filling 4 arrays of
  // 10^6 doubles (and their page faults) took milliseconds that no checkpoint split.
  const std::unique_ptr<double[]> l0(new double[m]), l1(new double[m]), l2(new double[m]);
  std::vector<double> x;
  x.reserve(m);
  for (size_t j = 0; j < m; ++j) {
    if (j % fit_rows_per_checkpoint == 0) checkpoint();
    const QColumn c(t, j);
    // A(j, j), A(j-1, j) = wr h_j / 6 + wq (Q'Q)(j-1, j), A(j-2, j) = wq (Q'Q)(j-2, j).
    const double diag =
        wr * (t[j + 2] - t[j]) / 3 +
        wq * (c.q[0] * c.q[0] * iw(j) + c.q[1] * c.q[1] * iw(j + 1) + c.q[2] * c.q[2] * iw(j + 2));
    double a1 = 0, a2 = 0;
    if (j >= 1) {
      const QColumn a(t, j - 1);
      a1 =
          wr * (t[j + 1] - t[j]) / 6 + wq * (a.q[1] * c.q[0] * iw(j) + a.q[2] * c.q[1] * iw(j + 1));
    }
    if (j >= 2) a2 = wq * QColumn(t, j - 2).q[2] * c.q[0] * iw(j);
    l2[j] = j >= 2 ? a2 / l0[j - 2] : 0.0;
    l1[j] = j >= 1 ? (a1 - l2[j] * l1[j - 1]) / l0[j - 1] : 0.0;
    const double pivot = diag - l1[j] * l1[j] - l2[j] * l2[j];
    if (!(pivot > 0))
      throw Error(DP_ERR_OUT_OF_RANGE,
                  "smoothing spline: the system is numerically not positive definite (pivot " +
                      std::to_string(j) + " of " + std::to_string(m) + ") for smoothing " +
                      num(lambda) + "; use a smaller smoothing or the polynomial fit");
    l0[j] = std::sqrt(pivot);
    const double rhs = c.q[0] * y[j] + c.q[1] * y[j + 1] + c.q[2] * y[j + 2];
    // Forward substitution, row by row with the factorization: L z = Q'y.
    x.push_back((rhs - (j >= 1 ? l1[j] * x[j - 1] : 0) - (j >= 2 ? l2[j] * x[j - 2] : 0)) / l0[j]);
  }
  // Back substitution: L' w = z.
  for (size_t j = m; j-- > 0;) {
    if (j % fit_rows_per_checkpoint == 0) checkpoint();
    double v = x[j];
    if (j + 1 < m) v -= l1[j + 1] * x[j + 1];
    if (j + 2 < m) v -= l2[j + 2] * x[j + 2];
    x[j] = v / l0[j];
  }
  return x;
}

class SplineCurve final : public FittedCurve {
 public:
  SplineCurve(std::vector<double> t, std::vector<double> f, std::vector<double> g)
      : t_(std::move(t)), f_(std::move(f)), g_(std::move(g)) {}

  void evaluate(const double *x, size_t n, int order, double *out) const override {
    if (order < 0 || order > 2)
      throw Error(DP_ERR_OUT_OF_RANGE,
                  "derivative order is " + std::to_string(order) + "; expected 0, 1 or 2");
    const size_t last = t_.size() - 2;  // index of the last interval
    if (std::is_sorted(x, x + n)) {
      // One sweep from x[0]'s interval: the interval index only moves forward (a caller
      // may evaluate a long sorted series in chunks).
      const auto first = n ? std::upper_bound(t_.begin(), t_.end(), x[0]) : t_.begin();
      size_t i = first == t_.begin() ? 0 : std::min<size_t>(first - t_.begin() - 1, last);
      for (size_t q = 0; q < n; ++q) {
        while (i < last && x[q] >= t_[i + 1]) ++i;
        out[q] = at(i, x[q], order);
      }
    } else {
      for (size_t q = 0; q < n; ++q) {
        const auto it = std::upper_bound(t_.begin(), t_.end(), x[q]);
        const size_t i = it == t_.begin() ? 0 : std::min<size_t>(it - t_.begin() - 1, last);
        out[q] = at(i, x[q], order);
      }
    }
  }

 private:
  // Cubic on interval i; beyond the end knots a natural spline continues as a line.
  double at(size_t i, double x, int order) const {
    if (x < t_.front()) return linear(0, t_.front(), x, order);
    if (x > t_.back()) return linear(i, t_.back(), x, order);
    return cubic(i, x, order);
  }

  double linear(size_t i, double end, double x, int order) const {
    if (order == 2) return 0.0;
    const double slope = cubic(i, end, 1);
    return order == 1 ? slope : cubic(i, end, 0) + slope * (x - end);
  }

  double cubic(size_t i, double x, int order) const {
    const double h = t_[i + 1] - t_[i];
    const double a = (t_[i + 1] - x) / h, b = (x - t_[i]) / h;
    const double g0 = g_[i], g1 = g_[i + 1];
    switch (order) {
      case 0:
        return a * f_[i] + b * f_[i + 1] +
               ((a * a * a - a) * g0 + (b * b * b - b) * g1) * h * h / 6;
      case 1:
        return (f_[i + 1] - f_[i]) / h + ((3 * b * b - 1) * g1 - (3 * a * a - 1) * g0) * h / 6;
      default:
        return a * g0 + b * g1;
    }
  }

  std::vector<double> t_, f_, g_;  // knots, values, second derivatives (0 at the ends)
};

}  // namespace

std::unique_ptr<FittedCurve> fit_smoothing_spline(const std::vector<double> &t,
                                                  const std::vector<double> &y, double lambda,
                                                  const std::function<void()> &checkpoint_or_empty,
                                                  const std::vector<double> &weights) {
  const std::function<void()> checkpoint =
      checkpoint_or_empty ? checkpoint_or_empty : std::function<void()>([] {});
  require(std::isfinite(lambda) && lambda >= 0, DP_ERR_OUT_OF_RANGE,
          "spline smoothing is " + num(lambda) + "; expected a finite value >= 0");
  require_fit_data(t, y, checkpoint);
  require_fit_weights(weights, t.size(), checkpoint);
  const size_t n = t.size();
  require(n >= 3, DP_ERR_TOO_FEW_POSES,
          "a smoothing spline needs at least 3 points, got " + std::to_string(n));

  // For lambda > 1 solve the system divided by lambda, for w = lambda gamma, so that a
  // huge lambda tends to the least-squares line instead of overflowing.
  const double wr = lambda > 1 ? 1 / lambda : 1.0;  // weight of R
  const double wq = lambda > 1 ? 1.0 : lambda;      // weight of Q'Q
  const InverseWeights iw{weights};
  const std::vector<double> w = solve_reinsch(t, y, iw, wr, wq, lambda, checkpoint);
  checkpoint();

  // gamma = wr w at the interior knots; f = y - wq W^-1 Q w. Built in the checkpointed loop
  // (copying and zeroing 10^6 values up front was a few unsplit milliseconds).
  std::vector<double> f, g;
  f.reserve(n);
  g.reserve(n);
  f.push_back(y[0]);
  f.push_back(y[1]);
  g.push_back(0.0);
  for (size_t j = 0; j + 2 < n; ++j) {
    if (j % fit_rows_per_checkpoint == 0) checkpoint();
    f.push_back(y[j + 2]);
    g.push_back(0.0);
    const QColumn c(t, j);
    g[j + 1] = wr * w[j];
    for (int r = 0; r < 3; ++r) f[j + r] -= wq * c.q[r] * w[j] * iw(j + r);
  }
  g.push_back(0.0);  // the natural end: f'' = 0
  const bool finite = std::all_of(f.begin(), f.end(), [](double v) { return std::isfinite(v); }) &&
                      std::all_of(g.begin(), g.end(), [](double v) { return std::isfinite(v); });
  require(finite, DP_ERR_OUT_OF_RANGE,
          "smoothing spline: the solution is not finite for smoothing " + num(lambda) +
              "; use a smaller smoothing or rescale the data");
  return std::make_unique<SplineCurve>(t, std::move(f), std::move(g));
}

}  // namespace dp
