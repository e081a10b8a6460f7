// Writes svg_chart.hpp's figures as SVG 1.1 text.
#include "io/svg_chart.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>

#include "core/error.hpp"
#include "io/svg_text.hpp"

namespace dp::svg {

namespace {

constexpr const char *kGrid = "#e6e6e6", *kInk = "#333333";

bool valid_id(const std::string &id) {
  if (id.empty() || !std::isalpha(static_cast<unsigned char>(id[0]))) return false;
  for (char c : id)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-') return false;
  return true;
}

std::vector<double> log_ticks(double lo, double hi) {
  std::vector<double> t;
  const int k0 = static_cast<int>(std::ceil(std::log10(lo) - 1e-9));
  const int k1 = static_cast<int>(std::floor(std::log10(hi) + 1e-9));
  const bool fine = k1 - k0 < 2;  // under two decades: 2 and 5 too
  for (int k = k0 - 1; k <= k1; ++k)
    for (double m : {1.0, 2.0, 5.0}) {
      if (m != 1 && !fine) continue;
      const double v = m * std::pow(10.0, k);
      if (v >= lo * (1 - 1e-9) && v <= hi * (1 + 1e-9)) t.push_back(v);
    }
  return t;
}

std::string label_of(double v, const std::vector<double> &ticks, bool log) {
  if (log) return tick_label(v, v);
  return tick_label(v, ticks.size() > 1 ? ticks[1] - ticks[0] : 1);
}

// Width of a label in px, roughly (12 px sans-serif): enough to space legend entries.
double text_width(const std::string &s, double size = 12) {
  return 0.58 * size * static_cast<double>(s.size());
}

class Writer {
 public:
  explicit Writer(std::ostringstream &o) : o_(o) {}
  void text(double x, double y, const std::string &s, const char *anchor = "start",
            const char *extra = "") {
    o_ << "<text x=\"" << num(x) << "\" y=\"" << num(y) << "\" text-anchor=\"" << anchor << "\""
       << extra << ">" << escape(s) << "</text>\n";
  }
  void line(double x0, double y0, double x1, double y1, const std::string &stroke, double width,
            bool dashed = false) {
    o_ << "<line x1=\"" << num(x0) << "\" y1=\"" << num(y0) << "\" x2=\"" << num(x1) << "\" y2=\""
       << num(y1) << "\" stroke=\"" << escape(stroke) << "\" stroke-width=\"" << num(width) << "\""
       << (dashed ? " stroke-dasharray=\"6 4\"" : "") << "/>\n";
  }
  std::ostringstream &o_;
};

void axes(Writer &w, const Panel &p, const PanelLayout &l) {
  auto &o = w.o_;
  const auto xt = l.xlog ? log_ticks(l.xlo, l.xhi) : nice_ticks(l.xlo, l.xhi);
  const auto yt = l.ylog ? log_ticks(l.ylo, l.yhi) : nice_ticks(l.ylo, l.yhi);
  o << "<g class=\"grid\">\n";
  for (double v : xt) w.line(l.px(v), l.y0, l.px(v), l.y1, kGrid, 1);
  for (double v : yt) w.line(l.x0, l.py(v), l.x1, l.py(v), kGrid, 1);
  o << "</g>\n<g class=\"ticks\" fill=\"" << kInk << "\" font-size=\"11\">\n";
  for (double v : xt) {
    w.line(l.px(v), l.y1, l.px(v), l.y1 + 4, kInk, 1);
    w.text(l.px(v), l.y1 + 16, label_of(v, xt, l.xlog), "middle");
  }
  for (double v : yt) {
    w.line(l.x0 - 4, l.py(v), l.x0, l.py(v), kInk, 1);
    w.text(l.x0 - 6, l.py(v) + 4, label_of(v, yt, l.ylog), "end");
  }
  o << "</g>\n";
  o << "<rect x=\"" << num(l.x0) << "\" y=\"" << num(l.y0) << "\" width=\"" << num(l.x1 - l.x0)
    << "\" height=\"" << num(l.y1 - l.y0) << "\" fill=\"none\" stroke=\"" << kInk << "\"/>\n";
  o << "<g fill=\"" << kInk << "\">\n";
  w.text((l.x0 + l.x1) / 2, l.y1 + 36, p.x.label, "middle");
  const double yx = p.left + 16, yy = (l.y0 + l.y1) / 2;
  w.text(yx, yy, p.y.label, "middle",
         (" transform=\"rotate(-90 " + num(yx) + " " + num(yy) + ")\"").c_str());
  w.text(p.left + kMarginLeft, p.top + 16, p.title, "start",
         " font-weight=\"bold\" font-size=\"13\"");
  o << "</g>\n";
}

void legend(Writer &w, const Panel &p) {
  auto &o = w.o_;
  double x = p.left + kMarginLeft;
  const double y = p.top + 32;
  o << "<g class=\"legend\" font-size=\"11\" fill=\"" << kInk << "\">\n";
  auto advance = [&](const std::string &name) {
    w.text(x + 22, y + 4, name);
    x += 30 + text_width(name, 11);
  };
  for (const auto &s : p.shapes) {
    if (s.name.empty()) continue;
    o << "<rect x=\"" << num(x) << "\" y=\"" << num(y - 5)
      << "\" width=\"16\" height=\"10\" fill=\"" << escape(s.fill) << "\" stroke=\""
      << escape(s.stroke.empty() ? s.fill : s.stroke) << "\"/>\n";
    advance(s.name);
  }
  for (const auto &l : p.lines) {
    if (l.name.empty()) continue;
    if (l.dots)
      o << "<circle cx=\"" << num(x + 8) << "\" cy=\"" << num(y) << "\" r=\"2.5\" fill=\""
        << escape(l.color) << "\"/>\n";
    else
      w.line(x, y, x + 16, y, l.color, l.width, l.dashed);
    advance(l.name);
  }
  for (const auto &[name, color] : p.mark_legend) {
    o << "<circle cx=\"" << num(x + 8) << "\" cy=\"" << num(y) << "\" r=\"4\" fill=\""
      << escape(color) << "\"/>\n";
    advance(name);
  }
  o << "</g>\n";
}

void data(Writer &w, const Panel &p, const PanelLayout &l, const std::string &clip) {
  auto &o = w.o_;
  o << "<g clip-path=\"url(#" << clip << ")\">\n";
  for (const auto &s : p.shapes) {
    if (!s.polygons.empty()) {
      o << "<path fill=\"" << escape(s.fill) << "\" stroke=\"none\" d=\"";
      for (const auto &poly : s.polygons) {
        for (size_t i = 0; i < poly.size(); ++i)
          o << (i ? " L" : "M") << num(l.px(poly[i].first), 1) << " "
            << num(l.py(poly[i].second), 1);
        o << "Z";
      }
      o << "\"/>\n";
    }
    if (!s.edges.empty()) {
      o << "<path fill=\"none\" stroke=\"" << escape(s.stroke) << "\" stroke-width=\"1\" d=\"";
      for (const auto &[a, b] : s.edges)
        o << "M" << num(l.px(a.first), 1) << " " << num(l.py(a.second), 1) << " L"
          << num(l.px(b.first), 1) << " " << num(l.py(b.second), 1);
      o << "\"/>\n";
    }
  }
  for (const auto &r : p.rules) {
    if (r.vertical)
      w.line(l.px(r.at), l.y0, l.px(r.at), l.y1, r.color, 1.2, true);
    else
      w.line(l.x0, l.py(r.at), l.x1, l.py(r.at), r.color, 1.2, true);
  }
  for (const auto &ln : p.lines) {
    if (ln.dots) {
      o << "<g fill=\"" << escape(ln.color) << "\">\n";
      for (size_t i = 0; i < ln.x.size(); ++i)
        o << "<circle cx=\"" << num(l.px(ln.x[i]), 1) << "\" cy=\"" << num(l.py(ln.y[i]), 1)
          << "\" r=\"1.8\"/>\n";
      o << "</g>\n";
      continue;
    }
    // Consecutive points on the same 0.1 px are one: a 10 kHz trajectory stays small.
    std::string pts, last;
    for (size_t i = 0; i < ln.x.size(); ++i) {
      std::string pt = num(l.px(ln.x[i]), 1) + "," + num(l.py(ln.y[i]), 1);
      if (pt == last) continue;
      pts += (pts.empty() ? "" : " ") + pt;
      last = std::move(pt);
    }
    o << "<polyline fill=\"none\" stroke=\"" << escape(ln.color) << "\" stroke-width=\""
      << num(ln.width) << "\" stroke-linejoin=\"round\""
      << (ln.dashed ? " stroke-dasharray=\"6 4\"" : "") << " points=\"" << pts << "\"/>\n";
  }
  o << "</g>\n";
  // Marks and rule labels are not clipped: a label may reach into the margin.
  o << "<g font-size=\"11\">\n";
  for (const auto &r : p.rules) {
    if (r.label.empty()) continue;
    if (r.vertical)
      w.text(l.px(r.at) + 3, l.y0 + 12, r.label, "start",
             (" fill=\"" + escape(r.color) + "\"").c_str());
    else
      w.text(l.x1 - 4, l.py(r.at) - 4, r.label, "end",
             (" fill=\"" + escape(r.color) + "\"").c_str());
  }
  std::vector<LabelSpot> taken;
  for (const auto &m : p.marks) {
    o << "<circle cx=\"" << num(l.px(m.x)) << "\" cy=\"" << num(l.py(m.y)) << "\" r=\""
      << num(m.radius) << "\" fill=\"" << escape(m.color)
      << "\" stroke=\"#ffffff\" stroke-width=\"1\"/>\n";
    LabelSpot spot;
    if (!m.label.empty() &&
        place_label(l.px(m.x), l.py(m.y), m.radius, m.label.size(), taken, &spot))
      w.text(spot.x, spot.y, m.label, spot.anchor_end ? "end" : "start",
             (" fill=\"" + escape(m.color) + "\"").c_str());
  }
  o << "</g>\n";
}

}  // namespace

bool place_label(double px, double py, double radius, size_t chars, std::vector<LabelSpot> &taken,
                 LabelSpot *out) {
  constexpr double font = 11, em = 0.6 * font;
  const double width = em * static_cast<double>(chars);
  const double gap = radius + 2;
  const double above = py - radius, below = py + radius + font - 2;  // baselines
  const LabelSpot spots[4] = {
      {px + gap, above, false, px + gap, above - font + 2, px + gap + width, above + 2},
      {px + gap, below, false, px + gap, below - font + 2, px + gap + width, below + 2},
      {px - gap, above, true, px - gap - width, above - font + 2, px - gap, above + 2},
      {px - gap, below, true, px - gap - width, below - font + 2, px - gap, below + 2},
  };
  for (const LabelSpot &s : spots) {
    const bool free = std::none_of(taken.begin(), taken.end(), [&s](const LabelSpot &t) {
      return s.left < t.right && t.left < s.right && s.top < t.bottom && t.top < s.bottom;
    });
    if (!free) continue;
    taken.push_back(s);
    *out = s;
    return true;
  }
  return false;
}

std::string render(const Figure &f) {
  require(valid_id(f.id), DP_ERR_INVALID_ARGUMENT,
          "figure id '" + excerpt(f.id) +
              "' must start with a letter and hold only letters, digits, '_' and '-'");
  require(!f.panels.empty(), DP_ERR_INVALID_ARGUMENT, "figure '" + f.id + "' has no panels");
  require(std::isfinite(f.width) && std::isfinite(f.height) && f.width > 0 && f.height > 0,
          DP_ERR_OUT_OF_RANGE, "figure '" + f.id + "': its size must be > 0 px");
  std::vector<PanelLayout> layouts;
  for (const auto &p : f.panels)
    layouts.push_back(layout_panel(p));  // throws before writing anything

  std::ostringstream o;
  Writer w(o);
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" id=\"" << f.id << "\" width=\""
    << num(f.width) << "\" height=\"" << num(f.height) << "\" viewBox=\"0 0 " << num(f.width) << " "
    << num(f.height)
    << "\" font-family=\"DejaVu Sans, Liberation Sans, Arial, sans-serif\" font-size=\"12\">\n";
  o << "<title>" << escape(f.title) << "</title>\n";
  o << "<rect width=\"" << num(f.width) << "\" height=\"" << num(f.height)
    << "\" fill=\"#ffffff\"/>\n<defs>\n";
  for (size_t k = 0; k < layouts.size(); ++k) {
    const auto &l = layouts[k];
    o << "<clipPath id=\"" << f.id << "-clip" << k << "\"><rect x=\"" << num(l.x0) << "\" y=\""
      << num(l.y0) << "\" width=\"" << num(l.x1 - l.x0) << "\" height=\"" << num(l.y1 - l.y0)
      << "\"/></clipPath>\n";
  }
  o << "</defs>\n";
  for (size_t k = 0; k < layouts.size(); ++k) {
    o << "<g class=\"panel\">\n";
    axes(w, f.panels[k], layouts[k]);
    data(w, f.panels[k], layouts[k], f.id + "-clip" + std::to_string(k));
    legend(w, f.panels[k]);
    o << "</g>\n";
  }
  o << "</svg>\n";
  return o.str();
}

}  // namespace dp::svg
