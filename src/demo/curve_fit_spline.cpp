// Natural cubic smoothing spline by the Reinsch algorithm (Green & Silverman, 1994).
//
// With knots at every t_i, spacings h_i = t_{i+1} - t_i, the tridiagonal (n-2)x(n-2)
// matrix R (penalty: integral f''^2 = gamma' R gamma) and the n x (n-2) second-
// difference matrix Q, the minimiser of  sum (y_i - f(t_i))^2 + lambda integral f''^2
// has second derivatives gamma at the interior knots solving
//     (R + lambda Q'Q) gamma = Q'y           (pentadiagonal, symmetric positive definite)
// and knot values f = y - lambda Q gamma. The system is banded, so with the natural
// ordering its Cholesky factor has no fill beyond the band and everything is O(n).
#include <cholmod.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "core/error.hpp"
#include "demo/curve_fit.hpp"

namespace dp {
namespace {

// Numbers in messages: "1e+12", "-1e-06", not std::to_string's fixed six decimals.
std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

void require_fit_data(const std::vector<double> &t, const std::vector<double> &y) {
  require(t.size() == y.size(), DP_ERR_INVALID_ARGUMENT,
          "curve fit: " + std::to_string(t.size()) + " times but " + std::to_string(y.size()) +
              " values");
  // Messages are built only on failure: this loop runs over every pose.
  for (size_t i = 0; i < t.size(); ++i) {
    if (!std::isfinite(t[i]) || !std::isfinite(y[i]))
      throw Error(DP_ERR_NOT_FINITE,
                  "curve fit: point " + std::to_string(i) + " has a NaN or infinite time or value");
    if (i > 0 && !(t[i] > t[i - 1]))
      throw Error(DP_ERR_BAD_TIMESTAMPS,
                  "curve fit: time " + std::to_string(i) + " is not greater than the previous one");
  }
}

// Owns one CHOLMOD session and everything allocated in it, so that every exit path
// (including exceptions) frees it all.
class CholmodSession {
 public:
  CholmodSession() {
    cholmod_start(&c);
    c.print = 0;  // report through dp::Error, not stderr
    c.nmethods = 1;
    c.method[0].ordering = CHOLMOD_NATURAL;  // a band has no fill in its own order
    c.postorder = 0;
    c.supernodal = CHOLMOD_SIMPLICIAL;
    c.final_ll = 1;
  }
  ~CholmodSession() {
    cholmod_free_dense(&x, &c);
    cholmod_free_dense(&b, &c);
    cholmod_free_factor(&factor, &c);
    cholmod_free_sparse(&a, &c);
    cholmod_finish(&c);
  }
  CholmodSession(const CholmodSession &) = delete;
  CholmodSession &operator=(const CholmodSession &) = delete;

  // Throws if the last CHOLMOD call failed or returned nothing.
  void check(const void *result, const char *step) const {
    if (c.status == CHOLMOD_OUT_OF_MEMORY)
      throw Error(DP_ERR_OUT_OF_MEMORY,
                  std::string("smoothing spline: out of memory in CHOLMOD ") + step);
    if (!result || c.status < CHOLMOD_OK)
      throw Error(DP_ERR_INTERNAL, std::string("smoothing spline: CHOLMOD ") + step +
                                       " failed with status " + std::to_string(c.status));
  }

