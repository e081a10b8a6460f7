// `demoplan bench plan --scene SCENE.json --demo DEMO.csv --runs N [--methods LIST]
//  [--time-limit SECONDS] [--te SECONDS] [--seed0 N] [--recheck-resolution METRES]
//  [--fail-on-collision] [--json]`
// Object planning benchmark in one process, on the same seeds for every method: by
// default guided DD-RRT-Connect, guided RRTConnect, unguided DD-RRT-Connect, and
// unguided RRTConnect, BiTRRT and KPIECE1. guided:NAME is demoplan's default;
// unguided:NAME the planner alone, as plain OMPL (no demonstration, no local moves);
// nodemo:NAME demoplan without a demonstration (its local moves on). Per method: success rate,
// median and 90th percentile of the time (failures counted at the time limit), used key poses,
// collision checks; and the ratio of medians unguided RRTConnect / guided DDRRTConnect.
// Every solved path is re-checked independently (tools/path_recheck.hpp: plain FCL, every
// edge at poses no part point moves more than the recheck resolution between); per method
// the paths that fail it are counted, and the re-check's time is reported apart from the
// planning times. Progress goes to stderr (a terminal, or with --progress).
//
// `demoplan bench recheck --scene SCENE.json --path PATH.json [--recheck-resolution M]
//  [--json]` re-checks one path file (`demoplan plan --out`); exit code 3 if it collides.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "cli_util.hpp"
#include "path_recheck.hpp"

namespace {

using nlohmann::json;

struct BenchOptions {
  std::string scene, demo;
  std::string methods =
      "guided:DDRRTConnect,guided:RRTConnect,unguided:DDRRTConnect,unguided:RRTConnect,"
      "unguided:BiTRRT,unguided:KPIECE1";
  int runs = 100;
  uint64_t seed0 = 1;
  // The library's defaults (dp_plan_def_init), but for the time limit: a benchmark of
  // 100 runs per method counts a failure at 5 s, not at the library's 30.
  dp_plan_def d = cli::default_plan_def();
  double time_limit = 5.0, te = d.segment_time, first_try = d.first_try_time,
         growth = d.budget_growth;
  double split_try = d.split_try_time;
  double recheck_resolution = 1e-5;
  double repair_radius = d.free_pose_radius;
  bool json = false, no_postprocess = false, fail_on_collision = false;
};

struct RecheckOptions {
  std::string scene, path;
  double resolution = 1e-5;
  bool json = false;
};

void check_resolution(double r) {
  if (!(r > 0) || !std::isfinite(r))
    throw CLI::ValidationError("--recheck-resolution", "must be a positive number of metres");
}

struct Method {
  std::string label, planner;
  bool guided;
  bool local_moves;  // demoplan's compliant slide, bridge and approach slide
};

struct Run {
  uint64_t seed;
  bool solved;
  std::string status;
  double time_s, counted_s;  // counted: the time limit for a failure
  size_t used, candidates, poses;
  uint64_t checks;
  bool rechecked = false;  // solved paths only
  recheck::Result recheck;
};

std::vector<Method> parse_methods(const std::string &text) {
  std::vector<Method> m;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    const size_t colon = item.find(':');
    const std::string kind = item.substr(0, colon);
    if (colon == std::string::npos || (kind != "guided" && kind != "unguided" && kind != "nodemo"))
      throw CLI::ValidationError(
          "--methods", "'" + item + "': expected guided:NAME, unguided:NAME or nodemo:NAME");
    m.push_back({item, item.substr(colon + 1), kind == "guided", kind != "unguided"});
  }
  if (m.empty()) throw CLI::ValidationError("--methods", "no method given");
  return m;
}

double quantile(std::vector<double> v, double q) {  // linear interpolation between ranks
  std::sort(v.begin(), v.end());
  if (v.empty()) return NAN;
  const double x = q * static_cast<double>(v.size() - 1);
  const size_t i = static_cast<size_t>(std::floor(x));
  const double f = x - static_cast<double>(i);
  return i + 1 < v.size() ? v[i] * (1 - f) + v[i + 1] * f : v[i];
}

struct Summary {
  int solved = 0;
  double median = 0, p90 = 0, mean_used = 0, median_checks = 0;
  int recheck_failures = 0;  // solved paths that collide in the independent re-check
  double recheck_time_s = 0;
};

