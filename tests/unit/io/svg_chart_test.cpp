// The SVG chart writer: where data lands, axis ranges and ticks, escaping, and the
// statuses of bad input (NaN, empty, mismatched sizes, bad ids).
#include "io/svg_chart.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <regex>
#include <string>

#include "core/error.hpp"
#include "io/svg_text.hpp"

namespace {

using namespace dp::svg;

Panel simple_panel() {
  Panel p;
  p.title = "t";
  p.x = {"time (s)", 0, 10};
  p.y = {"value (mm)", -1, 1};
  p.width = 400;
  p.height = 300;
  return p;
}

Figure figure_of(Panel p) {
  Figure f;
  f.id = "fig";
  f.title = "a test";
  f.width = 400;
  f.height = 300;
  f.panels.push_back(std::move(p));
  return f;
}

dp_status status_of(const Figure &f) {
  try {
    render(f);
  } catch (const dp::Error &e) {
    return e.status();
  }
  return DP_OK;
}

std::string message_of(const Figure &f) {
  try {
    render(f);
  } catch (const dp::Error &e) {
    return e.what();
  }
  return "";
}

TEST(SvgText, EscapesMarkupQuotesAndControlBytes) {
  EXPECT_EQ(escape("a<b>&\"c'"), "a&lt;b&gt;&amp;&quot;c&apos;");
  EXPECT_EQ(escape("x\x01y"), "x\xEF\xBF\xBDy");                // XML forbids U+0001
  EXPECT_EQ(escape("bad\xC3"), "bad\xEF\xBF\xBD");              // a cut UTF-8 sequence
  EXPECT_EQ(escape("\xC3\xA9t\xC3\xA9"), "\xC3\xA9t\xC3\xA9");  // valid UTF-8 stays
  EXPECT_EQ(escape("tab\tnl\n"), "tab\tnl\n");
}

TEST(SvgText, NumbersAreShortAndLocaleFree) {
  EXPECT_EQ(num(1.0), "1");
  EXPECT_EQ(num(1.255, 1), "1.3");
  EXPECT_EQ(num(-0.001), "0");
  EXPECT_EQ(num(12.5), "12.5");
  EXPECT_EQ(num(-3.14159, 3), "-3.142");
  EXPECT_EQ(num(1e20, 0), "100000000000000000000");
}

TEST(SvgLayout, AKnownPointLandsWhereItShould) {
  Panel p = simple_panel();
  p.marks.push_back({5, 0, "", "#000"});
  const PanelLayout l = layout_panel(p);
  EXPECT_DOUBLE_EQ(l.x0, kMarginLeft);
  EXPECT_DOUBLE_EQ(l.x1, 400 - kMarginRight);
  EXPECT_DOUBLE_EQ(l.px(0), l.x0);
  EXPECT_DOUBLE_EQ(l.px(10), l.x1);
  EXPECT_DOUBLE_EQ(l.py(-1), l.y1);  // up is smaller in SVG
  EXPECT_DOUBLE_EQ(l.py(1), l.y0);
  const double cx = (l.x0 + l.x1) / 2, cy = (l.y0 + l.y1) / 2;
  const std::string svg = render(figure_of(p));
  const std::string circle = "<circle cx=\"" + num(cx) + "\" cy=\"" + num(cy) + "\"";
  EXPECT_NE(svg.find(circle), std::string::npos) << circle << "\n" << svg;
}

TEST(SvgLayout, RangeFromDataWithMargin) {
  Panel p;
  p.title = "auto";
  Line l;
  l.x = {0, 1, 2};
  l.y = {10, 30, 20};
  p.lines.push_back(l);
  const PanelLayout pl = layout_panel(p);
  EXPECT_NEAR(pl.xlo, -0.08, 1e-12);
  EXPECT_NEAR(pl.xhi, 2.08, 1e-12);
  EXPECT_NEAR(pl.ylo, 10 - 0.8, 1e-12);
  EXPECT_NEAR(pl.yhi, 30 + 0.8, 1e-12);
  // A constant series still gets a range around it.
  p.lines[0].y = {5, 5, 5};
  const PanelLayout c = layout_panel(p);
  EXPECT_LT(c.ylo, 5);
  EXPECT_GT(c.yhi, 5);
}

TEST(SvgLayout, EqualAspectGivesOneScale) {
  Panel p;
  p.title = "xy";
  p.width = 600;
  p.height = 300;
  p.equal_aspect = true;
  p.marks = {{0, 0, "", "#000"}, {10, 10, "", "#000"}};
  const PanelLayout l = layout_panel(p);
  const double sx = (l.x1 - l.x0) / (l.xhi - l.xlo), sy = (l.y1 - l.y0) / (l.yhi - l.ylo);
  EXPECT_NEAR(sx, sy, 1e-9);
  EXPECT_LE(l.ylo, 0);
  EXPECT_GE(l.yhi, 10);
}

TEST(SvgLayout, LogAxisPutsDecadesEvenly) {
  Panel p = simple_panel();
  p.y = {"clearance (mm)", 0.01, 100, true};
  const PanelLayout l = layout_panel(p);
  EXPECT_NEAR(l.py(1) - l.py(10), l.py(0.1) - l.py(1), 1e-9);
  EXPECT_DOUBLE_EQ(l.py(0), l.y1);  // touching (0) is drawn at the low end
  const std::string svg = render(figure_of(p));
  for (const char *t : {">0.01<", ">0.1<", ">1<", ">10<", ">100<"})
    EXPECT_NE(svg.find(t), std::string::npos) << t;
}

TEST(SvgTicks, OneTwoFiveSteps) {
  EXPECT_EQ(nice_ticks(0, 10, 5), (std::vector<double>{0, 2, 4, 6, 8, 10}));
  EXPECT_EQ(nice_ticks(-0.3, 0.3, 6), (std::vector<double>{-0.3, -0.2, -0.1, 0, 0.1, 0.2, 0.3}));
  const auto t = nice_ticks(0.13, 0.87, 4);
  ASSERT_FALSE(t.empty());
  EXPECT_GE(t.front(), 0.13);
  EXPECT_LE(t.back(), 0.87);
  EXPECT_TRUE(nice_ticks(1, 1).empty());
  EXPECT_EQ(tick_label(0.30000000000000004, 0.1), "0.3");
  EXPECT_EQ(tick_label(20, 5), "20");
}

TEST(SvgRender, NamesAreEscapedAndTheDocumentIsSvg11) {
  Panel p = simple_panel();
  p.title = "<joint> & \"A\"";
  Line l;
  l.name = "J<1>";
  l.color = "#123456";
  l.x = {0, 10};
  l.y = {0, 1};
  p.lines.push_back(l);
  const std::string svg = render(figure_of(p));
  EXPECT_EQ(svg.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\"", 0), 0u);
  EXPECT_NE(svg.find("&lt;joint&gt; &amp; &quot;A&quot;"), std::string::npos);
  EXPECT_NE(svg.find("J&lt;1&gt;"), std::string::npos);
  EXPECT_EQ(svg.find("<joint>"), std::string::npos);
  EXPECT_EQ(svg.find("J<1>"), std::string::npos);
  EXPECT_NE(svg.find("time (s)"), std::string::npos);
  EXPECT_NE(svg.find("value (mm)"), std::string::npos);
  EXPECT_EQ(render(figure_of(p)), svg);  // deterministic
}

