// The report's plots from known data (units, outlines, bad input) and from a real
// planned path (the clearance curve against the path certificate), and the page of an
// empty run.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include "core/error.hpp"
#include "io/svg_chart.hpp"
#include "report/plots.hpp"
#include "report/report.hpp"

namespace {

using namespace dp::report;

dp_status render_status(const dp::svg::Figure &f, std::string *message = nullptr) {
  try {
    dp::svg::render(f);
  } catch (const dp::Error &e) {
    if (message) *message = e.what();
    return e.status();
  }
  return DP_OK;
}

// A cube of side 1 m centred on the origin, as 12 triangles (outward normals).
PathPlot::Obstacle cube() {
  PathPlot::Obstacle o;
  o.name = "cube";
  auto v = [](int i) { return Point3{(i & 1) - 0.5, ((i >> 1) & 1) - 0.5, ((i >> 2) & 1) - 0.5}; };
  const int t[12][3] = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
                        {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
  for (const auto &tri : t) o.triangles.push_back({v(tri[0]), v(tri[1]), v(tri[2])});
  return o;
}

TEST(PathFigure, ACubeSeenAlongAnAxisIsASquareOutline) {
  PathPlot p;
  p.obstacles.push_back(cube());
  p.path = {{-1, 0, 0.6}, {1, 0, 0.6}};
  const auto f = path_figure(p);
  ASSERT_EQ(f.panels.size(), 3u);
  for (const auto &panel : f.panels) {
    ASSERT_EQ(panel.shapes.size(), 1u);
    const auto &s = panel.shapes[0];
    EXPECT_EQ(s.polygons.size(), 4u)
        << panel.title;  // the two faces facing the view; sides are edge-on
    EXPECT_EQ(s.edges.size(), 4u) << panel.title;  // the square; no triangulation diagonal
    for (const auto &[a, b] : s.edges)
      for (double c : {a.first, a.second, b.first, b.second})
        EXPECT_NEAR(std::fabs(c), 500, 1e-6);  // mm
    EXPECT_TRUE(panel.equal_aspect);
  }
  EXPECT_EQ(f.panels[0].shapes[0].name, "obstacles");
  EXPECT_EQ(f.panels[0].title, "xy projection");
  EXPECT_EQ(f.panels[2].y.label, "z (mm)");
  // The path (at mm scale) sets the view: x from -1000 mm to 1000 mm plus a margin.
  EXPECT_LT(f.panels[0].x.lo, -1000);
  EXPECT_GT(f.panels[0].x.hi, 1000);
  EXPECT_EQ(render_status(f), DP_OK);
}

TEST(RankingFigure, AnglesInDegreesPositionsInMillimetres) {
  RankingPlot p;
  p.coordinate = "pitch";
  p.angular = true;
  p.order = 2;
  p.t = {0, 1, 2};
  p.value = {0, 0.5, 1};
  p.curve_t = {0, 2};
  p.curve_value = {0, 1};
  p.curve_derivative = {0.25, 0.25};
  p.keys.push_back({1, 1, 1.0, 0.5, 0.25, true});
  auto f = ranking_figure(p);
  ASSERT_EQ(f.panels.size(), 2u);
  EXPECT_EQ(f.panels[0].y.label, "pitch (deg)");
  EXPECT_EQ(f.panels[1].y.label, "D2 (deg/s\u00B2)");
  ASSERT_EQ(f.panels[0].marks.size(), 1u);
  EXPECT_NEAR(f.panels[0].marks[0].y, 0.5 * 180 / M_PI, 1e-12);
  EXPECT_EQ(f.panels[0].marks[0].label, "#1");
  EXPECT_EQ(f.panels[0].marks[0].color, "#d62728");  // used by the path
  EXPECT_EQ(f.panels[0].x.lo, f.panels[1].x.lo);     // one time axis
  EXPECT_EQ(render_status(f), DP_OK);
  p.angular = false;
  p.coordinate = "z";
  f = ranking_figure(p);
  EXPECT_EQ(f.panels[0].y.label, "z (mm)");
  EXPECT_NEAR(f.panels[0].lines[0].y[2], 1000, 1e-12);
}

TEST(RankingFigure, EmptyRankingIsTooFewPoses) {
  RankingPlot p;
  p.coordinate = "x";
  std::string m;
  EXPECT_EQ(render_status(ranking_figure(p), &m), DP_ERR_TOO_FEW_POSES);
  EXPECT_NE(m.find("has no data"), std::string::npos) << m;
}

TEST(JointsFigure, LimitsAreRulesAndNanIsNamed) {
  JointsPlot p;
  p.t = {0, 1, 2};
  p.velocity_scaling = 0.5;
  JointsPlot::Joint j;
  j.name = "elbow";
  j.q = {0, 0.5, 1};
  j.v = {0, 1, 0};
  j.position_limits = std::make_pair(-2.0, 2.0);
  j.max_velocity = 3;
  p.joints.push_back(j);
  auto f = joints_figure(p);
  ASSERT_EQ(f.panels.size(), 2u);
  EXPECT_EQ(f.panels[0].rules.size(), 2u);
  EXPECT_EQ(f.panels[0].rules[1].at, 2.0);
  ASSERT_EQ(f.panels[1].rules.size(), 4u);  // +-limit and +-scaled limit
  EXPECT_EQ(f.panels[1].rules[2].at, 1.5);
  EXPECT_EQ(f.panels[1].rules[2].label, "scaled limit (x0.5)");
  EXPECT_EQ(render_status(f), DP_OK);
  p.joints[0].v[1] = NAN;
  std::string m;
  EXPECT_EQ(render_status(joints_figure(p), &m), DP_ERR_NOT_FINITE);
  EXPECT_NE(m.find("plot 'elbow: velocity'"), std::string::npos) << m;
  EXPECT_NE(m.find("y[1] is NaN"), std::string::npos) << m;
}

struct Owned {
  dp_scene *scene = nullptr;
  dp_demo *demo = nullptr;
  dp_path *path = nullptr;
  ~Owned() {
    dp_path_destroy(path);
    dp_demo_destroy(demo);
    dp_scene_destroy(scene);
  }
};

TEST(ClearancePlot, APlannedPathKeepsItsCertificate) {
  const std::string dir = std::string(DEMOPLAN_SOURCE_DIR) + "/examples/scenes/l_insertion/";
  Owned h;
  ASSERT_EQ(dp_scene_load((dir + "scene.json").c_str(), &h.scene), DP_OK) << dp_last_error();
  ASSERT_EQ(dp_demo_load_csv((dir + "demo.csv").c_str(), &h.demo), DP_OK) << dp_last_error();
  dp_plan_def def;
  dp_plan_def_init(&def);
  def.seed = 1;
  def.time_limit = 30;
  ASSERT_EQ(dp_plan_object(h.scene, h.demo, &def, &h.path), DP_OK) << dp_last_error();
  ASSERT_EQ(dp_path_status(h.path), DP_PLAN_SOLVED) << dp_path_message(h.path);
  dp_path_certificate cert;
  ASSERT_EQ(dp_path_get_certificate(h.path, &cert), DP_OK);

  const ClearancePlot c = clearance_plot_data(h.scene, h.path);
  size_t n = 0;
  ASSERT_EQ(dp_path_poses(h.path, nullptr, 0, &n), DP_OK);
  EXPECT_EQ(c.waypoint_s.size(), n);
  EXPECT_LE(c.s.size(), kClearanceSamples + n);
  EXPECT_GE(c.s.size(), kClearanceSamples);
  EXPECT_TRUE(std::is_sorted(c.s.begin(), c.s.end()));
  EXPECT_EQ(c.s.front(), 0);
  EXPECT_EQ(c.s.back(), c.waypoint_s.back());
  // The certificate's bound: nowhere along the path is the part closer than this.
  const double bound = cert.min_clearance - cert.clearance_step / 2;
  for (double d : c.clearance) EXPECT_GE(d, bound - 1e-9);
  EXPECT_EQ(c.certified_min, cert.min_clearance);
  // The part ends in the slot: the smallest clearance is well under 5 mm.
  EXPECT_LT(*std::min_element(c.clearance.begin(), c.clearance.end()), 0.005);
  EXPECT_EQ(render_status(clearance_figure(c)), DP_OK);

  // Path data of the same run: the scene's obstacle, the demonstration, the used key poses.
  const PathPlot p = path_plot_data(h.scene, h.demo, h.path);
  ASSERT_EQ(p.obstacles.size(), 1u);
  EXPECT_EQ(p.obstacles[0].name, "G");
  EXPECT_EQ(p.path.size(), n);
  EXPECT_EQ(p.demo.size(), dp_demo_count(h.demo));
  ASSERT_TRUE(p.goal.has_value());
  EXPECT_NEAR((*p.goal)[0], 0.0625, 1e-12);
}

TEST(ReportPage, AnEmptyRunSaysWhatIsMissing) {
  dp::task::TaskResult r;
  r.task_file = "t<1>.json";
  r.status = DP_ERR_IO;
  r.failed_stage = "scene";
  r.message = "scene: cannot read 'a&b.json'";
  dp::task::StageReport s;
  s.name = "scene";
  s.state = DP_STAGE_FAILED;
  s.status = DP_ERR_IO;
  s.outcome = "error";
  s.message = r.message;
  r.stages.push_back(s);
  const std::string page = report_html(r);
  EXPECT_EQ(page.find("<svg"), std::string::npos);
  EXPECT_NE(page.find("t&lt;1&gt;.json"), std::string::npos);
  EXPECT_NE(
      page.find("No scene: the scene stage failed: scene: cannot read &apos;a&amp;b.json&apos;"),
      std::string::npos);
  EXPECT_NE(page.find("No ranking: the task has no ranking stage."), std::string::npos);
  EXPECT_NE(page.find("No trajectory: the task names no robot."), std::string::npos);
}

}  // namespace