Summary summarize(const std::vector<Run> &runs) {
  Summary s;
  std::vector<double> t, checks;
  double used = 0;
  for (const Run &r : runs) {
    t.push_back(r.counted_s);
    checks.push_back(static_cast<double>(r.checks));
    if (r.solved) {
      s.solved++;
      used += static_cast<double>(r.used);
    }
    if (r.rechecked) {
      s.recheck_failures += r.recheck.colliding ? 1 : 0;
      s.recheck_time_s += r.recheck.seconds;
    }
  }
  s.median = quantile(t, 0.5);
  s.p90 = quantile(t, 0.9);
  s.mean_used = s.solved ? used / s.solved : 0;
  s.median_checks = quantile(checks, 0.5);
  return s;
}

void run(const BenchOptions &o) {
  const std::vector<Method> methods = parse_methods(o.methods);
  if (o.runs < 1) throw CLI::ValidationError("--runs", "must be >= 1");
  dp_scene *scene = nullptr;
  dp_demo *demo = nullptr;
  cli::check(dp_scene_load(o.scene.c_str(), &scene));
  std::unique_ptr<dp_scene, void (*)(dp_scene *)> scene_owner(scene, dp_scene_destroy);
  cli::check(dp_demo_load_csv(o.demo.c_str(), &demo));
  std::unique_ptr<dp_demo, void (*)(dp_demo *)> demo_owner(demo, dp_demo_destroy);
  check_resolution(o.recheck_resolution);
  const recheck::PathChecker checker(o.scene, scene);

  json out = {{"scene", o.scene},
              {"demo", o.demo},
              {"runs", o.runs},
              {"time_limit_s", o.time_limit},
              {"te_s", o.te},
              {"seed0", o.seed0},
              {"first_try_s", o.first_try},
              {"budget_growth", o.growth},
              {"split_try_s", o.split_try},
              {"postprocess", !o.no_postprocess},
              {"repair_radius_m", o.repair_radius},
              {"recheck_resolution_m", o.recheck_resolution}};
  json jm = json::array();
  std::vector<std::pair<Method, Summary>> table;
  for (const Method &m : methods) {
    std::vector<Run> runs;
    for (int i = 0; i < o.runs; ++i) {
      dp_plan_def def;
      dp_plan_def_init(&def);
      def.planner = m.planner.c_str();
      def.seed = o.seed0 + static_cast<uint64_t>(i);
      def.time_limit = o.time_limit;
      def.segment_time = o.te;
      def.first_try_time = o.first_try;
      def.budget_growth = o.growth;
      def.split_try_time = o.split_try;
      def.postprocess = o.no_postprocess ? 0 : 1;
      def.local_moves = m.local_moves ? 1 : 0;
      def.free_pose_radius = o.repair_radius;
      dp_path *p = nullptr;
      cli::check(dp_plan_object(scene, m.guided ? demo : nullptr, &def, &p));
      std::unique_ptr<dp_path, void (*)(dp_path *)> owner(p, dp_path_destroy);
      Run r;
      r.seed = def.seed;
      r.solved = dp_path_status(p) == DP_PLAN_SOLVED;
      r.status = dp_plan_status_name(dp_path_status(p));
      r.time_s = dp_path_total_time(p);
      r.counted_s = r.solved ? r.time_s : std::max(r.time_s, o.time_limit);
      cli::check(dp_path_used_keyposes(p, nullptr, 0, &r.used));
      cli::check(dp_path_candidates(p, nullptr, 0, &r.candidates));
      cli::check(dp_path_poses(p, nullptr, 0, &r.poses));
      r.checks = dp_path_validity_checks(p);
      if (r.solved) {
        std::vector<double> poses(7 * r.poses);
        cli::check(dp_path_poses(p, poses.data(), r.poses, &r.poses));
        r.recheck = checker.check(poses.data(), r.poses, o.recheck_resolution);
        r.rechecked = true;
      }
      runs.push_back(r);
      if (cli::progress_enabled()) {
        std::fprintf(stderr, "\r%-24s run %d/%d: %-10s %8.1f ms  recheck %-8s", m.label.c_str(),
                     i + 1, o.runs, r.status.c_str(), 1e3 * r.time_s,
                     !r.rechecked          ? "-"
                     : r.recheck.colliding ? "COLLIDES"
                                           : "clean");
        std::fflush(stderr);
      }
    }
    if (cli::progress_enabled()) std::fprintf(stderr, "\n");
    const Summary s = summarize(runs);
    table.push_back({m, s});
    json jr = json::array();
    for (const Run &r : runs)
      jr.push_back(
          {{"seed", r.seed},
           {"status", r.status},
           {"time_s", r.time_s},
           {"used_key_poses", r.used},
           {"candidates", r.candidates},
           {"poses", r.poses},
           {"validity_checks", r.checks},
           {"recheck", r.rechecked ? recheck::to_json(r.recheck, checker) : json(nullptr)}});
    jm.push_back({{"method", m.label},
                  {"planner", m.planner},
                  {"guided", m.guided},
                  {"local_moves", m.local_moves},
                  {"solved", s.solved},
                  {"success_rate", static_cast<double>(s.solved) / o.runs},
                  {"median_time_s", s.median},
                  {"p90_time_s", s.p90},
                  {"mean_used_key_poses", s.mean_used},
                  {"median_validity_checks", s.median_checks},
                  {"recheck_failures", s.recheck_failures},
                  {"recheck_resolution_m", o.recheck_resolution},
                  {"recheck_time_s", s.recheck_time_s},
                  {"runs", jr}});
  }
  out["methods"] = jm;
  int solved = 0, failures = 0;
  double recheck_time = 0;
  for (const auto &[m, s] : table) {
    solved += s.solved;
    failures += s.recheck_failures;
    recheck_time += s.recheck_time_s;
  }
  // The verdict: any returned path that collides shows here, in both outputs.
  out["recheck"] = {
      {"checker", "plain FCL (tools/path_recheck.cpp): BVHModel<OBBRSSd> per mesh, fcl::collide"},
      {"resolution_m", o.recheck_resolution},
      {"part_radius_m", checker.radius()},
      {"paths_checked", solved},
      {"failures", failures},
      {"all_clean", failures == 0},
      {"time_s", recheck_time}};
  const Summary *guided_dd = nullptr, *unguided_rrtc = nullptr;
  for (const auto &[m, s] : table) {
    if (m.guided && m.planner == "DDRRTConnect") guided_dd = &s;
    if (!m.guided && m.planner == "RRTConnect") unguided_rrtc = &s;
  }
  if (guided_dd && unguided_rrtc && guided_dd->median > 0)
    out["ratio_median_unguided_rrtconnect_over_guided_ddrrtconnect"] =
        unguided_rrtc->median / guided_dd->median;
  const bool fail = o.fail_on_collision && failures > 0;
  if (o.json) {
    cli::print_json(out);
    if (fail) throw cli::ExitCode{3};
    return;
  }
  std::printf("%s, %d runs per method (seeds %llu..%llu), time limit %g s, t_e %g s\n",
              o.scene.c_str(), o.runs, static_cast<unsigned long long>(o.seed0),
              static_cast<unsigned long long>(o.seed0 + o.runs - 1), o.time_limit, o.te);
  std::printf("%-24s %8s %12s %12s %10s %14s %16s\n", "method", "success", "median [ms]",
              "p90 [ms]", "key poses", "median checks", "recheck failures");
  for (const auto &[m, s] : table)
    std::printf("%-24s %4d/%-3d %12.2f %12.2f %10.2f %14.0f %8d/%-7d\n", m.label.c_str(), s.solved,
                o.runs, 1e3 * s.median, 1e3 * s.p90, s.mean_used, s.median_checks,
                s.recheck_failures, s.solved);
  if (out.contains("ratio_median_unguided_rrtconnect_over_guided_ddrrtconnect"))
    std::printf("ratio of medians, unguided RRTConnect / guided DDRRTConnect: %.1f\n",
                out["ratio_median_unguided_rrtconnect_over_guided_ddrrtconnect"].get<double>());
  if (failures == 0)
    std::printf(
        "recheck: all %d solved paths clean (plain FCL, every edge at %g mm, part radius %.2f mm; "
        "%.2f s, "
        "not in the times above)\n",
        solved, 1e3 * o.recheck_resolution, 1e3 * checker.radius(), recheck_time);
  else
    std::printf(
        "RECHECK FAILED: %d of %d solved paths collide (plain FCL, every edge at %g mm, part "
        "radius "
        "%.2f mm; %.2f s, not in the times above)\n",
        failures, solved, 1e3 * o.recheck_resolution, 1e3 * checker.radius(), recheck_time);
  if (fail) throw cli::ExitCode{3};
}

