// Plot (d): clearance (the part's distance to the nearest obstacle) along the path,
// measured with dp_scene_distance at poses spaced evenly in motion.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "report/plots.hpp"

namespace dp::report {

namespace {

Eigen::Quaterniond quat(const double *p) {
  return Eigen::Quaterniond(p[3], p[4], p[5], p[6]).normalized();
}

}  // namespace

ClearancePlot clearance_plot_data(const dp_scene *scene, const dp_path *path) {
  ClearancePlot c;
  dp_path_certificate cert;
  if (dp_path_get_certificate(path, &cert) != DP_OK) throw_status(DP_ERR_NULL_POINTER);
  c.certified_min = cert.min_clearance;
  c.margin = cert.clearance_margin;
  const auto poses = fetch<double>(
      [&](double *b, size_t cap, size_t *n) { return dp_path_poses(path, b, cap, n); }, 7);
  const size_t n = poses.size() / 7;
  require(n >= 2, DP_ERR_TOO_FEW_POSES,
          "the path has " + std::to_string(n) + " poses: no clearance to plot");
  // Motion of a segment: translation plus the part's radius times the rotation angle,
  // the bound on how far any point of the part moved (the certificate's measure).
  const double radius = std::isfinite(cert.part_radius) ? cert.part_radius : 0;
  std::vector<double> length(n - 1);
  double total = 0;
  for (size_t i = 0; i + 1 < n; ++i) {
    const double *a = &poses[7 * i], *b = &poses[7 * i + 7];
    const double dp = std::hypot(b[0] - a[0], b[1] - a[1], b[2] - a[2]);
    length[i] = dp + radius * quat(a).angularDistance(quat(b));
    total += length[i];
  }
  auto distance = [&](const double pose[7]) {
    dp_contact contact;
    const dp_status s = dp_scene_distance(scene, pose, &contact);
    if (s != DP_OK) throw_status(s);
    require(contact.colliding || std::isfinite(contact.distance), DP_ERR_INVALID_STATE,
            "the scene has no obstacles: there is no clearance to plot");
    return contact.colliding ? 0.0 : contact.distance;
  };
  double s0 = 0;
  for (size_t i = 0; i + 1 < n; ++i) {
    const double *a = &poses[7 * i], *b = &poses[7 * i + 7];
    const size_t steps =
        total > 0 ? std::max<size_t>(
                        1, static_cast<size_t>(std::ceil(kClearanceSamples * length[i] / total)))
                  : 1;
    const Eigen::Quaterniond qa = quat(a), qb = quat(b);
    for (size_t k = 0; k < steps; ++k) {  // the segment's end is the next one's start
      const double u = static_cast<double>(k) / static_cast<double>(steps);
      const Eigen::Quaterniond q = qa.slerp(u, qb);
      const double pose[7] = {a[0] + u * (b[0] - a[0]),
                              a[1] + u * (b[1] - a[1]),
                              a[2] + u * (b[2] - a[2]),
                              q.w(),
                              q.x(),
                              q.y(),
                              q.z()};
      const double d = distance(pose);
      c.s.push_back(s0 + u * length[i]);
      c.clearance.push_back(d);
      if (k == 0) c.waypoint_s.push_back(c.s.back()), c.waypoint_clearance.push_back(d);
    }
    s0 += length[i];
  }
  const double d = distance(&poses[7 * (n - 1)]);
  c.s.push_back(total);
  c.clearance.push_back(d);
  c.waypoint_s.push_back(total);
  c.waypoint_clearance.push_back(d);
  return c;
}

svg::Figure clearance_figure(const ClearancePlot &c) {
  svg::Figure f;
  f.id = "clearance";
  f.title = "Clearance along the path: the part's distance to the nearest obstacle";
  f.width = 900;
  f.height = 340;
  svg::Panel p;
  p.title = "Clearance along the path (log scale; 0 = touching, drawn at the bottom)";
  p.width = f.width;
  p.height = f.height;
  p.x.label = "motion along the path (mm: translation + part radius \u00D7 rotation)";
  p.y.label = "clearance (mm)";
  p.y.log = true;
  auto mm = [](const std::vector<double> &v) {
    std::vector<double> out(v.size());
    for (size_t i = 0; i < v.size(); ++i) out[i] = v[i] * 1000;
    return out;
  };
  p.lines.push_back({"clearance (dp_scene_distance)", "#1f77b4", mm(c.s), mm(c.clearance), 1.8});
  if (std::isfinite(c.certified_min) && c.certified_min > 0)
    p.rules.push_back({c.certified_min * 1000,
                       "certificate: min " + svg::tick_label(c.certified_min * 1000, 0.001) + " mm",
                       "#2ca02c"});
  if (std::isfinite(c.margin) && c.margin > 0)
    p.rules.push_back(
        {c.margin * 1000,
         "margin kept by shortcuts " + svg::tick_label(c.margin * 1000, 0.001) + " mm", "#d62728"});
  for (size_t i = 0; i < c.waypoint_s.size(); ++i)
    p.marks.push_back({c.waypoint_s[i] * 1000, c.waypoint_clearance[i] * 1000, "", "#ff7f0e", 3.5});
  p.mark_legend = {{"path waypoints", "#ff7f0e"}};
  f.panels.push_back(std::move(p));
  return f;
}

}  // namespace dp::report