TEST(SvgRender, RepeatedPointsAreDroppedFromALine) {
  Panel p = simple_panel();
  Line l;
  l.x = {0, 1e-6, 2e-6, 10};
  l.y = {0, 0, 0, 0};
  p.lines.push_back(l);
  const std::string svg = render(figure_of(p));
  const std::smatch m = [&] {
    std::smatch r;
    std::regex_search(svg, r, std::regex("points=\"([^\"]*)\""));
    return r;
  }();
  ASSERT_FALSE(m.empty());
  EXPECT_EQ(std::count(m[1].first, m[1].second, ','), 2);
}

TEST(SvgRender, NanIsNotFiniteNamingTheSeriesAndIndex) {
  Panel p = simple_panel();
  Line l;
  l.name = "velocity";
  l.x = {0, 1, 2};
  l.y = {0, NAN, 1};
  p.lines.push_back(l);
  EXPECT_EQ(status_of(figure_of(p)), DP_ERR_NOT_FINITE);
  EXPECT_NE(message_of(figure_of(p)).find("line 'velocity' y[1] is NaN"), std::string::npos)
      << message_of(figure_of(p));
  Panel q = simple_panel();
  q.marks.push_back({INFINITY, 0, "", "#000"});
  EXPECT_EQ(status_of(figure_of(q)), DP_ERR_NOT_FINITE);
}

