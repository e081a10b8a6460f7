// Plot (c): the robot's joint positions and velocities over time against their limits.
#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "report/plots.hpp"

namespace dp::report {

JointsPlot joints_plot_data(const dp_robot *robot, const dp_trajectory *traj,
                            double velocity_scaling) {
  JointsPlot p;
  p.velocity_scaling = velocity_scaling;
  p.t = fetch<double>(
      [&](double *b, size_t c, size_t *n) { return dp_trajectory_times(traj, b, c, n); });
  const size_t dof = dp_trajectory_dof(traj);
  const auto q = fetch<double>(
      [&](double *b, size_t c, size_t *n) { return dp_trajectory_positions(traj, b, c, n); }, dof);
  const auto v = fetch<double>(
      [&](double *b, size_t c, size_t *n) { return dp_trajectory_velocities(traj, b, c, n); }, dof);
  std::vector<double> vmax(dp_robot_dof(robot));
  if (!vmax.empty() && dp_robot_chain_limits(robot, vmax.data(), nullptr, vmax.size()) != DP_OK)
    vmax.assign(vmax.size(), 0);
  dp_clear_error();
  for (size_t j = 0; j < dof; ++j) {
    JointsPlot::Joint joint;
    const char *name = dp_trajectory_joint_name(traj, j);
    joint.name = name ? name : "joint " + std::to_string(j);
    for (size_t i = 0; i < p.t.size(); ++i) {
      joint.q.push_back(q[i * dof + j]);
      joint.v.push_back(v[i * dof + j]);
    }
    // The limits of the chain variable of the same name.
    for (size_t k = 0; k < vmax.size(); ++k) {
      const int64_t model = dp_robot_chain_joint(robot, k);
      dp_joint_info info;
      if (model < 0 || dp_robot_joint_info(robot, static_cast<size_t>(model), &info) != DP_OK)
        continue;
      if (joint.name != info.name) continue;
      joint.prismatic = info.type == DP_JOINT_PRISMATIC;
      if (info.has_position_limits) joint.position_limits = std::make_pair(info.lower, info.upper);
      joint.max_velocity = vmax[k];
    }
    p.joints.push_back(std::move(joint));
  }
  return p;
}

svg::Figure joints_figure(const JointsPlot &p) {
  svg::Figure f;
  f.id = "joints";
  f.title = "Joint positions and velocities over time against their limits";
  const double row = 190;
  f.width = 900;
  f.height = row * static_cast<double>(std::max<size_t>(p.joints.size(), 1));
  const char *colors[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#9467bd",
                          "#8c564b", "#e377c2", "#17becf", "#bcbd22"};
  for (size_t j = 0; j < p.joints.size(); ++j) {
    const auto &joint = p.joints[j];
    const std::string unit = joint.prismatic ? "m" : "rad";
    const std::string color = colors[j % 8];
    svg::Panel pos;
    pos.top = row * static_cast<double>(j);
    pos.width = f.width / 2;
    pos.height = row;
    pos.title = joint.name + ": position";
    pos.x.label = "time (s)";
    pos.y.label = "position (" + unit + ")";
    pos.lines.push_back({"", color, p.t, joint.q, 1.8});
    if (joint.position_limits) {
      pos.rules.push_back({joint.position_limits->first, "lower limit", "#d62728"});
      pos.rules.push_back({joint.position_limits->second, "upper limit", "#d62728"});
    }
    svg::Panel vel = pos;
    vel.left = f.width / 2;
    vel.title = joint.name + ": velocity";
    vel.y.label = "velocity (" + unit + "/s)";
    vel.lines = {{"", color, p.t, joint.v, 1.8}};
    vel.rules.clear();
    if (joint.max_velocity > 0) {
      vel.rules.push_back({joint.max_velocity, "limit", "#d62728"});
      vel.rules.push_back({-joint.max_velocity, "-limit", "#d62728"});
      if (p.velocity_scaling > 0 && p.velocity_scaling < 1) {
        const double s = joint.max_velocity * p.velocity_scaling;
        const std::string label =
            "scaled limit (x" + svg::tick_label(p.velocity_scaling, 0.01) + ")";
        vel.rules.push_back({s, label, "#ff9896"});
        vel.rules.push_back({-s, "", "#ff9896"});
      }
    }
    f.panels.push_back(std::move(pos));
    f.panels.push_back(std::move(vel));
  }
  return f;
}

}  // namespace dp::report
