// `demoplan run TASK.json --out DIR [--seed N] [--time-limit S] [--json]`: one whole job
// of a task file (dp_task_run: scene, robot, capture or demonstration, ranking, plan,
// trajectory), writing into DIR whatever the stages made -- demonstration.csv,
// ranking.json, path.json, trajectory.json -- and always report.json (the stage report)
// and report.html (the stage report and the plots, dp_task_result_write_report).
// Exit code 0 when every stage is done, 3 when planning found no solution within the
// limits (timeout, cancelled, infeasible, no IK), 1 for bad input or a failed stage
// (after writing what was made and the report).
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "cli_util.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct RunOptions {
  std::string task, out;
  uint64_t seed = 0;
  bool seed_given = false;
  double time_limit = DP_NO_TIME_LIMIT;
  bool json = false;
};

struct Handles {
  dp_task *task = nullptr;
  dp_task_result *result = nullptr;
  ~Handles() {
    dp_task_result_destroy(result);
    dp_task_destroy(task);
  }
};

// Stage starts as progress lines; capture frames every 10, planning attempts every 50.
void show_progress(const char *stage, int64_t done, int64_t total, double elapsed_s, void *) {
  char line[160];
  if (done == 0 && total == -1)
    std::snprintf(line, sizeof line, "%.1f s: %s", elapsed_s, stage);
  else if (std::string(stage) == "capture" && done % 10 == 0 && total != 1)
    std::snprintf(line, sizeof line, "%.1f s: capture: frame %lld of %lld", elapsed_s,
                  static_cast<long long>(done), static_cast<long long>(total));
  else if (std::string(stage) == "plan" && total == -1 && done % 50 == 0)
    std::snprintf(line, sizeof line, "%.1f s: plan: %lld attempts", elapsed_s,
                  static_cast<long long>(done));
  else
    return;
  cli::progress("run", line);
}

void write_text(const fs::path &file, const std::string &text) {
  std::ofstream f(file, std::ios::binary);
  f << text;
  if (!f) throw cli::CallError(DP_ERR_IO, "cannot write '" + file.string() + "'");
}

void write_demo(const dp_demo *demo, const fs::path &file) {
  size_t n = 0;
  cli::check(dp_demo_poses(demo, nullptr, 0, &n));
  std::vector<double> poses(7 * n), times(n);
  cli::check(dp_demo_poses(demo, poses.data(), n, &n));
  cli::check(dp_demo_times(demo, times.data(), n, &n));
  std::string text = "t,x,y,z,qw,qx,qy,qz\n";
  char cell[32];
  for (size_t i = 0; i < n; ++i) {
    std::snprintf(cell, sizeof cell, "%.17g", times[i]);
    text += cell;
    for (int k = 0; k < 7; ++k)
      std::snprintf(cell, sizeof cell, ",%.17g", poses[7 * i + k]), text += cell;
    text += '\n';
  }
  write_text(file, text);
}

// The key poses best first, as `demoplan rank --json` lists them, plus the fitted curve.
void write_ranking(const dp_ranking *r, const fs::path &file) {
  size_t n = 0;
  cli::check(dp_ranking_keyposes(r, nullptr, 0, &n));
  std::vector<dp_keypose> keys(n);
  cli::check(dp_ranking_keyposes(r, keys.data(), n, &n));
  json list = json::array();
  for (size_t i = 0; i < n; ++i)
    list.push_back({{"rank", i + 1},
                    {"index", keys[i].index},
                    {"t", keys[i].t},
                    {"value", keys[i].value},
                    {"fitted", keys[i].fitted},
                    {"derivative", keys[i].derivative},
                    {"pose", std::vector<double>(keys[i].pose, keys[i].pose + 7)}});
  const size_t samples = 200;
  std::vector<double> t(samples), v(samples), d(samples);
  cli::check(dp_ranking_curve(r, samples, t.data(), v.data(), d.data()));
  const json j = {{"coordinate", dp_coordinate_name(dp_ranking_coordinate(r))},
                  {"poses", n},
                  {"fit_rms", dp_ranking_fit_rms(r)},
                  {"keyposes", list},
                  {"curve", {{"t", t}, {"value", v}, {"derivative", d}}}};
  write_text(file, j.dump(2) + "\n");
}

