// C entry points of task files and their runs (src/task holds the pipeline).
#include <cmath>
#include <cstring>

#include "capi/barrier.hpp"
#include "capi/def_sizes.hpp"
#include "capi/handles_demo.hpp"
#include "capi/handles_geometry.hpp"
#include "capi/handles_robot.hpp"
#include "report/report.hpp"
#include "task/task_file.hpp"
#include "task/task_run.hpp"

using dp::capi::guard;
using dp::capi::require_ptr;

struct dp_task {
  dp::task::TaskSpec spec;
};

struct dp_task_result {
  std::unique_ptr<dp::task::TaskResult> result;
};

namespace {

const dp::task::StageReport *stage_at(const dp_task_result *r, size_t stage) {
  require_ptr(r, "result");
  dp::require(stage < r->result->stages.size(), DP_ERR_OUT_OF_RANGE,
              "stage " + std::to_string(stage) + " is out of range (the run has " +
                  std::to_string(r->result->stages.size()) + " stages)");
  return &r->result->stages[stage];
}

}  // namespace

extern "C" {

dp_status dp_task_load_json(const char *file, dp_task **out) {
  if (out) *out = nullptr;
  return guard(__func__, [&] {
    require_ptr(file, "file");
    require_ptr(out, "out");
    auto task = std::make_unique<dp_task>();
    task->spec = dp::task::load_task_file(file);
    *out = dp::capi::hand_out(std::move(task));
  });
}

void dp_task_destroy(dp_task *task) { dp::capi::destroy_handle(task, __func__); }

const char *dp_task_file(const dp_task *task) {
  return dp::capi::live(task, __func__) ? task->spec.file.c_str() : nullptr;
}

dp_status dp_task_create(dp_task **out) {
  if (out) *out = nullptr;
  return guard(__func__, [&] {
    require_ptr(out, "out");
    auto task = std::make_unique<dp_task>();
    dp_rank_def_init(&task->spec.rank);
    dp_plan_def_init(&task->spec.plan);
    task->spec.planner = task->spec.plan.planner;
    dp_robot_plan_def_init(&task->spec.trajectory);
    *out = dp::capi::hand_out(std::move(task));
  });
}

dp_status dp_task_set_demo(dp_task *task, const dp_demo *demo) {
  return guard(__func__, [&] {
    require_ptr(task, "task");
    require_ptr(demo, "demo");
    dp::task::TaskSpec &t = task->spec;
    t.given.demo = std::shared_ptr<dp_demo>(
        dp::capi::hand_out(std::unique_ptr<dp_demo>(new dp_demo{demo->demo})), dp_demo_destroy);
    t.recording.reset();
    t.demonstration.clear();
  });
}

dp_status dp_task_set_scene(dp_task *task, const dp_scene *scene) {
  return guard(__func__, [&] {
    require_ptr(task, "task");
    require_ptr(scene, "scene");
    dp::require(scene->scene->committed(), DP_ERR_INVALID_STATE,
                "the scene is not committed (dp_scene_commit it before dp_task_set_scene)");
    task->spec.given.scene = scene;
  });
}

dp_status dp_task_set_robot(dp_task *task, const dp_robot *robot, const dp_robot_plan_def *def) {
  return guard(__func__, [&] {
    require_ptr(task, "task");
    dp::task::TaskSpec &t = task->spec;
    if (!robot) {
      t.robot.reset();
      t.given.robot = nullptr;
      return;
    }
    require_ptr(robot, "robot");
    dp::require(robot->has_chain, DP_ERR_INVALID_STATE,
                "the robot has no chain (give dp_robot_def.tip_link when loading it)");
    const dp_robot_plan_def d =
        dp::capi::read_def(def, dp_robot_plan_def_init, dp::capi::robot_plan_def_v1_size, "def");
    const size_t dof = robot->chain.dof();
    const auto copy = [dof](const double *p) {
      return p ? std::vector<double>(p, p + dof) : std::vector<double>();
    };
    dp::task::GivenInputs &g = t.given;
    g.seed = copy(d.seed);
    g.max_velocity = copy(d.max_velocity);
    g.max_acceleration = copy(d.max_acceleration);
    g.trajectory = d;
    g.trajectory.seed = g.trajectory.max_velocity = g.trajectory.max_acceleration = nullptr;
    g.trajectory.should_stop = nullptr;
    g.trajectory.user = nullptr;
    g.robot = robot;
  });
}

dp_status dp_task_set_rank_def(dp_task *task, const dp_rank_def *def) {
  return guard(__func__, [&] {
    require_ptr(task, "task");
    task->spec.rank = dp::capi::read_def(def, dp_rank_def_init, dp::capi::rank_def_v1_size, "def");
    task->spec.rank.should_stop = nullptr;
    task->spec.rank.user = nullptr;
  });
}

dp_status dp_task_set_plan_def(dp_task *task, const dp_plan_def *def) {
  return guard(__func__, [&] {
    require_ptr(task, "task");
    dp::task::TaskSpec &t = task->spec;
    t.plan = dp::capi::read_def(def, dp_plan_def_init, dp::capi::plan_def_v1_size, "def");
    dp_plan_def defaults;
    dp_plan_def_init(&defaults);
    t.planner = t.plan.planner ? t.plan.planner : defaults.planner;
    t.plan.planner = nullptr;  // pointed at t.planner by the plan stage
    t.plan.rank = nullptr;
    t.plan.should_stop = nullptr;
    t.plan.progress = nullptr;
    t.plan.user = nullptr;
  });
}

void dp_task_run_def_init(dp_task_run_def *def) {
  if (!def) return;
  std::memset(def, 0, sizeof *def);
  def->struct_size = sizeof *def;
  def->time_limit_s = DP_NO_TIME_LIMIT;
}

dp_status dp_task_run(const dp_task *task, const dp_task_run_def *def, dp_task_result **out) {
  if (out) *out = nullptr;
  const dp_status s = guard(__func__, [&] {
    require_ptr(task, "task");
    require_ptr(out, "out");
    const dp_task_run_def d =
        dp::capi::read_def(def, dp_task_run_def_init, sizeof(dp_task_run_def), "def");
    dp::require(!std::isnan(d.time_limit_s), DP_ERR_NOT_FINITE, "def->time_limit_s is NaN");
    dp::require(d.time_limit_s > 0, DP_ERR_OUT_OF_RANGE,
                "def->time_limit_s must be > 0 (s; DP_NO_TIME_LIMIT or +inf: no limit)");
    dp::require(d.override_seed == 0 || d.override_seed == 1, DP_ERR_OUT_OF_RANGE,
                "def->override_seed must be 0 or 1");
    const dp::task::TaskSpec &t = task->spec;
    dp::require(!t.scene.empty() || t.given.scene, DP_ERR_INVALID_STATE,
                "the task has no scene (dp_task_set_scene)");
    dp::require(t.recording || !t.demonstration.empty() || t.given.demo, DP_ERR_INVALID_STATE,
                "the task has no demonstration (dp_task_set_demo)");
    dp::task::RunControl c;
    c.time_limit_s = d.time_limit_s;
    c.should_stop = d.should_stop;
    c.progress = d.progress;
    c.user = d.user;
    c.override_seed = d.override_seed == 1;
    c.seed = d.seed;
    auto handle = std::make_unique<dp_task_result>();
    handle->result = dp::task::run_task(task->spec, c);
    *out = dp::capi::hand_out(std::move(handle));
  });
  if (s != DP_OK || (*out)->result->status == DP_OK) return s;
  // A failed stage is the run's status; the result still tells what was done.
  const dp::task::TaskResult &r = *(*out)->result;
  return guard(__func__, [&] { throw dp::Error(r.status, r.message); });
}

void dp_task_result_destroy(dp_task_result *result) { dp::capi::destroy_handle(result, __func__); }

int32_t dp_task_result_status(const dp_task_result *r) {
  return dp::capi::live(r, __func__) ? r->result->status : DP_ERR_NULL_POINTER;
}

const dp_scene *dp_task_result_scene(const dp_task_result *r) {
  return dp::capi::live(r, __func__) ? r->result->scene.get() : nullptr;
}
const dp_robot *dp_task_result_robot(const dp_task_result *r) {
  return dp::capi::live(r, __func__) ? r->result->robot.get() : nullptr;
}
const dp_demo *dp_task_result_demo(const dp_task_result *r) {
  return dp::capi::live(r, __func__) ? r->result->demo.get() : nullptr;
}
const dp_ranking *dp_task_result_ranking(const dp_task_result *r) {
  return dp::capi::live(r, __func__) ? r->result->ranking.get() : nullptr;
}
const dp_path *dp_task_result_path(const dp_task_result *r) {
  return dp::capi::live(r, __func__) ? r->result->path.get() : nullptr;
}
const dp_trajectory *dp_task_result_trajectory(const dp_task_result *r) {
  return dp::capi::live(r, __func__) ? r->result->trajectory.get() : nullptr;
}

size_t dp_task_result_stage_count(const dp_task_result *r) {
  return dp::capi::live(r, __func__) ? r->result->stages.size() : 0;
}

dp_status dp_task_result_stage(const dp_task_result *r, size_t stage, dp_task_stage *out) {
  return guard(__func__, [&] {
    const dp::task::StageReport &s = *stage_at(r, stage);
    require_ptr(out, "out");
    out->name = s.name.c_str();
    out->state = s.state;
    out->status = s.status;
    out->outcome = s.outcome.c_str();
    out->message = s.message.c_str();
    out->seconds = s.seconds;
    out->counter_count = s.counters.size();
    out->warning_count = s.warnings.size();
  });
}

dp_status dp_task_result_stage_counter(const dp_task_result *r, size_t stage, size_t k,
                                       const char **name, double *value) {
  return guard(__func__, [&] {
    const dp::task::StageReport &s = *stage_at(r, stage);
    dp::require(k < s.counters.size(), DP_ERR_OUT_OF_RANGE,
                "counter " + std::to_string(k) + " is out of range (stage '" + s.name + "' has " +
                    std::to_string(s.counters.size()) + ")");
    if (name) *name = s.counters[k].first.c_str();
    if (value) *value = s.counters[k].second;
  });
}

const char *dp_task_result_stage_warning(const dp_task_result *r, size_t stage, size_t k) {
  if (!dp::capi::live(r, __func__) || stage >= r->result->stages.size() ||
      k >= r->result->stages[stage].warnings.size())
    return nullptr;
  return r->result->stages[stage].warnings[k].c_str();
}

const char *dp_task_result_report_json(const dp_task_result *r) {
  return dp::capi::live(r, __func__) ? r->result->report_json.c_str() : nullptr;
}

dp_status dp_task_result_write_report(const dp_task_result *result, const char *file) {
  return guard(__func__, [&] {
    require_ptr(result, "result");
    require_ptr(file, "file");
    dp::report::write_report(*result->result, file);
  });
}

}  // extern "C"
