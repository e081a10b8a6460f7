// Axis ranges, scales and ticks of svg_chart.hpp's panels.
#include <algorithm>
#include <cmath>
#include <tuple>

#include "core/error.hpp"
#include "io/svg_chart.hpp"
#include "io/svg_text.hpp"

namespace dp::svg {

namespace {

// The finite-checked values a panel puts on one axis.
struct Values {
  std::vector<double> v;
  void add(double value, const std::string &panel, const std::string &what, size_t i) {
    require(std::isfinite(value), DP_ERR_NOT_FINITE,
            "plot '" + panel + "': " + what + "[" + std::to_string(i) + "] is " +
                (std::isnan(value) ? "NaN" : "infinite") +
                " (every plotted number must be finite)");
    v.push_back(value);
  }
};

void collect(const Panel &p, Values &xs, Values &ys) {
  for (const auto &s : p.shapes) {
    const std::string what = "shape '" + s.name + "'";
    size_t i = 0;
    for (const auto &poly : s.polygons) {
      require(poly.size() >= 3, DP_ERR_INVALID_ARGUMENT,
              "plot '" + p.title + "': " + what + " has a polygon of " +
                  std::to_string(poly.size()) + " points (at least 3)");
      for (const auto &[x, y] : poly) {
        xs.add(x, p.title, what + " x", i);
        ys.add(y, p.title, what + " y", i++);
      }
    }
    for (const auto &[a, b] : s.edges) {
      xs.add(a.first, p.title, what + " edge x", i);
      ys.add(a.second, p.title, what + " edge y", i);
      xs.add(b.first, p.title, what + " edge x", i);
      ys.add(b.second, p.title, what + " edge y", i++);
    }
  }
  for (const auto &l : p.lines) {
    const std::string what = "line '" + l.name + "'";
    require(l.x.size() == l.y.size(), DP_ERR_INVALID_ARGUMENT,
            "plot '" + p.title + "': " + what + " has " + std::to_string(l.x.size()) +
                " x values and " + std::to_string(l.y.size()) + " y values");
    for (size_t i = 0; i < l.x.size(); ++i) {
      xs.add(l.x[i], p.title, what + " x", i);
      ys.add(l.y[i], p.title, what + " y", i);
    }
  }
  for (size_t i = 0; i < p.rules.size(); ++i)
    (p.rules[i].vertical ? xs : ys)
        .add(p.rules[i].at, p.title, "rule '" + p.rules[i].label + "'", i);
  for (size_t i = 0; i < p.marks.size(); ++i) {
    xs.add(p.marks[i].x, p.title, "mark x", i);
    ys.add(p.marks[i].y, p.title, "mark y", i);
  }
}

// [lo, hi] of an axis: fixed, or the data's with a margin.
std::pair<double, double> resolve(const Axis &a, const std::vector<double> &v,
                                  const std::string &panel, const char *which) {
  const std::string name = "plot '" + panel + "': the " + which + " axis";
  if (!std::isnan(a.lo) || !std::isnan(a.hi)) {
    require(std::isfinite(a.lo) && std::isfinite(a.hi), DP_ERR_NOT_FINITE,
            name + " range needs two finite numbers (lo and hi)");
    require(
        a.lo < a.hi, DP_ERR_OUT_OF_RANGE,
        name + " range [" + num(a.lo, 6) + ", " + num(a.hi, 6) + "] is empty (lo must be < hi)");
    require(!a.log || a.lo > 0, DP_ERR_OUT_OF_RANGE,
            name + " is logarithmic: its range must be > 0");
    return {a.lo, a.hi};
  }
  double lo = INFINITY, hi = -INFINITY;
  for (double x : v) {
    if (a.log && x <= 0) continue;
    lo = std::min(lo, x);
    hi = std::max(hi, x);
  }
  require(!v.empty(), DP_ERR_TOO_FEW_POSES,
          "plot '" + panel + "' has no data to plot (and no fixed " + which + " range)");
  require(!a.log || lo <= hi, DP_ERR_OUT_OF_RANGE, name + " is logarithmic and has no value > 0");
  if (a.log) {
    double l = std::log10(lo), h = std::log10(hi);
    if (h - l < 1e-9) l -= 0.5, h += 0.5;
    const double pad = (h - l) * 0.04;
    return {std::pow(10.0, l - pad), std::pow(10.0, h + pad)};
  }
  if (hi - lo <= 1e-12 * std::max(1.0, std::fabs(lo))) {
    const double half = lo != 0 ? std::fabs(lo) * 0.1 : 1.0;
    lo -= half;
    hi += half;
  }
  const double pad = (hi - lo) * 0.04;
  return {lo - pad, hi + pad};
}

double scaled(double v, double lo, double hi, bool log) {
  if (log) {
    v = v > 0 ? v : lo;
    return (std::log10(v) - std::log10(lo)) / (std::log10(hi) - std::log10(lo));
  }
  return (v - lo) / (hi - lo);
}

}  // namespace

double PanelLayout::px(double x) const { return x0 + scaled(x, xlo, xhi, xlog) * (x1 - x0); }
double PanelLayout::py(double y) const { return y1 - scaled(y, ylo, yhi, ylog) * (y1 - y0); }

PanelLayout layout_panel(const Panel &p) {
  Values xs, ys;
  collect(p, xs, ys);
  PanelLayout l{};
  l.x0 = p.left + kMarginLeft;
  l.x1 = p.left + p.width - kMarginRight;
  l.y0 = p.top + kMarginTop;
  l.y1 = p.top + p.height - kMarginBottom;
  require(l.x1 - l.x0 >= 10 && l.y1 - l.y0 >= 10, DP_ERR_OUT_OF_RANGE,
          "plot '" + p.title + "': the panel is too small (" + num(p.width) + " x " +
              num(p.height) + " px) for its margins");
  std::tie(l.xlo, l.xhi) = resolve(p.x, xs.v, p.title, "x");
  std::tie(l.ylo, l.yhi) = resolve(p.y, ys.v, p.title, "y");
  l.xlog = p.x.log;
  l.ylog = p.y.log;
  if (p.equal_aspect && !l.xlog && !l.ylog) {
    // The larger data-per-pixel wins; the other range grows about its centre.
    const double w = l.x1 - l.x0, h = l.y1 - l.y0;
    const double s = std::max((l.xhi - l.xlo) / w, (l.yhi - l.ylo) / h);
    const double cx = (l.xlo + l.xhi) / 2, cy = (l.ylo + l.yhi) / 2;
    l.xlo = cx - s * w / 2, l.xhi = cx + s * w / 2;
    l.ylo = cy - s * h / 2, l.yhi = cy + s * h / 2;
  }
  return l;
}

std::vector<double> nice_ticks(double lo, double hi, int target) {
  std::vector<double> ticks;
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi) || target < 1) return ticks;
  const double raw = (hi - lo) / target;
  int e = static_cast<int>(std::floor(std::log10(raw)));
  const double norm = raw / std::pow(10.0, e);
  double m = norm < 1.5 ? 1 : norm < 3.5 ? 2 : norm < 7.5 ? 5 : 10;
  if (m == 10) m = 1, ++e;
  // A tick is k * m / 10^-e (one rounding), not a running sum: -0.3, not -0.30000000000000004.
  const double p10 = std::pow(10.0, std::abs(e));
  auto tick = [&](double k) { return e < 0 ? k * m / p10 : k * m * p10; };
  const double step = tick(1);
  for (double k = std::ceil(lo / step - 1e-9); tick(k) <= hi + step * 1e-9; k += 1) {
    ticks.push_back(k == 0 ? 0.0 : tick(k));
    if (ticks.size() > 100) break;
  }
  return ticks;
}

std::string tick_label(double v, double step) {
  int decimals = step > 0 ? static_cast<int>(std::ceil(-std::log10(step) - 1e-9)) : 0;
  decimals = std::clamp(decimals, 0, 12);
  return num(v, decimals);
}

}  // namespace dp::svg