// `demoplan bench recheck`: one path file.
void run_recheck(const RecheckOptions &o) {
  check_resolution(o.resolution);
  dp_scene *scene = nullptr;
  cli::check(dp_scene_load(o.scene.c_str(), &scene));
  std::unique_ptr<dp_scene, void (*)(dp_scene *)> scene_owner(scene, dp_scene_destroy);
  dp_path *p = nullptr;
  cli::check(dp_path_load_json(o.path.c_str(), &p));
  std::unique_ptr<dp_path, void (*)(dp_path *)> owner(p, dp_path_destroy);
  if (dp_path_status(p) != DP_PLAN_SOLVED)
    throw std::runtime_error(o.path + ": status \"" +
                             std::string(dp_plan_status_name(dp_path_status(p))) +
                             "\": no path to re-check");
  const std::vector<double> poses = cli::fetch<double>(
      [p](double *b, size_t c, size_t *count) { return dp_path_poses(p, b, c, count); }, 7);
  const size_t n = poses.size() / 7;
  const recheck::PathChecker checker(o.scene, scene);
  const recheck::Result r = checker.check(poses.data(), n, o.resolution);
  if (o.json) {
    json j = recheck::to_json(r, checker);
    j["scene"] = o.scene;
    j["path"] = o.path;
    j["poses"] = n;
    j["resolution_m"] = o.resolution;
    j["part_radius_m"] = checker.radius();
    cli::print_json(j);
  } else {
    std::printf("%s: %s\n", o.path.c_str(), recheck::describe(r, checker, o.resolution).c_str());
  }
  if (r.colliding) throw cli::ExitCode{3};
}