TEST(SvgRender, EmptyOrMalformedInputHasItsOwnStatus) {
  Panel empty;
  empty.title = "nothing";
  EXPECT_EQ(status_of(figure_of(empty)), DP_ERR_TOO_FEW_POSES);
  EXPECT_NE(message_of(figure_of(empty)).find("plot 'nothing' has no data"), std::string::npos);

  Panel p = simple_panel();
  Line l;
  l.x = {0, 1};
  l.y = {0};
  p.lines.push_back(l);
  EXPECT_EQ(status_of(figure_of(p)), DP_ERR_INVALID_ARGUMENT);

  Panel r = simple_panel();
  r.x = {"x", 2, 1};
  EXPECT_EQ(status_of(figure_of(r)), DP_ERR_OUT_OF_RANGE);
  Panel g = simple_panel();
  g.y = {"y", -1, 1, true};
  EXPECT_EQ(status_of(figure_of(g)), DP_ERR_OUT_OF_RANGE);  // log axis through 0

  Figure f = figure_of(simple_panel());
  f.id = "1bad id";
  EXPECT_EQ(status_of(f), DP_ERR_INVALID_ARGUMENT);
  Figure none;
  none.id = "none";
  EXPECT_EQ(status_of(none), DP_ERR_INVALID_ARGUMENT);
}

TEST(SvgRender, ShapesBecomeOnePathPerObstacle) {
  Panel p = simple_panel();
  Shape s;
  s.name = "G";
  s.fill = "#ccc";
  s.stroke = "#666";
  s.polygons = {{{1, 0}, {2, 0}, {2, 0.5}}, {{3, 0}, {4, 0}, {4, 0.5}}};
  s.edges = {{{1, 0}, {2, 0}}};
  p.shapes.push_back(s);
  const std::string svg = render(figure_of(p));
  EXPECT_EQ(std::count(svg.begin(), svg.end(), 'Z'), 2);
  Panel bad = p;
  bad.shapes[0].polygons[1].pop_back();
  EXPECT_EQ(status_of(figure_of(bad)), DP_ERR_INVALID_ARGUMENT);
}

// Labels of marks on one spot go round it, never over each other, and are left out when
// no side is free; the marks themselves are all drawn.
TEST(SvgLabels, CrowdedMarksNeverOverlapTheirLabels) {
  std::vector<LabelSpot> taken;
  LabelSpot spots[5];
  bool placed[5];
  for (int i = 0; i < 5; ++i) placed[i] = place_label(100, 100, 4, 3, taken, &spots[i]);
  EXPECT_TRUE(placed[0] && placed[1] && placed[2] && placed[3]);
  EXPECT_FALSE(placed[4]);
  ASSERT_EQ(taken.size(), 4u);
  EXPECT_FALSE(spots[0].anchor_end);
  EXPECT_GT(spots[0].left, 100);      // right of the mark
  EXPECT_LT(spots[0].bottom, 100.5);  // above its centre line
  EXPECT_TRUE(spots[2].anchor_end);
  EXPECT_LT(spots[2].right, 100);  // left of the mark
  for (size_t a = 0; a < taken.size(); ++a)
    for (size_t b = a + 1; b < taken.size(); ++b) {
      const LabelSpot &s = taken[a], &t = taken[b];
      EXPECT_FALSE(s.left < t.right && t.left < s.right && s.top < t.bottom && t.top < s.bottom)
          << a << " " << b;
    }
  // A mark far away gets its first choice again.
  LabelSpot far;
  EXPECT_TRUE(place_label(300, 100, 4, 3, taken, &far));
  EXPECT_FALSE(far.anchor_end);

  Panel p = simple_panel();
  for (int i = 0; i < 6; ++i) p.marks.push_back({2.0, 0.5, "#" + std::to_string(i), "#d62728", 4});
  const std::string svg = render(figure_of(p));
  size_t circles = 0, labels = 0;
  for (size_t at = svg.find("<circle"); at != std::string::npos; at = svg.find("<circle", at + 1))
    ++circles;
  for (int i = 0; i < 6; ++i)
    labels += svg.find(">#" + std::to_string(i) + "<") != std::string::npos;
  EXPECT_GE(circles, 6u);
  EXPECT_EQ(labels, 4u);
}

}  // namespace
