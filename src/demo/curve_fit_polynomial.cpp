// Least-squares polynomial fit in a Legendre basis on scaled time.
//
// Monomials t^k over a demonstration that starts at t = 1000 s are numerically useless
// beyond degree ~5 (columns become nearly parallel). Scaling t to s in [-1, 1] and using
// Legendre polynomials P_k(s), which are orthogonal on [-1, 1], keeps the design matrix
// well conditioned up to degree 30, and Householder QR solves it without squaring the
// condition number as normal equations would.
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <functional>
#include <string>

#include "core/error.hpp"
#include "demo/curve_fit.hpp"
#include "demo/curve_fit_inputs.hpp"

namespace dp {
namespace {

constexpr int max_degree = 30;

void require_order(int order) {
  if (order < 0 || order > 2)
    throw Error(DP_ERR_OUT_OF_RANGE,
                "derivative order is " + std::to_string(order) + "; expected 0, 1 or 2");
}

// P_k(s) for k = 0..degree into p (degree + 1 values), by Bonnet's recurrence
// (k+1) P_{k+1} = (2k+1) s P_k - k P_{k-1}.
void legendre_values(double s, int degree, double *p) {
  p[0] = 1.0;
  if (degree >= 1) p[1] = s;
  for (int k = 1; k < degree; ++k) {
    const double a = 2.0 * k + 1.0, inv = 1.0 / (k + 1.0);  // as in sweep(), bit for bit
    p[k + 1] = (a * s * p[k] - k * p[k - 1]) * inv;
  }
}

class PolynomialCurve final : public FittedCurve {
 public:
  PolynomialCurve(Eigen::VectorXd coeffs, double mid, double half)
      : c_(std::move(coeffs)), mid_(mid), half_(half) {}

  void evaluate(const double *t, size_t n, int order, double *out) const override {
    require_order(order);
    if (order == 0) sweep<0>(t, n, out);
    if (order == 1) sweep<1>(t, n, out);
    if (order == 2) sweep<2>(t, n, out);
  }

 private:
  // The recurrence differentiated once and twice in s:
  //   (k+1) P'_{k+1}  = (2k+1) (P_k + s P'_k)    - k P'_{k-1}
  //   (k+1) P''_{k+1} = (2k+1) (2 P'_k + s P''_k) - k P''_{k-1}
  // then d/dt = (1/half) d/ds by the chain rule. Order is a template argument so that
  // each sweep carries only the recurrences it needs.
  template <int Order>
  void sweep(const double *t, size_t n, double *out) const {
    const int degree = static_cast<int>(c_.size()) - 1;
    const double scale = Order == 0 ? 1.0 : Order == 1 ? 1.0 / half_ : 1.0 / (half_ * half_);
    for (size_t i = 0; i < n; ++i) {
      const double s = (t[i] - mid_) / half_;
      double p0 = 1.0, p1 = s;    // P_{k-1}, P_k
      double d0 = 0.0, d1 = 1.0;  // P'_{k-1}, P'_k
      double e0 = 0.0, e1 = 0.0;  // P''_{k-1}, P''_k
      double sum = Order == 0 ? c_[0] : 0.0;
      if (degree >= 1) sum += c_[1] * (Order == 0 ? p1 : Order == 1 ? d1 : e1);
      for (int k = 1; k < degree; ++k) {
        const double a = 2.0 * k + 1.0, inv = 1.0 / (k + 1.0);
        const double p2 = (a * s * p1 - k * p0) * inv;
        double d2 = 0, e2 = 0;
        if (Order >= 1) d2 = (a * (p1 + s * d1) - k * d0) * inv;
        if (Order >= 2) e2 = (a * (2.0 * d1 + s * e1) - k * e0) * inv;
        sum += c_[k + 1] * (Order == 0 ? p2 : Order == 1 ? d2 : e2);
        p0 = p1, p1 = p2, d0 = d1, d1 = d2, e0 = e1, e1 = e2;
      }
      out[i] = sum * scale;
    }
  }

  Eigen::VectorXd c_;  // Legendre coefficients, degree + 1
  double mid_, half_;  // s = (t - mid) / half
};

}  // namespace

std::unique_ptr<FittedCurve> fit_polynomial(const std::vector<double> &t,
                                            const std::vector<double> &y, int degree,
                                            const std::function<void()> &checkpoint_or_empty,
                                            const std::vector<double> &weights) {
  const std::function<void()> checkpoint =
      checkpoint_or_empty ? checkpoint_or_empty : std::function<void()>([] {});
  require(degree >= 1 && degree <= max_degree, DP_ERR_OUT_OF_RANGE,
          "polynomial degree is " + std::to_string(degree) + "; expected 1.." +
              std::to_string(max_degree));
  require_fit_data(t, y, checkpoint);
  require_fit_weights(weights, t.size(), checkpoint);
  const size_t n = t.size();
  require(static_cast<size_t>(degree) < n, DP_ERR_TOO_FEW_POSES,
          "a polynomial of degree " + std::to_string(degree) + " needs at least " +
              std::to_string(degree + 1) + " points, got " + std::to_string(n) +
              "; lower the degree");

  const double mid = 0.5 * (t.front() + t.back());
  const double half = 0.5 * (t.back() - t.front());
  // Sequential QR: the rows go through in chunks, each stacked under the R of the rows
  // before it and reduced by Householder QR to a new R and Q'b. The same least-squares
  // solution as one QR of all rows (the standard updating scheme, as stable), in
  // memory of one chunk, and with the checkpoint between chunks (one whole QR at 10^6
  // poses was 0.1 s that nothing could interrupt).
  const Eigen::Index m = degree + 1;
  constexpr size_t chunk = 4096;
  Eigen::MatrixXd R = Eigen::MatrixXd::Zero(m, m);
  Eigen::VectorXd qtb = Eigen::VectorXd::Zero(m);
  std::vector<double> p(degree + 1);
  for (size_t first = 0; first < n; first += chunk) {
    checkpoint();
    const auto rows = static_cast<Eigen::Index>(std::min(chunk, n - first));
    Eigen::MatrixXd M(m + rows, m);
    Eigen::VectorXd rhs(m + rows);
    M.topRows(m) = R;
    rhs.head(m) = qtb;
    for (Eigen::Index r = 0; r < rows; ++r) {
      const size_t i = first + static_cast<size_t>(r);
      legendre_values((t[i] - mid) / half, degree, p.data());
      // Weighted least squares: row i scaled by sqrt(w_i) (left as is without weights,
      // so that the unweighted fit keeps its bits).
      if (weights.empty()) {
        for (int k = 0; k <= degree; ++k) M(m + r, k) = p[k];
        rhs[m + r] = y[i];
      } else {
        const double s = std::sqrt(weights[i]);
        for (int k = 0; k <= degree; ++k) M(m + r, k) = s * p[k];
        rhs[m + r] = s * y[i];
      }
    }
    const Eigen::HouseholderQR<Eigen::Ref<Eigen::MatrixXd>> qr(M);  // in place
    rhs.applyOnTheLeft(qr.householderQ().adjoint());
    R = qr.matrixQR().topRows(m).triangularView<Eigen::Upper>();
    qtb = rhs.head(m);
  }
  checkpoint();
  Eigen::VectorXd c = R.triangularView<Eigen::Upper>().solve(qtb);
  require(c.allFinite(), DP_ERR_NOT_FINITE,
          "the polynomial fit of degree " + std::to_string(degree) +
              " produced non-finite coefficients; the data may be too large in magnitude");
  return std::make_unique<PolynomialCurve>(std::move(c), mid, half);
}

}  // namespace dp
