// report.html: the stage report and the plots on one page. Inline CSS and SVG only, so
// the page opens anywhere (a browser without network, a mail attachment, a CI artefact).
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <functional>
#include <sstream>

#include "core/error.hpp"
#include "io/svg_text.hpp"
#include "report/plots.hpp"
#include "report/report.hpp"

namespace dp::report {

namespace {

using svg::escape;

const char *kStyle =
    R"(body{font-family:"DejaVu Sans","Liberation Sans",Arial,sans-serif;margin:24px;color:#222;max-width:1120px}
h1{font-size:22px;margin:0 0 8px}h2{font-size:18px;margin:28px 0 6px;border-bottom:1px solid #ccc}
table{border-collapse:collapse;font-size:13px}td,th{border:1px solid #ccc;padding:3px 8px;text-align:left;vertical-align:top}
th{background:#f2f2f2}.ok{color:#1a7f37;font-weight:bold}.failed{color:#b42318;font-weight:bold}
.missing{color:#8a5a00;background:#fff8e6;padding:8px;border:1px solid #f0d58c}
.warn{color:#8a5a00}svg{max-width:100%;height:auto;display:block;margin:6px 0}p.note{font-size:13px;color:#444;margin:4px 0}
)";

const task::StageReport *find_stage(const task::TaskResult &r, const std::string &name) {
  for (const auto &s : r.stages)
    if (s.name == name) return &s;
  return nullptr;
}

// Why a stage's object is missing, in a sentence.
std::string why_missing(const task::TaskResult &r, const std::string &stage,
                        const std::string &what) {
  const auto *s = find_stage(r, stage);
  if (!s) return "No " + what + ": the task has no " + stage + " stage.";
  if (s->state == DP_STAGE_NOT_RUN)
    return "No " + what + ": the " + stage + " stage did not run (the " + r.failed_stage +
           " stage failed).";
  if (s->state == DP_STAGE_FAILED)
    return "No " + what + ": the " + stage + " stage failed: " + s->message;
  return "No " + what + ".";
}

std::string number(double v) {
  if (!std::isfinite(v)) return std::isnan(v) ? "NaN" : v > 0 ? "inf" : "-inf";
  if (v == std::floor(v) && std::fabs(v) < 1e15) return svg::num(v, 0);
  std::ostringstream o;
  o.imbue(std::locale::classic());
  o.precision(6);
  o << v;
  return o.str();
}

void stage_table(std::ostringstream &o, const task::TaskResult &r) {
  o << "<h2>Stages</h2>\n<table>\n<tr><th>stage</th><th>outcome</th><th>status</th><th>seconds</th>"
       "<th>message</th><th>counters</th><th>warnings</th></tr>\n";
  for (const auto &s : r.stages) {
    const char *cls = s.state == DP_STAGE_DONE ? "ok" : s.state == DP_STAGE_FAILED ? "failed" : "";
    o << "<tr><td>" << escape(s.name) << "</td><td class=\"" << cls << "\">" << escape(s.outcome)
      << "</td><td>" << escape(dp_status_string(s.status)) << "</td><td>" << svg::num(s.seconds, 3)
      << "</td><td>" << escape(s.message) << "</td><td>";
    for (const auto &[k, v] : s.counters) o << escape(k) << " = " << escape(number(v)) << "<br>";
    o << "</td><td class=\"warn\">";
    // A long list (a key pose moved for every tracker pose in contact) folds after three.
    constexpr size_t shown = 3;
    for (size_t i = 0; i < s.warnings.size() && i < shown; ++i)
      o << escape(s.warnings[i]) << "<br>";
    if (s.warnings.size() > shown) {
      o << "<details><summary>" << s.warnings.size() - shown << " more</summary>";
      for (size_t i = shown; i < s.warnings.size(); ++i) o << escape(s.warnings[i]) << "<br>";
      o << "</details>";
    }
    o << "</td></tr>\n";
  }
  o << "</table>\n";
}

// One plot's section: the SVG, or a sentence saying why it is not there.
void section(std::ostringstream &o, const std::string &title, const std::string &note,
             const std::string &missing, const std::function<svg::Figure()> &make) {
  o << "<h2>" << escape(title) << "</h2>\n<p class=\"note\">" << escape(note) << "</p>\n";
  if (!missing.empty()) {
    o << "<p class=\"missing\">" << escape(missing) << "</p>\n";
    return;
  }
  try {
    o << svg::render(make());
  } catch (const Error &e) {
    o << "<p class=\"missing\">Not drawn: " << escape(dp_status_string(e.status())) << ": "
      << escape(e.what()) << "</p>\n";
  }
}

double counter(const task::TaskResult &r, const std::string &stage, const std::string &name,
               double fallback) {
  if (const auto *s = find_stage(r, stage))
    for (const auto &[k, v] : s->counters)
      if (k == name) return v;
  return fallback;
}

}  // namespace

std::string report_html(const task::TaskResult &r) {
  std::ostringstream o;
  o << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>demoplan "
       "report: "
    << escape(r.task_file) << "</title>\n<style>\n"
    << kStyle << "</style>\n</head>\n<body>\n";
  o << "<h1>demoplan run report</h1>\n<table>\n<tr><th>task file</th><td>" << escape(r.task_file)
    << "</td></tr>\n<tr><th>demoplan</th><td>" << escape(dp_version_string())
    << "</td></tr>\n<tr><th>result</th><td>";
  if (r.status == DP_OK)
    o << "<span class=\"ok\">solved</span>: every stage done";
  else
    o << "<span class=\"failed\">" << escape(dp_status_string(r.status)) << "</span> in stage "
      << escape(r.failed_stage) << ": " << escape(r.message);
  o << "</td></tr>\n<tr><th>total time</th><td>" << svg::num(r.seconds, 3)
    << " s</td></tr>\n</table>\n";
  stage_table(o, r);

  const dp_scene *scene = r.scene.get();
  const dp_path *path = r.path.get();
  const bool solved = path && dp_path_status(path) == DP_PLAN_SOLVED;
  std::string no_path = why_missing(r, "plan", "path");
  if (path && !solved) {
    const char *status = dp_plan_status_name(dp_path_status(path));
    no_path = std::string("No path: planning ended ") + (status ? status : "unsolved") + ": " +
              dp_path_message(path);
  }

  section(o, "Key-pose ranking",
          "The demonstration's ranked coordinate (dots) against time, the fitted curve, and its "
          "derivative D; poses "
          "are ranked by |D| (where the motion changes most sharply). Marked: the best ranked "
          "poses (#rank) and, in "
          "red, the key poses the planner used.",
          r.ranking ? "" : why_missing(r, "ranking", "ranking"), [&] {
            return ranking_figure(ranking_plot_data(r.ranking.get(), solved ? path : nullptr));
          });
  section(
      o, "The part's path",
      "The part's origin in the scene frame, seen along z, y and x (same scale on both axes): the "
      "obstacles "
      "(grey, their projected faces and outlines), the demonstration (blue), the planned path "
      "(orange), the "
      "path as planned before shortcuts (dashed) and the key poses the planner went through (red, "
      "#demonstration index).",
      scene ? "" : why_missing(r, "scene", "scene"),
      [&] { return path_figure(path_plot_data(scene, r.demo.get(), solved ? path : nullptr)); });
  section(
      o, "Clearance along the path",
      "The part's smallest distance to any obstacle along the path (dp_scene_distance at up to " +
          std::to_string(kClearanceSamples) +
          " poses evenly spaced in motion; orange dots at the path's waypoints), with the path "
          "certificate's "
          "smallest clearance and the margin that shortcuts keep.",
      solved && scene ? "" : no_path,
      [&] { return clearance_figure(clearance_plot_data(scene, path)); });
  const dp_trajectory *traj = r.trajectory.get();
  std::string no_traj;
  if (!r.robot && !find_stage(r, "robot"))
    no_traj = "No trajectory: the task names no robot.";
  else if (!traj)
    no_traj = why_missing(r, "trajectory", "trajectory");
  else if (dp_trajectory_count(traj) == 0)
    no_traj = std::string("No trajectory: ") + dp_trajectory_message(traj);
  section(o, "Robot joints",
          "Each joint of the chain over the trajectory's time: position against its lower and "
          "upper limit, velocity "
          "against the robot's limit (URDF or joint_limits.yaml) and, when the task scales "
          "velocities, the scaled "
          "limit the timing kept.",
          no_traj, [&] {
            return joints_figure(joints_plot_data(
                r.robot.get(), traj, counter(r, "trajectory", "velocity_scaling", 1.0)));
          });
  o << "</body>\n</html>\n";
  return o.str();
}

void write_report(const task::TaskResult &result, const std::string &file) {
  const std::string page = report_html(result);
  std::ofstream f(file, std::ios::binary | std::ios::trunc);
  require(static_cast<bool>(f), DP_ERR_IO,
          "cannot create the report '" + excerpt(file, 200) + "': " + std::strerror(errno));
  f << page;
  f.close();
  require(!f.fail(), DP_ERR_IO,
          "cannot write the report '" + excerpt(file, 200) + "': " + std::strerror(errno));
}

}  // namespace dp::report
