// The ranking and object-planning stages.
#include <cmath>
#include <cstdio>

#include "core/error.hpp"
#include "task/task_run.hpp"

namespace dp::task {

namespace {

// dp_plan_def's progress: planning attempts so far.
void plan_progress(uint32_t attempts, uint32_t, double, void *user) {
  static_cast<const Run *>(user)->progress("plan", attempts, -1);
}

int stop_of(void *user) { return static_cast<const Run *>(user)->user_stop() ? 1 : 0; }

template <class T, class Get>
size_t count_of(Get get) {
  size_t n = 0;
  check(get(static_cast<T *>(nullptr), 0, &n));
  return n;
}

}  // namespace

void stage_ranking(Run &run, StageReport &report) {
  dp_rank_def def = run.task.rank;
  def.time_limit_s = run.stage_limit(DP_NO_TIME_LIMIT);
  def.should_stop = run.control.should_stop;
  def.user = run.control.user;
  dp_ranking *ranking = nullptr;
  check(dp_demo_rank(run.result.demo.get(), &def, &ranking));
  run.result.ranking.reset(ranking);
  dp_keypose best{};
  size_t n = 1;
  if (dp_ranking_count(ranking) > 0) {
    std::vector<dp_keypose> keys(dp_ranking_count(ranking));
    check(dp_ranking_keyposes(ranking, keys.data(), keys.size(), &n));
    best = keys[0];
  }
  report.count("poses", static_cast<double>(dp_ranking_count(ranking)));
  report.count("below_min_confidence", static_cast<double>(dp_demo_count(run.result.demo.get()) -
                                                           dp_ranking_count(ranking)));
  report.count("fit_rms", dp_ranking_fit_rms(ranking));
  report.count("best_index", static_cast<double>(best.index));
  char text[160];
  std::snprintf(text, sizeof text, "coordinate %s, %s fit; best key pose: index %llu at t = %.3f s",
                dp_coordinate_name(dp_ranking_coordinate(ranking)),
                def.fit == DP_FIT_SPLINE ? "spline" : "polynomial",
                static_cast<unsigned long long>(best.index), best.t);
  report.message = text;
}

void stage_plan(Run &run, StageReport &report) {
  dp_plan_def def = run.task.plan;
  def.planner = run.task.planner.c_str();
  def.time_limit = run.stage_limit(def.time_limit);
  def.rank = &run.task.rank;  // the same ranking as the ranking stage's
  def.should_stop = run.control.should_stop ? stop_of : nullptr;
  def.progress = plan_progress;
  def.user = &run;
  if (run.control.override_seed) def.seed = run.control.seed;
  dp_path *path = nullptr;
  check(dp_plan_object(run.result.scene.get(), run.result.demo.get(), &def, &path));
  run.result.path.reset(path);
  const dp_path *p = path;
  report.count("poses", static_cast<double>(count_of<double>([p](double *b, size_t c, size_t *k) {
                 return dp_path_poses(p, b, c, k);
               })));
  report.count("used_key_poses",
               static_cast<double>(count_of<uint64_t>([p](uint64_t *b, size_t c, size_t *k) {
                 return dp_path_used_keyposes(p, b, c, k);
               })));
  report.count("candidates",
               static_cast<double>(count_of<uint64_t>([p](uint64_t *b, size_t c, size_t *k) {
                 return dp_path_candidates(p, b, c, k);
               })));
  report.count("validity_checks", static_cast<double>(dp_path_validity_checks(p)));
  report.count("seed", static_cast<double>(dp_path_seed(p)));
  dp_path_certificate cert{};
  check(dp_path_get_certificate(p, &cert));
  if (std::isfinite(cert.min_clearance)) report.count("min_clearance_m", cert.min_clearance);
  size_t replaced = 0;
  check(dp_path_replaced(p, nullptr, 0, &replaced));
  std::vector<dp_replaced_keypose> moved(replaced);
  if (replaced) check(dp_path_replaced(p, moved.data(), replaced, &replaced));
  for (const dp_replaced_keypose &k : moved) {
    char text[160];
    std::snprintf(text, sizeof text,
                  "key pose %llu collides as recorded: moved %.2f mm and %.2f deg to a free pose",
                  static_cast<unsigned long long>(k.index), 1e3 * k.translation_m,
                  k.rotation_rad * 180 / M_PI);
    report.warnings.push_back(text);
  }
  const int32_t status = dp_path_status(p);
  report.outcome = dp_plan_status_name(status);
  report.message = dp_path_message(p);
  if (status == DP_PLAN_SOLVED) return;
  throw Error(status == DP_PLAN_TIMEOUT     ? DP_ERR_TIMEOUT
              : status == DP_PLAN_CANCELLED ? DP_ERR_CANCELLED
                                            : DP_ERR_NO_SOLUTION,
              report.message);
}

}  // namespace dp::task
