// A small 2-D chart writer: a figure of panels, each with its own axes (linear or log,
// "nice" 1-2-5 ticks, a grid, labels with units), lines, point marks, filled shapes and
// horizontal reference rules, written as one SVG 1.1 document. Plots need no plotting
// library; the same figure always gives the same bytes.
#pragma once

#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace dp::svg {

struct Axis {
  std::string label;  // with its unit, e.g. "time (s)"
  // Both set (lo < hi): a fixed range; otherwise (NaN) the data's range plus 4 % each side.
  double lo = std::numeric_limits<double>::quiet_NaN();
  double hi = std::numeric_limits<double>::quiet_NaN();
  bool log = false;  // log10 scale: data <= 0 is drawn at the axis' low end
};

struct Line {
  std::string name, color;  // name shown in the legend when not empty
  std::vector<double> x, y;
  double width = 1.5;
  bool dashed = false;
  bool dots = false;  // points as small dots instead of a connected line
};

struct Mark {  // a point with an optional text label beside it
  double x = 0, y = 0;
  std::string label, color;
  double radius = 4;
};

struct Shape {  // filled polygons of one object (e.g. an obstacle's projected triangles)
  std::string name, fill, stroke;
  std::vector<std::vector<std::pair<double, double>>> polygons;                        // data units
  std::vector<std::pair<std::pair<double, double>, std::pair<double, double>>> edges;  // outline
};

struct Rule {  // a horizontal (or vertical) reference line across the plot, e.g. a limit
  double at = 0;
  std::string label, color;
  bool vertical = false;
};

struct Panel {
  std::string title;
  Axis x, y;
  bool equal_aspect = false;  // one data unit is as long on both axes (geometry)
  double left = 0, top = 0, width = 400, height = 300;  // the panel's box in the figure (px)
  std::vector<Shape> shapes;
  std::vector<Line> lines;
  std::vector<Rule> rules;
  std::vector<Mark> marks;
  std::vector<std::pair<std::string, std::string>>
      mark_legend;  // legend (text, colour) of the marks
};

struct Figure {
  std::string id;     // prefix of the document's element ids: unique on a page
  std::string title;  // the document's <title> (what a screen reader says)
  double width = 800, height = 400;
  std::vector<Panel> panels;
};

// Margins of a panel's plot area inside its box (px): room for the title, legend, tick
// labels and axis labels.
constexpr double kMarginLeft = 70, kMarginRight = 16, kMarginTop = 42, kMarginBottom = 46;

// Where data lands: the plot area of a panel and its resolved axis ranges.
struct PanelLayout {
  double x0, y0, x1, y1;      // plot area in px (y0 top, y1 bottom)
  double xlo, xhi, ylo, yhi;  // the axes' resolved ranges (data units)
  bool xlog = false, ylog = false;
  double px(double x) const;  // data x -> px
  double py(double y) const;  // data y -> px (up is smaller)
};

// Resolves a panel's ranges (fixed, or from its data; equal aspect applied). Throws
// dp::Error: NOT_FINITE (a NaN or infinite number, naming the panel, item and index),
// INVALID_ARGUMENT (x and y of a line of different lengths, a polygon of fewer than 3
// points), OUT_OF_RANGE (a fixed range with lo >= hi, a log axis with lo <= 0 or with no
// positive data), TOO_FEW_POSES (a panel with nothing to plot and no fixed range).
PanelLayout layout_panel(const Panel &panel);

// Ticks at 1, 2 or 5 times a power of ten inside [lo, hi], about `target` of them.
std::vector<double> nice_ticks(double lo, double hi, int target = 6);
// Tick label for value v on an axis whose ticks are `step` apart (as many decimals as
// the step needs).
std::string tick_label(double v, double step);

// A mark's label beside its mark: the text's anchor point (SVG "start" or "end") and the
// box it covers (px), by an estimate of 0.6 em per character at 11 px.
struct LabelSpot {
  double x = 0, y = 0;
  bool anchor_end = false;
  double left = 0, top = 0, right = 0, bottom = 0;
};
// The first of four spots around a mark (right above, right below, left above, left
// below) whose box meets none in `taken`; it is added to `taken`. False when all four
// meet one: the label is left out rather than drawn over another (dense key poses).
bool place_label(double px, double py, double radius, size_t chars, std::vector<LabelSpot> &taken,
                 LabelSpot *out);

// The whole document (starting with <svg ...>, no XML declaration, so it can be inlined
// in HTML as is). Throws what layout_panel throws, and INVALID_ARGUMENT for a figure
// without panels, an id that is not [A-Za-z][A-Za-z0-9_-]*, or a size <= 0.
std::string render(const Figure &figure);

}  // namespace dp::svg
