// dp_task_run's pipeline: the task's stages in order (scene, robot, capture or
// demonstration, ranking, plan, trajectory), each through the stage's own C call, under
// one deadline and one should_stop; the first failing stage ends the run.
//
// The task module is the one part of the library above the C facade: it composes the C
// calls exactly as a caller would, so each stage keeps its call's checks, messages and
// handles (which the result hands out).
#pragma once

#include "core/deadline.hpp"
#include "task/task_file.hpp"
#include "task/task_result.hpp"

namespace dp::task {

struct RunControl {
  double time_limit_s = DP_NO_TIME_LIMIT;
  dp_should_stop_fn should_stop = nullptr;
  dp_task_progress_fn progress = nullptr;
  void *user = nullptr;
  bool override_seed = false;
  uint64_t seed = 0;
};

// Never throws dp::Error for a stage's failure: that is recorded in the result (status,
// failed stage, the stage's report). Throws only std::bad_alloc and the like.
std::unique_ptr<TaskResult> run_task(const TaskSpec &task, const RunControl &control);

// The running pipeline as the stages see it (task_stages.cpp).
class Run {
 public:
  Run(const TaskSpec &task, const RunControl &control, TaskResult &result);

  const TaskSpec &task;
  const RunControl &control;
  TaskResult &result;

  // Seconds left before the run's deadline (DP_NO_TIME_LIMIT without one); <= 0: none.
  double remaining_s() const;
  bool timed_out() const { return SteadyClock::now() >= deadline_; }
  // The caller's should_stop (false without one).
  bool user_stop() const { return control.should_stop && control.should_stop(control.user) != 0; }
  double elapsed_s() const;
  void progress(const char *stage, int64_t done, int64_t total) const;
  // The time limit a stage with its own `limit_s` gets: the smaller of both. Throws
  // TIMEOUT when no time is left, CANCELLED when should_stop asks to stop.
  double stage_limit(double limit_s) const;

 private:
  SteadyClock::time_point start_, deadline_;
};

// Throws dp::Error(status, dp_last_error()) when a C call failed.
void check(dp_status status);

// The stages; each fills its report and the result's objects, or throws dp::Error.
void stage_scene(Run &run, StageReport &report);
void stage_robot(Run &run, StageReport &report);
void stage_capture(Run &run, StageReport &report);
void stage_demonstration(Run &run, StageReport &report);
void stage_ranking(Run &run, StageReport &report);
void stage_plan(Run &run, StageReport &report);
void stage_trajectory(Run &run, StageReport &report);

}  // namespace dp::task
