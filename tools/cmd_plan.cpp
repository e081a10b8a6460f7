// `demoplan plan --scene SCENE.json [--demo DEMO.csv] [--planner NAME] [--seed N]
//  [--te SECONDS] [--time-limit SECONDS] [--out PATH.json] [--json]` and
// `demoplan planners`: plan the scene's object from start to goal, guided by a
// demonstration when one is given. Exit code 0 when solved, 3 when planning ran but found
// no path (timeout, cancelled; the output and the path file say what was tried), 1 when
// a library call fails (bad input).
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "cli_util.hpp"

namespace {

using nlohmann::json;

// Every default is the library's (dp_plan_def_init, dp_rank_def_init: defined once in
// the core).
struct PlanOptions {
  dp_plan_def d = cli::default_plan_def();
  dp_rank_def r = default_rank_def();
  std::string scene, demo, planner = d.planner, out;
  uint64_t seed = d.seed;
  double te = d.segment_time, time_limit = d.time_limit, checks_per_second = d.checks_per_second;
  double min_separation = d.min_separation_s, first_try = d.first_try_time,
         growth = d.budget_growth;
  double split_try = d.split_try_time, resolution = d.resolution, margin = d.clearance_margin;
  double repair_radius = d.free_pose_radius;
  double min_confidence = r.min_confidence;
  bool unweighted = !r.weight_by_confidence;
  uint32_t candidates = d.max_candidates;
  uint64_t max_checks = d.max_checks;
  bool no_postprocess = !d.postprocess, no_local_moves = !d.local_moves, json = false;
  std::vector<std::string> params;  // NAME=VALUE, set by name after the flags

