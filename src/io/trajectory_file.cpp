#include "io/trajectory_file.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>

#include "core/error.hpp"

namespace dp {
namespace {

using json = nlohmann::ordered_json;

void require_points(const Trajectory &t, const std::vector<std::string> &names) {
  require(t.count() > 0, DP_ERR_INVALID_STATE,
          "the trajectory has no points (an unsolved dp_plan_robot result): nothing to write");
  require(names.size() == static_cast<size_t>(t.dof), DP_ERR_INTERNAL,
          "trajectory with " + std::to_string(t.dof) + " joints but " +
              std::to_string(names.size()) + " names");
}

json row(const std::vector<double> &v, size_t k, size_t dof) {
  return json(std::vector<double>(v.begin() + static_cast<std::ptrdiff_t>(k * dof),
                                  v.begin() + static_cast<std::ptrdiff_t>((k + 1) * dof)));
}

// builtin_interfaces/Duration: whole seconds and nanoseconds in [0, 1e9).
json duration(double seconds) {
  const long long ns = std::llround(seconds * 1e9);
  return {{"sec", ns / 1000000000LL}, {"nanosec", ns % 1000000000LL}};
}

json pose(const std::array<double, 7> &p) { return json(std::vector<double>(p.begin(), p.end())); }

void write_file(const std::string &text, const std::string &file) {
  errno = 0;
  std::ofstream f(file, std::ios::binary | std::ios::trunc);
  require(static_cast<bool>(f), DP_ERR_IO,
          "cannot open '" + file + "' for writing" +
              (errno ? std::string(": ") + std::strerror(errno) : ""));
  f << text;
  f.close();
  require(static_cast<bool>(f), DP_ERR_IO, "cannot write '" + file + "'");
}

}  // namespace

json trajectory_to_json(const Trajectory &t, const std::vector<std::string> &names,
                        const TrajectoryInfo &info) {
  const size_t dof = names.size();
  json j;
  j["format"] = "demoplan.trajectory";
  j["version"] = 2;
  j["units"] =
      "rad, rad/s, rad/s^2 (m, m/s, m/s^2 for prismatic joints); poses in m, x y z qw qx qy qz";
  j["robot"] = info.robot;
  j["chain"] = {{"base_link", info.base_link},
                {"tip_link", info.tip_link},
                {"tip_T_tool", pose(info.tip_T_tool)}};
  j["world_T_base"] = info.placed ? pose(info.world_T_base) : json(nullptr);
  j["grasp"] = info.placed ? json{{"object_T_tool", pose(info.object_T_tool)}} : json(nullptr);
  j["scaling"] = {{"velocity", info.velocity_scaling}, {"acceleration", info.acceleration_scaling}};
  json limits = json::array();
  for (size_t i = 0; i < dof; ++i) {
    json l;
    l["joint"] = names[i];
    l["max_velocity"] = i < info.max_velocity.size() ? json(info.max_velocity[i]) : json(nullptr);
    l["max_acceleration"] =
        i < info.max_acceleration.size() ? json(info.max_acceleration[i]) : json(nullptr);
    l["velocity_from"] =
        i < info.velocity_from.size() ? json(info.velocity_from[i]) : json(nullptr);
    l["acceleration_from"] =
        i < info.acceleration_from.size() ? json(info.acceleration_from[i]) : json(nullptr);
    limits.push_back(l);
  }
  j["limits"] = limits;
  j["rate_hz"] = info.rate_hz;
  j["duration"] = t.duration;
  j["time_scaling"] = t.time_scaling;
  j["header"] = {{"stamp", {{"sec", 0}, {"nanosec", 0}}}, {"frame_id", info.base_link}};
  j["joint_names"] = names;
  json points = json::array();
  for (size_t k = 0; k < t.count(); ++k) {
    json p;
    p["positions"] = row(t.positions, k, dof);
    p["velocities"] = row(t.velocities, k, dof);
    p["accelerations"] = row(t.accelerations, k, dof);
    p["effort"] = json::array();
    p["time_from_start"] = duration(t.times[k]);
    p["seconds"] = t.times[k];
    points.push_back(std::move(p));
  }
  j["points"] = std::move(points);
  return j;
}

void write_trajectory_json(const Trajectory &t, const std::vector<std::string> &names,
                           const TrajectoryInfo &info, const std::string &file) {
  require_points(t, names);
  write_file(trajectory_to_json(t, names, info).dump(1) + "\n", file);
}

void write_trajectory_csv(const Trajectory &t, const std::vector<std::string> &names,
                          const std::string &file) {
  require_points(t, names);
  const size_t dof = names.size();
  std::string text = "time_from_start";
  for (const char *group : {"position", "velocity", "acceleration"})
    for (const std::string &n : names) text += "," + std::string(group) + "." + n;
  text += "\n";
  char buf[32];
  const auto put = [&](double x) {
    std::snprintf(buf, sizeof buf, "%.17g", x);
    text += buf;
  };
  for (size_t k = 0; k < t.count(); ++k) {
    put(t.times[k]);
    for (const std::vector<double> *v : {&t.positions, &t.velocities, &t.accelerations})
      for (size_t i = 0; i < dof; ++i) {
        text += ",";
        put((*v)[k * dof + i]);
      }
    text += "\n";
  }
  write_file(text, file);
}

}  // namespace dp