// Everything the run made, and the report; returns the files written.
json write_outputs(const dp_task_result *r, const fs::path &dir) {
  json files = json::object();
  if (const dp_demo *d = dp_task_result_demo(r))
    write_demo(d, dir / "demonstration.csv"),
        files["demonstration"] = (dir / "demonstration.csv").string();
  if (const dp_ranking *k = dp_task_result_ranking(r))
    write_ranking(k, dir / "ranking.json"), files["ranking"] = (dir / "ranking.json").string();
  if (const dp_path *p = dp_task_result_path(r)) {
    cli::check(dp_path_write_json(p, (dir / "path.json").c_str()));
    files["path"] = (dir / "path.json").string();
  }
  const dp_trajectory *t = dp_task_result_trajectory(r);
  if (t && dp_trajectory_count(t) > 0) {  // an unsolved trajectory has no points to write
    cli::check(dp_trajectory_write_json(t, (dir / "trajectory.json").c_str()));
    files["trajectory"] = (dir / "trajectory.json").string();
  }
  write_text(dir / "report.json", dp_task_result_report_json(r));
  files["report"] = (dir / "report.json").string();
  cli::check(dp_task_result_write_report(r, (dir / "report.html").c_str()));
  files["report_html"] = (dir / "report.html").string();
  return files;
}

void print_stages(const dp_task_result *r) {
  for (size_t i = 0; i < dp_task_result_stage_count(r); ++i) {
    dp_task_stage s;
    cli::check(dp_task_result_stage(r, i, &s));
    std::printf("%-14s %-10s %7.2f s  %s\n", s.name, s.outcome, s.seconds, s.message);
    for (size_t k = 0; k < s.warning_count; ++k)
      std::printf("%-14s warning: %s\n", "", dp_task_result_stage_warning(r, i, k));
  }
}

bool within_limits(dp_status s) {
  return s == DP_ERR_TIMEOUT || s == DP_ERR_CANCELLED || s == DP_ERR_NO_SOLUTION;
}

void run(const RunOptions &o) {
  Handles h;
  cli::check(dp_task_load_json(o.task.c_str(), &h.task));
  std::error_code ec;
  fs::create_directories(o.out, ec);
  if (!fs::is_directory(o.out, ec))
    throw cli::CallError(DP_ERR_IO, "--out '" + o.out + "': cannot create the folder");
  dp_task_run_def def;
  dp_task_run_def_init(&def);
  def.time_limit_s = o.time_limit;
  def.override_seed = o.seed_given ? 1 : 0;
  def.seed = o.seed;
  if (cli::progress_enabled()) def.progress = show_progress;
  const dp_status status = dp_task_run(h.task, &def, &h.result);
  if (!h.result) cli::check(status);  // nothing ran: bad arguments
  const std::string message = dp_last_error();
  const json files = write_outputs(h.result, o.out);
  if (status != DP_OK && !within_limits(status)) throw cli::CallError(status, message);
  if (status != DP_OK) cli::exit_code() = cli::kNotReached;
  if (o.json) {
    json j = {{"ok", status == DP_OK},
              {"exit_code", cli::exit_code()},
              {"out", o.out},
              {"files", files},
              {"report", json::parse(dp_task_result_report_json(h.result))}};
    cli::print_json(j);
    return;
  }
  print_stages(h.result);
  if (status != DP_OK) std::printf("not solved: %s\n", message.c_str());
  if (files.contains("trajectory"))
    std::printf("trajectory: %s\n", files["trajectory"].get<std::string>().c_str());
  std::printf("report: %s\n", files["report"].get<std::string>().c_str());
  std::printf("plots: %s\n", files["report_html"].get<std::string>().c_str());
}

cli::Register reg([](CLI::App &app) {
  auto o = std::make_shared<RunOptions>();
  auto *cmd = app.add_subcommand(
      "run", "Run a task file: demonstration (recording or pose CSV) to path and trajectory");
  cmd->add_option("task", o->task, "Task JSON file (format demoplan.task, docs/file-formats.md)")
      ->required();
  cmd->add_option("--out", o->out,
                  "Output folder (created): demonstration.csv, ranking.json, path.json, "
                  "trajectory.json, report.json, report.html")
      ->required();
  auto *seed =
      cmd->add_option("--seed", o->seed,
                      "Seed of planning and of the robot's IK restarts (default: the task file's)");
  cmd->add_option("--time-limit", o->time_limit,
                  "Time limit of the whole run (s; default: none beyond the stages' own)")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--json", o->json, "Machine-readable output");
  static const cli::Renames flag_names = {{"def->time_limit_s", "--time-limit"}};
  cmd->callback([o, seed] {
    o->seed_given = seed->count() > 0;
    cli::user_terms(flag_names, [&] { run(*o); });
  });
});

}  // namespace