  static dp_rank_def default_rank_def() {
    dp_rank_def def;
    dp_rank_def_init(&def);
    return def;
  }
};

struct Handles {
  dp_scene *scene = nullptr;
  dp_demo *demo = nullptr;
  dp_path *path = nullptr;
  ~Handles() {
    dp_path_destroy(path);
    dp_demo_destroy(demo);
    dp_scene_destroy(scene);
  }
};

const char *waypoint(int64_t id, char *buf, size_t n) {
  if (id == DP_WAYPOINT_START) return "start";
  if (id == DP_WAYPOINT_GOAL) return "goal";
  if (id == DP_WAYPOINT_GOAL_APPROACH) return "approach";
  if (id == DP_WAYPOINT_START_DEPARTURE) return "departure";
  std::snprintf(buf, n, "key %lld", static_cast<long long>(id));
  return buf;
}

// Progress of the planning call on stderr, at most twice a second.
struct PlanProgress {
  double last_s = -1.0;
};

void plan_progress(uint32_t attempts, uint32_t inserted, double elapsed_s, void *user) {
  PlanProgress &p = *static_cast<PlanProgress *>(user);
  if (p.last_s >= 0 && elapsed_s - p.last_s < 0.5) return;
  p.last_s = elapsed_s;
  char line[128];
  std::snprintf(line, sizeof line, "%.1f s: %u planning attempts, %u key poses inserted", elapsed_s,
                attempts, inserted);
  cli::progress("plan", line);
}

// Library messages name dp_plan_def's fields; the user gave these flags.
const cli::Renames flag_names = {{"segment_time", "--te"},
                                 {"time_limit", "--time-limit"},
                                 {"first_try_time", "--first-try"},
                                 {"budget_growth", "--growth"},
                                 {"split_try_time", "--split-try"},
                                 {"checks_per_second", "--checks-per-second"},
                                 {"max_checks", "--max-checks"},
                                 {"min_separation_s", "--min-separation"},
                                 {"max_candidates", "--candidates"},
                                 {"clearance_margin", "--clearance-margin"},
                                 {"resolution", "--resolution"},
                                 {"def->planner", "--planner"},
                                 {"free_pose_radius", "--repair-radius"},
                                 {"def->min_confidence", "--min-confidence"}};

void run_checked(const PlanOptions &o);

// --param NAME=VALUE: a tuning parameter by name (demoplan plan-params lists them).
void set_param(dp_plan_def &def, const std::string &assignment) {
  const size_t eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw CLI::ValidationError(
        "--param",
        "'" + assignment + "' is not NAME=NUMBER (demoplan plan-params lists the names)");
  const double value = cli::parse_numbers(assignment.substr(eq + 1), 1, "--param")[0];
  cli::check(dp_plan_def_set_param(&def, assignment.substr(0, eq).c_str(), value));
}

void run(const PlanOptions &o) {
  cli::user_terms(flag_names, [&] { run_checked(o); });
}

void run_checked(const PlanOptions &o) {
  Handles h;
  cli::progress("plan", "reading the scene " + o.scene);
  cli::check(dp_scene_load(o.scene.c_str(), &h.scene));
  if (!o.demo.empty()) {
    cli::progress("plan", "reading the demonstration " + o.demo);
    cli::check(dp_demo_load_csv(o.demo.c_str(), &h.demo));
  }
  dp_plan_def def;
  dp_plan_def_init(&def);
  def.planner = o.planner.c_str();
  def.seed = o.seed;
  def.segment_time = o.te;
  def.time_limit = o.time_limit;
  def.checks_per_second = o.checks_per_second;
  def.max_checks = o.max_checks;
  def.first_try_time = o.first_try;
  def.budget_growth = o.growth;
  def.split_try_time = o.split_try;
  def.max_candidates = o.candidates;
  def.min_separation_s = o.min_separation;
  def.postprocess = o.no_postprocess ? 0 : 1;
  def.local_moves = o.no_local_moves ? 0 : 1;
  def.resolution = o.resolution;
  def.clearance_margin = o.margin;
  def.free_pose_radius = o.repair_radius;
  for (const std::string &p : o.params) set_param(def, p);
  // The ranking as dp_plan_object's default (a spline), with the confidence options.
  dp_rank_def rank;
  dp_rank_def_init(&rank);
  rank.fit = DP_FIT_SPLINE;
  rank.min_confidence = o.min_confidence;
  rank.weight_by_confidence = o.unweighted ? 0 : 1;
  def.rank = &rank;
  PlanProgress shown;
  if (cli::progress_enabled()) {
    def.progress = plan_progress;
    def.user = &shown;
  }
  cli::progress("plan", "planning (time limit " + std::to_string(o.time_limit) + " s)");
  cli::check(dp_plan_object(h.scene, h.demo, &def, &h.path));
  const dp_path *p = h.path;
  cli::progress("plan", std::string(dp_plan_status_name(dp_path_status(p))) + " after " +
                            std::to_string(dp_path_total_time(p)) + " s");
  if (dp_path_status(p) != DP_PLAN_SOLVED) cli::exit_code() = cli::kNotReached;
  dp_path_certificate cert{};
  cli::check(dp_path_get_certificate(p, &cert));
  if (!o.out.empty()) cli::check(dp_path_write_json(p, o.out.c_str()));

  const auto poses = cli::fetch<double>(
      [p](double *b, size_t c, size_t *n) { return dp_path_poses(p, b, c, n); }, 7);
  const auto raw = cli::fetch<double>(
      [p](double *b, size_t c, size_t *n) { return dp_path_raw_poses(p, b, c, n); }, 7);
  const auto used = cli::fetch<uint64_t>(
      [p](uint64_t *b, size_t c, size_t *n) { return dp_path_used_keyposes(p, b, c, n); });
  const auto cands = cli::fetch<uint64_t>(
      [p](uint64_t *b, size_t c, size_t *n) { return dp_path_candidates(p, b, c, n); });
  const auto segs = cli::fetch<dp_path_segment>(
      [p](dp_path_segment *b, size_t c, size_t *n) { return dp_path_segments(p, b, c, n); });
  const auto replaced = cli::fetch<dp_replaced_keypose>(
      [p](dp_replaced_keypose *b, size_t c, size_t *n) { return dp_path_replaced(p, b, c, n); });
  const char *status = dp_plan_status_name(dp_path_status(p));
  char a[32], b[32];

  if (o.json) {
    json j = {{"status", status},
              {"message", dp_path_message(p)},
              {"planner", dp_path_planner(p)},
              {"seed", dp_path_seed(p)},
              {"total_time_s", dp_path_total_time(p)},
              {"validity_checks", dp_path_validity_checks(p)},
              {"poses", poses.size() / 7},
              {"raw_poses", raw.size() / 7},
              {"candidates", cands},
              {"used_key_poses", used}};
    json s = json::array();
    for (const auto &g : segs)
      s.push_back({{"from", waypoint(g.from, a, sizeof a)},
                   {"to", waypoint(g.to, b, sizeof b)},
                   {"planner", g.planner},
                   {"time_s", g.time_s},
                   {"attempts", g.attempts},
                   {"solved", g.solved == 1}});
    j["segments"] = s;
    json r = json::array();
    for (const auto &k : replaced)
      r.push_back({{"index", k.index},
                   {"translation_m", k.translation_m},
                   {"rotation_rad", k.rotation_rad}});
    j["replaced"] = r;
    j["certification"] = {
        {"resolution_m", cert.resolution},
        {"part_radius_m", cert.part_radius},
        {"min_clearance_m",
         std::isfinite(cert.min_clearance) ? json(cert.min_clearance) : json(nullptr)},
        {"clearance_step_m", cert.clearance_step},
        {"clearance_margin_m", cert.clearance_margin}};
    if (!o.out.empty()) j["out"] = o.out;
    cli::print_json(j);
    return;
  }
  std::printf("%s: %s\n", status, dp_path_message(p));
  std::printf("planner %s, seed %llu, %.1f ms, %llu collision checks\n", dp_path_planner(p),
              static_cast<unsigned long long>(dp_path_seed(p)), 1e3 * dp_path_total_time(p),
              static_cast<unsigned long long>(dp_path_validity_checks(p)));
  if (h.demo) {
    std::printf("candidates (rank order):");
    for (uint64_t c : cands) std::printf(" %llu", static_cast<unsigned long long>(c));
    std::printf("\nused key poses (visiting order):");
    for (uint64_t u : used) std::printf(" %llu", static_cast<unsigned long long>(u));
    std::printf("\n");
  }
  for (const auto &k : replaced)
    std::printf("key %llu was not usable as recorded: moved %.2f mm and %.2f deg to a free pose\n",
                static_cast<unsigned long long>(k.index), k.translation_m * 1e3,
                k.rotation_rad * 180 / M_PI);
  std::printf("%-10s %-10s %-14s %9s %8s\n", "from", "to", "planner", "time [ms]", "attempts");
  for (const auto &g : segs)
    std::printf("%-10s %-10s %-14s %9.2f %8d%s\n", waypoint(g.from, a, sizeof a),
                waypoint(g.to, b, sizeof b), g.planner, 1e3 * g.time_s, g.attempts,
                g.solved ? "" : "  (unsolved)");
  std::printf("path: %zu poses (%zu as planned)%s\n", poses.size() / 7, raw.size() / 7,
              o.out.empty() ? "" : (", written to " + o.out).c_str());
  if (std::isfinite(cert.min_clearance))
    std::printf(
        "certified: no point of the part moves more than %.3f mm between checked poses; "
        "smallest clearance %.3f mm (sampled every %.2f mm of motion)\n",
        1e3 * cert.resolution, 1e3 * cert.min_clearance, 1e3 * cert.clearance_step);
}

cli::Register reg([](CLI::App &app) {
  auto o = std::make_shared<PlanOptions>();
  auto *cmd = app.add_subcommand(
      "plan", "Plan the scene's object from start to goal (guided by a demonstration)");
  cmd->add_option("--scene", o->scene, "Scene JSON file")->required();
  cmd->add_option("--demo", o->demo, "Demonstration pose CSV (scene frame); none: unguided");
  cmd->add_option("--planner", o->planner, "Planner name (demoplan planners lists them)")
      ->capture_default_str();
  cmd->add_option("--seed", o->seed, "Random seed")->capture_default_str();
  cmd->add_option("--te", o->te, "t_e: budget of one segment attempt (s)")->capture_default_str();
  cmd->add_option("--time-limit", o->time_limit, "Budget of the whole call (s)")
      ->capture_default_str();
  cmd->add_option("--candidates", o->candidates, "Candidate key poses from the ranking (0: all)")
      ->capture_default_str();
  cmd->add_option("--min-separation", o->min_separation,
                  "Minimum demonstration time between candidates (s)")
      ->capture_default_str();
  cmd->add_option("--first-try", o->first_try, "Budget of the first, unguided try (s)")
      ->capture_default_str();
  cmd->add_option("--growth", o->growth,
                  "Attempt budgets of a segment with nothing to insert grow by this factor per "
                  "failed attempt")
      ->capture_default_str();
  cmd->add_option(
         "--split-try", o->split_try,
         "Attempt budget of a segment with an unused candidate inside (s; 0: split at once)")
      ->capture_default_str();
  cmd->add_option("--checks-per-second", o->checks_per_second,
                  "> 0: budgets in collision checks (reproducible)");
  cmd->add_option("--max-checks", o->max_checks,
                  "> 0: end the call after this many collision checks (reproducible to its end)");
  cmd->add_option(
         "--resolution", o->resolution,
         "Certified edge checks: largest motion of any point of the part between checked poses (m)")
      ->capture_default_str();
  cmd->add_option("--clearance-margin", o->margin,
                  "Clearance kept by post-processing's new edges (m; 0: none)")
      ->capture_default_str();
  cmd->add_option("--repair-radius", o->repair_radius,
                  "Farthest a colliding key pose may be moved to a free pose (|dp| + L theta, m)")
      ->capture_default_str();
  cmd->add_option(
         "--min-confidence", o->min_confidence,
         "Never take a demonstration pose whose confidence column is below C (0..1) as a key pose")
      ->capture_default_str();
  cmd->add_flag("--unweighted", o->unweighted,
                "Do not weight the ranking's fit by the confidence column");
  cmd->add_flag("--no-postprocess", o->no_postprocess,
                "Return the path as planned (no shortcuts, no smoothing)");
  cmd->add_flag("--no-local-moves", o->no_local_moves,
                "No compliant slide, bisection bridge or approach slide: straight edges and the "
                "sampling planner only");
  cmd->add_option("--param", o->params,
                  "Tuning parameter NAME=VALUE, after the flags above (repeatable; demoplan "
                  "plan-params lists them)");
  cmd->add_option("--out", o->out, "Write the path file (JSON, format demoplan.path)");
  cmd->add_flag("--json", o->json, "Machine-readable output");
  cmd->callback([o] { run(*o); });

  auto params_json = std::make_shared<bool>(false);
  auto *params = app.add_subcommand(
      "plan-params", "List the tuning parameters of plan --param: range, default, meaning");
  params->add_flag("--json", *params_json, "Machine-readable output");
  params->callback([params_json] {
    json all = json::array();
    for (size_t i = 0; i < dp_plan_param_count(); ++i) {
      dp_param_info p;
      cli::check(dp_plan_param_info(i, &p));
      const bool unbounded = p.max_value == DBL_MAX;
      if (*params_json) {
        all.push_back({{"name", p.name},
                       {"description", p.description},
                       {"min", p.min_value},
                       {"max", unbounded ? json(nullptr) : json(p.max_value)},
                       {"min_exclusive", p.min_exclusive == 1},
                       {"integer", p.integer == 1},
                       {"default", p.default_value}});
        continue;
      }
      char range[96];
      if (unbounded)
        std::snprintf(range, sizeof range, "%s %g", p.min_exclusive ? ">" : ">=", p.min_value);
      else
        std::snprintf(range, sizeof range, "%c%g, %g]", p.min_exclusive ? '(' : '[', p.min_value,
                      p.max_value);
      std::printf("%-18s %-14s default %-8g %s\n", p.name, range, p.default_value, p.description);
    }
    if (*params_json) cli::print_json(all);
  });

  auto json_flag = std::make_shared<bool>(false);
  auto *list = app.add_subcommand("planners", "List the planners selectable by name");
  list->add_flag("--json", *json_flag, "Machine-readable output");
  list->callback([json_flag] {
    std::vector<std::string> names;
    for (size_t i = 0; i < dp_planner_count(); ++i) names.push_back(dp_planner_name(i));
    if (*json_flag) {
      cli::print_json(json(names));
      return;
    }
    for (const auto &n : names) std::printf("%s\n", n.c_str());
  });
});

}  // namespace
