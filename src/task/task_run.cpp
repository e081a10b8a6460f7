#include "task/task_run.hpp"

#include <algorithm>

#include "core/error.hpp"

namespace dp::task {

namespace {

using StageFn = void (*)(Run &, StageReport &);

struct StageEntry {
  const char *name;
  StageFn run;
};

// The task's stages in run order: quick checks of the scene and robot files first, so
// that a typo there fails before minutes of capture.
std::vector<StageEntry> stages_of(const TaskSpec &t) {
  std::vector<StageEntry> s{{"scene", stage_scene}};
  if (t.has_robot()) s.push_back({"robot", stage_robot});
  if (t.recording)
    s.push_back({"capture", stage_capture});
  else
    s.push_back({"demonstration", stage_demonstration});
  s.push_back({"ranking", stage_ranking});
  s.push_back({"plan", stage_plan});
  if (t.has_robot()) s.push_back({"trajectory", stage_trajectory});
  return s;
}

const char *outcome_of(dp_status s) {
  switch (s) {
    case DP_ERR_TIMEOUT:
      return "timeout";
    case DP_ERR_CANCELLED:
      return "cancelled";
    default:
      return "error";
  }
}

}  // namespace

void check(dp_status status) {
  if (status != DP_OK) throw Error(status, dp_last_error());
}

Run::Run(const TaskSpec &t, const RunControl &c, TaskResult &r)
    : task(t), control(c), result(r), start_(SteadyClock::now()) {
  deadline_ = deadline_after(start_, std::min(c.time_limit_s, t.time_limit_s));
}

double Run::elapsed_s() const {
  return std::chrono::duration<double>(SteadyClock::now() - start_).count();
}

double Run::remaining_s() const {
  if (deadline_ == SteadyClock::time_point::max()) return DP_NO_TIME_LIMIT;
  return std::chrono::duration<double>(deadline_ - SteadyClock::now()).count();
}

void Run::progress(const char *stage, int64_t done, int64_t total) const {
  if (control.progress) control.progress(stage, done, total, elapsed_s(), control.user);
}

double Run::stage_limit(double limit_s) const {
  require(!user_stop(), DP_ERR_CANCELLED, "should_stop asked to stop before the stage began");
  const double left = remaining_s();
  require(left > 0, DP_ERR_TIMEOUT, "no time left of the run's time limit");
  return std::min(limit_s, left);
}

std::unique_ptr<TaskResult> run_task(const TaskSpec &task, const RunControl &control) {
  auto result = std::make_unique<TaskResult>();
  result->task_file = task.file;
  const std::vector<StageEntry> stages = stages_of(task);
  for (const StageEntry &s : stages) {
    result->stages.emplace_back();
    result->stages.back().name = s.name;
  }
  Run run(task, control, *result);
  for (size_t i = 0; i < stages.size(); ++i) {
    StageReport &report = result->stages[i];
    const double t0 = run.elapsed_s();
    run.progress(stages[i].name, 0, -1);
    try {
      stages[i].run(run, report);
      report.state = DP_STAGE_DONE;
      if (report.outcome == "not_run") report.outcome = "done";
    } catch (const Error &e) {
      report.state = DP_STAGE_FAILED;
      report.status = e.status();
      if (report.outcome == "not_run") report.outcome = outcome_of(e.status());
      report.message = e.what();
    }
    report.seconds = run.elapsed_s() - t0;
    run.progress(stages[i].name, 1, 1);
    if (report.state == DP_STAGE_FAILED) {
      result->status = report.status;
      result->failed_stage = report.name;
      result->message = report.name + ": " + report.outcome + ": " + report.message;
      break;
    }
  }
  result->seconds = run.elapsed_s();
  result->report_json = report_json(*result);
  return result;
}

}  // namespace dp::task