  cholmod_common c;
  cholmod_sparse *a = nullptr;
  cholmod_factor *factor = nullptr;
  cholmod_dense *b = nullptr, *x = nullptr;
};

// Column j of Q (interior knot j+1) has entries q[0], q[1], q[2] in rows j, j+1, j+2.
struct QColumn {
  double q[3];
  QColumn(const std::vector<double> &t, size_t j) {
    q[0] = 1 / (t[j + 1] - t[j]);
    q[2] = 1 / (t[j + 2] - t[j + 1]);
    q[1] = -q[0] - q[2];
  }
};

// Assembles (wr R + wq Q'Q) w = Q'y straight into CHOLMOD's arrays (no intermediate
// copies: at 10^5 poses every extra array is page faults) and solves it.
std::vector<double> solve_reinsch(const std::vector<double> &t, const std::vector<double> &y,
                                  double wr, double wq, double lambda,
                                  const std::function<void()> &checkpoint) {
  const size_t m = t.size() - 2;
  const size_t nnz = m + (m > 1 ? m - 1 : 0) + (m > 2 ? m - 2 : 0);
  // The int API halves CHOLMOD's index arrays; it holds up to ~7e8 poses.
  if (nnz > static_cast<size_t>(std::numeric_limits<int>::max()))
    throw Error(DP_ERR_OUT_OF_RANGE, "smoothing spline: " + std::to_string(t.size()) +
                                         " points is more than the spline solver supports");
  CholmodSession s;
  // Upper triangle in compressed columns: column j holds rows j-2, j-1, j (sorted).
  s.a = cholmod_allocate_sparse(m, m, nnz, 1, 1, 1, CHOLMOD_REAL, &s.c);
  s.check(s.a, "allocate_sparse");
  s.b = cholmod_allocate_dense(m, 1, m, CHOLMOD_REAL, &s.c);
  s.check(s.b, "allocate_dense");
  auto *colp = static_cast<int *>(s.a->p);
  auto *rowi = static_cast<int *>(s.a->i);
  auto *val = static_cast<double *>(s.a->x);
  auto *rhs = static_cast<double *>(s.b->x);
  int k = 0;
  for (size_t j = 0; j < m; ++j) {
    const QColumn c(t, j);
    colp[j] = k;
    if (j >= 2) {  // (Q'Q)(j-2, j): the columns share row j
      const QColumn a(t, j - 2);
      rowi[k] = static_cast<int>(j - 2);
      val[k++] = wq * a.q[2] * c.q[0];
    }
    if (j >= 1) {  // R(j-1, j) = h_j / 6; (Q'Q)(j-1, j): shared rows j, j+1
      const QColumn a(t, j - 1);
      rowi[k] = static_cast<int>(j - 1);
      val[k++] = wr * (t[j + 1] - t[j]) / 6 + wq * (a.q[1] * c.q[0] + a.q[2] * c.q[1]);
    }
    rowi[k] = static_cast<int>(j);
    val[k++] =
        wr * (t[j + 2] - t[j]) / 3 + wq * (c.q[0] * c.q[0] + c.q[1] * c.q[1] + c.q[2] * c.q[2]);
    rhs[j] = c.q[0] * y[j] + c.q[1] * y[j + 1] + c.q[2] * y[j + 2];
  }
  colp[m] = k;

  checkpoint();
  s.factor = cholmod_analyze(s.a, &s.c);
  s.check(s.factor, "analyze");
  checkpoint();
  cholmod_factorize(s.a, s.factor, &s.c);
  if (s.c.status == CHOLMOD_NOT_POSDEF)
    throw Error(DP_ERR_OUT_OF_RANGE,
                "smoothing spline: the system is numerically not positive definite (pivot " +
                    std::to_string(s.factor->minor) + " of " + std::to_string(m) +
                    ") for smoothing " + num(lambda) +
                    "; use a smaller smoothing or the polynomial fit");
  s.check(s.factor, "factorize");
  checkpoint();
  s.x = cholmod_solve(CHOLMOD_A, s.factor, s.b, &s.c);
  s.check(s.x, "solve");
  const auto *xv = static_cast<const double *>(s.x->x);
  return std::vector<double>(xv, xv + m);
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
      // One sweep: the interval index only moves forward.
      size_t i = 0;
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
                                                  const std::function<void()> &checkpoint_or_empty) {
  const std::function<void()> checkpoint =
      checkpoint_or_empty ? checkpoint_or_empty : std::function<void()>([] {});
  require(std::isfinite(lambda) && lambda >= 0, DP_ERR_OUT_OF_RANGE,
          "spline smoothing is " + num(lambda) + "; expected a finite value >= 0");
  require_fit_data(t, y);
  checkpoint();
  const size_t n = t.size();
  require(n >= 3, DP_ERR_TOO_FEW_POSES,
          "a smoothing spline needs at least 3 points, got " + std::to_string(n));

  // For lambda > 1 solve the system divided by lambda, for w = lambda gamma, so that a
  // huge lambda tends to the least-squares line instead of overflowing.
  const double wr = lambda > 1 ? 1 / lambda : 1.0;  // weight of R
  const double wq = lambda > 1 ? 1.0 : lambda;      // weight of Q'Q
  const std::vector<double> w = solve_reinsch(t, y, wr, wq, lambda, checkpoint);
  checkpoint();

  // gamma = wr w at the interior knots; f = y - wq Q w.
  std::vector<double> f(y), g(n, 0.0);
  for (size_t j = 0; j + 2 < n; ++j) {
    const QColumn c(t, j);
    g[j + 1] = wr * w[j];
    for (int r = 0; r < 3; ++r) f[j + r] -= wq * c.q[r] * w[j];
  }
  const bool finite = std::all_of(f.begin(), f.end(), [](double v) { return std::isfinite(v); }) &&
                      std::all_of(g.begin(), g.end(), [](double v) { return std::isfinite(v); });
  require(finite, DP_ERR_OUT_OF_RANGE,
          "smoothing spline: the solution is not finite for smoothing " + num(lambda) +
              "; use a smaller smoothing or rescale the data");
  return std::make_unique<SplineCurve>(t, std::move(f), std::move(g));
}

}  // namespace dp
