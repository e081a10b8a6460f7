// Plot (b): the part's path in three projections with the obstacles' outlines.
#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <set>

#include "core/error.hpp"
#include "report/plots.hpp"

namespace dp::report {

namespace {

void check(dp_status s) {
  if (s != DP_OK) throw_status(s);
}

std::vector<Point3> positions(const std::vector<double> &poses7) {
  std::vector<Point3> out;
  for (size_t i = 0; i + 7 <= poses7.size(); i += 7)
    out.push_back({poses7[i], poses7[i + 1], poses7[i + 2]});
  return out;
}

PathPlot::Obstacle obstacle(const dp_scene *scene, size_t i) {
  PathPlot::Obstacle o;
  o.name = dp_scene_obstacle_name(scene, i);
  double pose[7], m[16];
  check(dp_scene_obstacle_info(scene, i, pose, nullptr));
  check(dp_pose_to_matrix(pose, m));
  dp_mesh *raw = nullptr;
  check(dp_scene_obstacle_mesh(scene, i, &raw));
  std::unique_ptr<dp_mesh, void (*)(dp_mesh *)> mesh(raw, dp_mesh_destroy);
  const auto v = fetch<double>(
      [&](double *b, size_t c, size_t *n) { return dp_mesh_vertices(mesh.get(), b, c, n); }, 3);
  const auto t = fetch<uint32_t>(
      [&](uint32_t *b, size_t c, size_t *n) { return dp_mesh_triangles(mesh.get(), b, c, n); }, 3);
  auto world = [&](uint32_t k) {
    Point3 p;
    for (int r = 0; r < 3; ++r)
      p[r] = m[4 * r] * v[3 * k] + m[4 * r + 1] * v[3 * k + 1] + m[4 * r + 2] * v[3 * k + 2] +
             m[4 * r + 3];
    return p;
  };
  for (size_t k = 0; k + 3 <= t.size(); k += 3)
    o.triangles.push_back({world(t[k]), world(t[k + 1]), world(t[k + 2])});
  return o;
}

using P2 = std::pair<double, double>;

// Vertices are matched by position (STL repeats them per triangle): 0.1 um grid.
std::array<long long, 3> key3(const Point3 &p) {
  return {std::llround(p[0] * 1e7), std::llround(p[1] * 1e7), std::llround(p[2] * 1e7)};
}

// One obstacle seen along axis `view` (drop coordinate `view`, keep a, b): its faces
// that do not project to a line, and its outline: edges between a face turned towards
// the viewer and one turned away or edge-on, and open edges (the silhouette and the
// visible creases, without the triangulation's inner edges). In mm.
svg::Shape project(const PathPlot::Obstacle &o, int a, int b, bool first) {
  svg::Shape s;
  s.name = first ? "obstacles" : "";
  s.fill = "#dcdcdc";
  s.stroke = "#7f7f7f";
  using Key = std::array<long long, 3>;
  std::map<std::pair<Key, Key>, std::vector<int>> faces_of_edge;
  for (const auto &tri : o.triangles) {
    const double area = (tri[1][a] - tri[0][a]) * (tri[2][b] - tri[0][b]) -
                        (tri[2][a] - tri[0][a]) * (tri[1][b] - tri[0][b]);
    const double scale = 1e-12;  // m^2: below it the face is edge-on
    const int side = area > scale ? 1 : area < -scale ? -1 : 0;
    if (side != 0) {
      // One winding for all: a back face over a front face would cancel its fill.
      std::vector<P2> poly;
      for (const auto &p : tri) poly.push_back({p[a] * 1000, p[b] * 1000});
      if (side < 0) std::swap(poly[1], poly[2]);
      s.polygons.push_back(std::move(poly));
    }
    for (int e = 0; e < 3; ++e) {
      Key k0 = key3(tri[e]), k1 = key3(tri[(e + 1) % 3]);
      if (k1 < k0) std::swap(k0, k1);
      faces_of_edge[{k0, k1}].push_back(side);
    }
  }
  std::set<std::pair<std::pair<long long, long long>, std::pair<long long, long long>>> drawn;
  for (const auto &[edge, sides] : faces_of_edge) {
    // The first side by value: C++17 lambdas cannot capture a structured binding (clang).
    const bool outline =
        sides.size() == 1 ||
        std::any_of(sides.begin(), sides.end(), [first = sides[0]](int x) { return x != first; });
    if (!outline) continue;
    std::pair<long long, long long> p0{edge.first[a], edge.first[b]},
        p1{edge.second[a], edge.second[b]};
    if (p0 == p1) continue;  // seen end-on
    if (p1 < p0) std::swap(p0, p1);
    if (!drawn.insert({p0, p1}).second) continue;  // the same line from the far side
    s.edges.push_back({{p0.first * 1e-4, p0.second * 1e-4}, {p1.first * 1e-4, p1.second * 1e-4}});
  }
  return s;
}

}  // namespace

PathPlot path_plot_data(const dp_scene *scene, const dp_demo *demo, const dp_path *path) {
  PathPlot p;
  for (size_t i = 0; i < dp_scene_obstacle_count(scene); ++i)
    p.obstacles.push_back(obstacle(scene, i));
  double pose[7];
  if (dp_scene_start(scene, pose) == DP_OK) p.start = Point3{pose[0], pose[1], pose[2]};
  if (dp_scene_goal(scene, pose) == DP_OK) p.goal = Point3{pose[0], pose[1], pose[2]};
  dp_clear_error();
  if (demo) {
    p.demo = positions(fetch<double>(
        [&](double *b, size_t c, size_t *n) { return dp_demo_poses(demo, b, c, n); }, 7));
  }
  if (path) {
    p.path = positions(fetch<double>(
        [&](double *b, size_t c, size_t *n) { return dp_path_poses(path, b, c, n); }, 7));
    p.raw_path = positions(fetch<double>(
        [&](double *b, size_t c, size_t *n) { return dp_path_raw_poses(path, b, c, n); }, 7));
    if (demo)
      for (uint64_t i : fetch<uint64_t>([&](uint64_t *b, size_t c, size_t *n) {
             return dp_path_used_keyposes(path, b, c, n);
           }))
        if (i < p.demo.size()) p.used.push_back({i, p.demo[i]});
  }
  return p;
}

svg::Figure path_figure(const PathPlot &p) {
  svg::Figure f;
  f.id = "path";
  f.title =
      "The part's path in the xy, xz and yz planes, with the obstacles, the demonstration and the "
      "used key poses";
  f.width = 1080;
  f.height = 400;
  // The view frames the motion (path, demonstration, start, goal), not a large base plate.
  Point3 lo{INFINITY, INFINITY, INFINITY}, hi{-INFINITY, -INFINITY, -INFINITY};
  auto grow = [&](const Point3 &q) {
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], q[k]), hi[k] = std::max(hi[k], q[k]);
  };
  for (const auto &q : p.path) grow(q);
  for (const auto &q : p.raw_path) grow(q);
  for (const auto &q : p.demo) grow(q);
  if (p.start) grow(*p.start);
  if (p.goal) grow(*p.goal);
  // Obstacles near the motion widen the view (up to half the motion's extent, at least
  // 2 cm, beyond it): the slot the part enters shows whole, a large base plate does not.
  Point3 near_lo = lo, near_hi = hi;
  for (int c = 0; c < 3; ++c) {
    if (!(lo[c] <= hi[c])) continue;
    const double reach = std::max(0.5 * (hi[c] - lo[c]), 0.02);
    for (const auto &o : p.obstacles)
      for (const auto &tri : o.triangles)
        for (const auto &v : tri) {
          near_lo[c] = std::min(near_lo[c], std::max(v[c], lo[c] - reach));
          near_hi[c] = std::max(near_hi[c], std::min(v[c], hi[c] + reach));
        }
  }
  lo = near_lo, hi = near_hi;
  const char *axis[3] = {"x", "y", "z"};
  const int planes[3][2] = {{0, 1}, {0, 2}, {1, 2}};
  for (int k = 0; k < 3; ++k) {
    const int a = planes[k][0], b = planes[k][1];
    svg::Panel panel;
    panel.title = std::string(axis[a]) + axis[b] + " projection";
    panel.left = 360.0 * k;
    panel.width = 360;
    panel.height = f.height;
    panel.equal_aspect = true;
    panel.x.label = std::string(axis[a]) + " (mm)";
    panel.y.label = std::string(axis[b]) + " (mm)";
    for (int c : {a, b}) {
      if (!(lo[c] <= hi[c])) continue;  // nothing placed: ranges come from the obstacles
      const double pad = std::max(0.05 * (hi[c] - lo[c]), 0.002);
      svg::Axis &ax = c == a ? panel.x : panel.y;
      ax.lo = (lo[c] - pad) * 1000;
      ax.hi = (hi[c] + pad) * 1000;
    }
    for (size_t i = 0; i < p.obstacles.size(); ++i)
      panel.shapes.push_back(project(p.obstacles[i], a, b, i == 0 && k == 0));
    // The legend is spread over the three panels (each is narrow): `in` is the panel of this entry.
    auto line = [&](const std::vector<Point3> &pts, const char *name, const char *color,
                    double width, int in) {
      svg::Line l{k == in ? name : "", color, {}, {}, width};
      for (const auto &q : pts) l.x.push_back(q[a] * 1000), l.y.push_back(q[b] * 1000);
      panel.lines.push_back(std::move(l));
    };
    if (!p.demo.empty()) line(p.demo, "demonstration", "#1f77b4", 1.2, 0);
    if (!p.raw_path.empty()) {
      line(p.raw_path, "before shortcuts", "#ffbb78", 1.4, 1);
      panel.lines.back().dashed = true;
    }
    if (!p.path.empty()) line(p.path, "planned path", "#ff7f0e", 2.2, 1);
    for (const auto &u : p.used)
      panel.marks.push_back(
          {u.p[a] * 1000, u.p[b] * 1000, "#" + std::to_string(u.index), "#d62728", 4});
    if (p.start)
      panel.marks.push_back({(*p.start)[a] * 1000, (*p.start)[b] * 1000, "start", "#2ca02c", 4.5});
    if (p.goal)
      panel.marks.push_back({(*p.goal)[a] * 1000, (*p.goal)[b] * 1000, "goal", "#8c564b", 4.5});
    if (k == 2) panel.mark_legend = {{"used key pose (#index)", "#d62728"}};
    f.panels.push_back(std::move(panel));
  }
  return f;
}

}  // namespace dp::report