cli::Register reg([](CLI::App &app) {
  auto o = std::make_shared<BenchOptions>();
  auto *bench = app.add_subcommand("bench", "Benchmarks over the C API");
  bench->require_subcommand(1);
  auto *cmd = bench->add_subcommand(
      "plan", "Object planning: guided and unguided planners on the same seeds");
  cmd->add_option("--scene", o->scene, "Scene JSON file")->required();
  cmd->add_option("--demo", o->demo, "Demonstration pose CSV")->required();
  cmd->add_option("--runs", o->runs, "Runs (seeds) per method")->capture_default_str();
  cmd->add_option("--methods", o->methods,
                  "Comma-separated guided:NAME (demoplan), unguided:NAME (plain OMPL), nodemo:NAME "
                  "(demoplan, no demonstration)")
      ->capture_default_str();
  cmd->add_option("--time-limit", o->time_limit, "Time limit of every run (s)")
      ->capture_default_str();
  cmd->add_option("--te", o->te, "t_e (s)")->capture_default_str();
  cmd->add_option("--first-try", o->first_try, "Budget of the first, unguided try (s)")
      ->capture_default_str();
  cmd->add_option("--growth", o->growth,
                  "Attempt budget growth per failed attempt of a segment with nothing to insert")
      ->capture_default_str();
  cmd->add_option(
         "--split-try", o->split_try,
         "Attempt budget of a segment with an unused candidate inside (s; 0: split at once)")
      ->capture_default_str();
  cmd->add_flag("--no-postprocess", o->no_postprocess, "Skip shortcutting and smoothing");
  cmd->add_option("--repair-radius", o->repair_radius,
                  "Farthest a colliding key pose may be moved to a free pose (|dp| + L theta, m)")
      ->capture_default_str();
  cmd->add_option("--seed0", o->seed0, "First seed")->capture_default_str();
  cmd->add_option("--recheck-resolution", o->recheck_resolution,
                  "Independent re-check of every solved path: largest motion of any part point "
                  "between checked poses (m)")
      ->capture_default_str();
  cmd->add_flag("--fail-on-collision", o->fail_on_collision,
                "Exit with code 3 if any solved path fails the re-check");
  cmd->add_flag("--json", o->json, "Machine-readable output (every run)");
  cmd->callback([o] { run(*o); });

  auto r = std::make_shared<RecheckOptions>();
  auto *rc = bench->add_subcommand(
      "recheck", "Re-checks one path file with plain FCL (exit code 3 if it collides)");
  rc->add_option("--scene", r->scene, "Scene JSON file")->required();
  rc->add_option("--path", r->path, "Path JSON file (demoplan plan --out)")->required();
  rc->add_option("--recheck-resolution", r->resolution,
                 "Largest motion of any part point between checked poses (m)")
      ->capture_default_str();
  rc->add_flag("--json", r->json, "Machine-readable output");
  rc->callback([r] { run_recheck(*r); });
});

}  // namespace
