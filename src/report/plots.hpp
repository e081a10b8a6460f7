// The report's four plots. Each has a data struct in display-free units (metres,
// radians, seconds), a function that reads it from the run's C handles, and one that
// turns it into an svg::Figure. The readers throw dp::Error (a C call's status); the
// figure makers throw what svg::render would (NOT_FINITE, TOO_FEW_POSES, ...).
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "demoplan.h"
#include "io/svg_chart.hpp"

namespace dp::report {

using Point3 = std::array<double, 3>;

// (a) The ranked coordinate against time: the demonstration's values, the fitted curve,
// its derivative D_n, the best-ranked poses and the key poses the path used.
struct RankingPlot {
  std::string coordinate;        // "x" .. "yaw", "angle"
  bool angular = false;          // rad (shown in degrees) rather than m (shown in mm)
  int order = 1;                 // derivative order
  std::vector<double> t, value;  // every pose, index order
  std::vector<double> curve_t, curve_value, curve_derivative;  // the fit, sampled
  struct Key {
    size_t rank;  // 1 = best
    uint64_t index;
    double t, value, derivative;
    bool used;  // visited by the path
  };
  std::vector<Key> keys;  // the best `kTopKeys` and every used one
};
constexpr size_t kTopKeys = 10;
RankingPlot ranking_plot_data(const dp_ranking *ranking, const dp_path *path_or_null);
svg::Figure ranking_figure(const RankingPlot &plot);

// (b) The part's path in the xy, xz and yz planes with the obstacles' outlines.
struct PathPlot {
  struct Obstacle {
    std::string name;
    std::vector<std::array<Point3, 3>> triangles;  // scene frame
  };
  std::vector<Obstacle> obstacles;
  std::vector<Point3> demo, path, raw_path;  // raw: as planned, through the key poses
  struct Key {
    uint64_t index;
    Point3 p;
  };
  std::vector<Key> used;
  std::optional<Point3> start, goal;
};
PathPlot path_plot_data(const dp_scene *scene, const dp_demo *demo_or_null,
                        const dp_path *path_or_null);
svg::Figure path_figure(const PathPlot &plot);

// (c) Joint positions and velocities against their limits.
struct JointsPlot {
  struct Joint {
    std::string name;
    bool prismatic = false;
    std::vector<double> q, v;
    std::optional<std::pair<double, double>> position_limits;
    double max_velocity = 0;  // 0: none known
  };
  std::vector<double> t;
  std::vector<Joint> joints;
  double velocity_scaling = 1;  // what the timing applied to max_velocity
};
JointsPlot joints_plot_data(const dp_robot *robot, const dp_trajectory *trajectory,
                            double velocity_scaling);
svg::Figure joints_figure(const JointsPlot &plot);

// (d) Clearance (distance to the nearest obstacle) along the path.
struct ClearancePlot {
  std::vector<double> s, clearance;  // motion along the path (m), distance (m)
  std::vector<double> waypoint_s, waypoint_clearance;
  double certified_min = NAN;  // the path certificate's min_clearance (m)
  double margin = NAN;         // the certificate's clearance_margin (m)
};
constexpr size_t kClearanceSamples = 400;
ClearancePlot clearance_plot_data(const dp_scene *scene, const dp_path *path);
svg::Figure clearance_figure(const ClearancePlot &plot);

// Throws dp::Error(s, dp_last_error()).
[[noreturn]] void throw_status(dp_status s);

// The C buffer rule in one place: asks for the size, then copies.
template <class T, class F>
std::vector<T> fetch(F &&call, size_t stride = 1) {
  size_t n = 0;
  dp_status s = call(static_cast<T *>(nullptr), 0, &n);
  if (s != DP_OK && s != DP_ERR_BUFFER_TOO_SMALL) throw_status(s);
  std::vector<T> out(n * stride);
  if (n > 0) {
    s = call(out.data(), n, &n);
    if (s != DP_OK) throw_status(s);
  }
  return out;
}

}  // namespace dp::report
