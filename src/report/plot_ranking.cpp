// Plot (a): the ranked coordinate, its fit and derivative against time, key poses marked.
#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "report/plots.hpp"

namespace dp::report {

void throw_status(dp_status s) { throw Error(s, dp_last_error()); }

RankingPlot ranking_plot_data(const dp_ranking *ranking, const dp_path *path) {
  RankingPlot p;
  const int32_t coord = dp_ranking_coordinate(ranking);
  const char *name = dp_coordinate_name(coord);
  p.coordinate = name ? name : "?";
  p.angular = coord >= DP_COORD_ROLL;
  p.order = dp_ranking_derivative_order(ranking);
  const auto keys = fetch<dp_keypose>(
      [&](dp_keypose *b, size_t c, size_t *n) { return dp_ranking_keyposes(ranking, b, c, n); });
  std::vector<uint64_t> used;
  if (path)
    used = fetch<uint64_t>(
        [&](uint64_t *b, size_t c, size_t *n) { return dp_path_used_keyposes(path, b, c, n); });

  std::vector<const dp_keypose *> by_index(keys.size());
  for (const auto &k : keys)
    if (k.index < by_index.size()) by_index[k.index] = &k;
  for (const auto *k : by_index) {
    if (!k) continue;
    p.t.push_back(k->t);
    p.value.push_back(k->value);
  }
  for (size_t r = 0; r < keys.size(); ++r) {
    const bool is_used = std::find(used.begin(), used.end(), keys[r].index) != used.end();
    if (r < kTopKeys || is_used)
      p.keys.push_back(
          {r + 1, keys[r].index, keys[r].t, keys[r].value, keys[r].derivative, is_used});
  }
  if (keys.size() >= 2) {
    const size_t n = std::clamp<size_t>(keys.size() * 4, 200, 2000);
    p.curve_t.resize(n);
    p.curve_value.resize(n);
    p.curve_derivative.resize(n);
    const dp_status s = dp_ranking_curve(ranking, n, p.curve_t.data(), p.curve_value.data(),
                                         p.curve_derivative.data());
    if (s != DP_OK) throw_status(s);
  }
  return p;
}

svg::Figure ranking_figure(const RankingPlot &p) {
  // Display units: mm and degrees read better than m and rad.
  const double k = p.angular ? 180.0 / M_PI : 1000.0;
  const std::string unit = p.angular ? "deg" : "mm";
  const std::string dunit = unit + (p.order == 2 ? "/s\u00B2" : "/s");
  auto scaled = [k](const std::vector<double> &v) {
    std::vector<double> out(v.size());
    for (size_t i = 0; i < v.size(); ++i) out[i] = v[i] * k;
    return out;
  };
  svg::Figure f;
  f.id = "ranking";
  f.title = "Key-pose ranking: " + p.coordinate + " against time, its fit and derivative";
  f.width = 900;
  f.height = 600;

  svg::Panel value;
  value.title = "Ranked coordinate: " + p.coordinate + " (" + unit + ")";
  value.width = f.width;
  value.height = 300;
  value.x.label = "time (s)";
  value.y.label = p.coordinate + " (" + unit + ")";
  value.lines.push_back({"demonstration", "#1f77b4", p.t, scaled(p.value), 1, false, true});
  value.lines.push_back({"fit", "#ff7f0e", p.curve_t, scaled(p.curve_value), 2});

  svg::Panel deriv = value;
  deriv.top = 300;
  deriv.title = "Derivative D" + std::to_string(p.order) + " of the fit: poses ranked by |D" +
                std::to_string(p.order) + "|";
  deriv.y.label = "D" + std::to_string(p.order) + " (" + dunit + ")";
  deriv.lines = {
      {"D" + std::to_string(p.order), "#2ca02c", p.curve_t, scaled(p.curve_derivative), 1.8}};
  deriv.rules.push_back({0, "", "#999999"});

  for (const auto &key : p.keys) {
    const std::string color = key.used ? "#d62728" : "#9467bd";
    const std::string label = "#" + std::to_string(key.rank);
    value.marks.push_back({key.t, key.value * k, label, color, key.used ? 5.0 : 3.5});
    deriv.marks.push_back({key.t, key.derivative * k, label, color, key.used ? 5.0 : 3.5});
  }
  for (auto *panel : {&value, &deriv}) {
    panel->mark_legend = {{"best " + std::to_string(kTopKeys) + " by |D| (#rank)", "#9467bd"},
                          {"key poses the path used", "#d62728"}};
  }
  // One time axis for both panels.
  if (!p.t.empty()) {
    double lo = *std::min_element(p.t.begin(), p.t.end()),
           hi = *std::max_element(p.t.begin(), p.t.end());
    if (hi > lo && std::isfinite(lo) && std::isfinite(hi)) {
      const double pad = (hi - lo) * 0.02;
      value.x.lo = deriv.x.lo = lo - pad;
      value.x.hi = deriv.x.hi = hi + pad;
    }
  }
  f.panels = {value, deriv};
  return f;
}

}  // namespace dp::report
