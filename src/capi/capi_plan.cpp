// C entry points for object planning: dp_plan_object, the dp_path accessors, path
// export and the planner list.
#include <algorithm>
#include <cstddef>
#include <cstring>

#include "capi/barrier.hpp"
#include "capi/def_sizes.hpp"
#include "capi/handles_demo.hpp"
#include "capi/handles_geometry.hpp"
#include "capi/handles_plan.hpp"
#include "core/pose.hpp"
#include "io/path_json.hpp"
#include "plan/planner_registry.hpp"

using dp::capi::guard;
using dp::capi::require_ptr;

namespace {

// Callers built before split_try_time was appended pass the smaller struct.

dp::plan::ObjectPlanOptions options_of(const dp_plan_def &d) {
  dp::plan::ObjectPlanOptions o;
  if (d.planner) o.planner = d.planner;
  o.seed = d.seed;
  o.segment_time = d.segment_time;
  o.time_limit = d.time_limit;
  o.first_try_time = d.first_try_time;
  o.budget_growth = d.budget_growth;
  o.split_try_time = d.split_try_time;
  o.range = d.range;
  o.checks_per_second = d.checks_per_second;
  o.max_checks = d.max_checks;
  o.resolution = d.resolution;
  o.clearance_margin = d.clearance_margin;
  o.max_step_m = d.max_step_m;
  o.max_step_rad = d.max_step_rad;
  o.rotation_length = d.rotation_length;
  o.max_candidates = d.max_candidates;
  o.min_separation_s = d.min_separation_s;
  o.free_pose_radius = d.free_pose_radius;
  if (d.rank)
    o.rank = dp::capi::read_def(d.rank, dp_rank_def_init, dp::capi::rank_def_v1_size, "def->rank");
  dp::require(d.postprocess == 0 || d.postprocess == 1, DP_ERR_OUT_OF_RANGE,
              "postprocess must be 0 or 1");
  o.postprocess = d.postprocess != 0;
  dp::require(d.subdivide == 0 || d.subdivide == 1, DP_ERR_OUT_OF_RANGE,
              "subdivide must be 0 or 1");
  o.subdivide = d.subdivide != 0;
  dp::require(d.local_moves == 0 || d.local_moves == 1, DP_ERR_OUT_OF_RANGE,
              "local_moves must be 0 or 1");
  o.local_moves = d.local_moves != 0;
  if (d.should_stop) {
    const dp_should_stop_fn fn = d.should_stop;
    void *user = d.user;
    o.should_stop = [fn, user] { return fn(user) != 0; };
  }
  if (d.progress) {
    const dp_plan_progress_fn fn = d.progress;
    void *user = d.user;
    auto attempts = std::make_shared<uint32_t>(0);
    o.progress = [fn, user, attempts](const dp::plan::AttemptReport &, std::size_t inserted,
                                      double elapsed) {
      fn(++*attempts, static_cast<uint32_t>(inserted), elapsed, user);
    };
  }
  return o;
}

void append7(const std::vector<Eigen::Isometry3d> &path, std::vector<double> &out) {
  out.resize(7 * path.size());
  for (size_t i = 0; i < path.size(); ++i) dp::pose_to7(path[i], &out[7 * i]);
}

// A fresh result with its pose numbers made from its isometries.
dp::io::PathFile numbered(dp::plan::ObjectPlanResult &&result) {
  dp::io::PathFile f;
  f.result = std::move(result);
  const dp::plan::GuidedResult &r = f.result.guided;
  append7(r.path, f.poses7);
  append7(r.raw_path, f.raw7);
  for (const auto &c : r.replaced) {
    std::array<double, 14> both{};
    dp::pose_to7(c.original, both.data());
    dp::pose_to7(c.replacement, both.data() + 7);
    f.replaced7.push_back(both);
  }
  return f;
}

template <class T>
void copy_out(const std::vector<T> &v, size_t per_item, T *out, size_t capacity, size_t *count,
              const char *what) {
  if (dp::capi::buffer_ready(out, capacity, v.size() / per_item, count, what))
    std::copy(v.begin(), v.end(), out);
}

int32_t status_code(dp::plan::PlanStatus s) {
  switch (s) {
    case dp::plan::PlanStatus::solved:
      return DP_PLAN_SOLVED;
    case dp::plan::PlanStatus::timeout:
      return DP_PLAN_TIMEOUT;
    case dp::plan::PlanStatus::infeasible:
      return DP_PLAN_INFEASIBLE;
    case dp::plan::PlanStatus::cancelled:
      return DP_PLAN_CANCELLED;
  }
  return -1;
}

}  // namespace

namespace dp::capi {

std::unique_ptr<dp_path> make_path(dp::io::PathFile &&file) {
  auto p = std::make_unique<dp_path>();
  p->result = std::move(file.result);
  p->poses7 = std::move(file.poses7);
  p->raw7 = std::move(file.raw7);
  const dp::plan::GuidedResult &r = p->result.guided;
  p->used.assign(r.used_key_poses.begin(), r.used_key_poses.end());
  p->candidates.assign(p->result.candidates.begin(), p->result.candidates.end());
  p->segment_planners.reserve(r.segments.size());  // no reallocation: the views point in
  for (const auto &s : r.segments) p->segment_planners.push_back(s.planner);
  for (size_t i = 0; i < r.segments.size(); ++i) {
    const auto &s = r.segments[i];
    dp_path_segment c{};
    c.from = s.from_index;
    c.to = s.to_index;
    c.planner = p->segment_planners[i].c_str();
    c.time_s = s.time;
    c.attempts = s.attempts;
    c.solved = s.solved ? 1 : 0;
    p->segments.push_back(c);
  }
  for (size_t i = 0; i < r.replaced.size(); ++i) {
    const auto &c = r.replaced[i];
    dp_replaced_keypose k{};
    k.index = c.index;
    std::copy(file.replaced7[i].begin(), file.replaced7[i].begin() + 7, k.original);
    std::copy(file.replaced7[i].begin() + 7, file.replaced7[i].end(), k.replacement);
    k.distance = c.distance;
    k.translation_m = c.translation_m;
    k.rotation_rad = c.rotation_rad;
    p->replaced.push_back(k);
  }
  return p;
}

}  // namespace dp::capi

extern "C" {

void dp_plan_def_init(dp_plan_def *def) {
  if (!def) return;
  std::memset(def, 0, sizeof *def);
  def->struct_size = sizeof *def;
  // Every default comes from the core's options (plan/plan_defaults.hpp).
  const dp::plan::ObjectPlanOptions o;
  def->planner = dp::plan::defaults::planner;  // a static string, as the field needs
  def->seed = o.seed;
  def->segment_time = o.segment_time;
  def->time_limit = o.time_limit;
  def->first_try_time = o.first_try_time;
  def->budget_growth = o.budget_growth;
  def->range = o.range;
  def->checks_per_second = o.checks_per_second;
  def->max_step_m = o.max_step_m;
  def->max_step_rad = o.max_step_rad;
  def->rotation_length = o.rotation_length;
  def->max_candidates = static_cast<uint32_t>(o.max_candidates);
  def->min_separation_s = o.min_separation_s;
  def->free_pose_radius = o.free_pose_radius;
  def->rank = nullptr;  // dp_rank_def_init's defaults with the spline (effective_rank_def)
  def->postprocess = o.postprocess ? 1 : 0;
  def->subdivide = o.subdivide ? 1 : 0;
  def->should_stop = nullptr;
  def->progress = nullptr;
  def->user = nullptr;
  def->split_try_time = o.split_try_time;
  def->resolution = o.resolution;
  def->clearance_margin = o.clearance_margin;
  def->max_checks = o.max_checks;
  def->local_moves = o.local_moves ? 1 : 0;
}

dp_status dp_plan_object(const dp_scene *scene, const dp_demo *demo_or_null, const dp_plan_def *def,
                         dp_path **out) {
  if (out) *out = nullptr;
  return guard(__func__, [&] {
    require_ptr(out, "out");
    require_ptr(scene, "scene");
    const dp_plan_def d =
        dp::capi::read_def(def, dp_plan_def_init, dp::capi::plan_def_v1_size, "def");
    const dp::plan::ObjectPlanOptions o = options_of(d);
    if (demo_or_null) require_ptr(demo_or_null, "demo_or_null");
    const dp::Demo *demo = demo_or_null ? demo_or_null->demo.get() : nullptr;
    *out = dp::capi::hand_out(
        dp::capi::make_path(numbered(dp::plan::plan_object(*scene->scene, demo, o))));
  });
}

void dp_path_destroy(dp_path *path) { dp::capi::destroy_handle(path, __func__); }

int32_t dp_path_status(const dp_path *path) {
  return dp::capi::live(path, __func__) ? status_code(path->result.guided.status) : -1;
}

const char *dp_plan_status_name(int32_t status) {
  switch (status) {
    case DP_PLAN_SOLVED:
      return "solved";
    case DP_PLAN_TIMEOUT:
      return "timeout";
    case DP_PLAN_INFEASIBLE:
      return "infeasible";
    case DP_PLAN_CANCELLED:
      return "cancelled";
    default:
      return nullptr;
  }
}

const char *dp_path_message(const dp_path *path) {
  return dp::capi::live(path, __func__) ? path->result.guided.message.c_str() : "";
}

dp_status dp_path_poses(const dp_path *path, double *out7, size_t capacity, size_t *count) {
  return guard(__func__, [&] {
    require_ptr(path, "path");
    copy_out(path->poses7, 7, out7, capacity, count, "out7");
  });
}

dp_status dp_path_raw_poses(const dp_path *path, double *out7, size_t capacity, size_t *count) {
  return guard(__func__, [&] {
    require_ptr(path, "path");
    copy_out(path->raw7, 7, out7, capacity, count, "out7");
  });
}

dp_status dp_path_used_keyposes(const dp_path *path, uint64_t *out, size_t capacity,
                                size_t *count) {
  return guard(__func__, [&] {
    require_ptr(path, "path");
    copy_out(path->used, 1, out, capacity, count, "out");
  });
}

dp_status dp_path_candidates(const dp_path *path, uint64_t *out, size_t capacity, size_t *count) {
  return guard(__func__, [&] {
    require_ptr(path, "path");
    copy_out(path->candidates, 1, out, capacity, count, "out");
  });
}

dp_status dp_path_segments(const dp_path *path, dp_path_segment *out, size_t capacity,
                           size_t *count) {
  return guard(__func__, [&] {
    require_ptr(path, "path");
    copy_out(path->segments, 1, out, capacity, count, "out");
  });
}

dp_status dp_path_replaced(const dp_path *path, dp_replaced_keypose *out, size_t capacity,
                           size_t *count) {
  return guard(__func__, [&] {
    require_ptr(path, "path");
    copy_out(path->replaced, 1, out, capacity, count, "out");
  });
}

dp_status dp_path_get_certificate(const dp_path *path, dp_path_certificate *out) {
  return guard(__func__, [&] {
    require_ptr(path, "path");
    require_ptr(out, "out");
    const dp::plan::ObjectPlanResult &r = path->result;
    out->resolution = r.resolution;
    out->part_radius = r.part_radius;
    out->min_clearance = r.min_clearance;
    out->clearance_step = r.clearance_step;
    out->clearance_margin = r.clearance_margin;
  });
}

uint64_t dp_path_validity_checks(const dp_path *path) {
  return dp::capi::live(path, __func__) ? path->result.guided.validity_checks : 0;
}

double dp_path_total_time(const dp_path *path) {
  return dp::capi::live(path, __func__) ? path->result.guided.total_time : 0.0;
}

uint64_t dp_path_seed(const dp_path *path) {
  return dp::capi::live(path, __func__) ? path->result.guided.seed : 0;
}

const char *dp_path_planner(const dp_path *path) {
  return dp::capi::live(path, __func__) ? path->result.guided.planner.c_str() : "";
}

dp_status dp_path_write_json(const dp_path *path, const char *file) {
  return guard(__func__, [&] {
    require_ptr(path, "path");
    require_ptr(file, "file");
    // The numbers the accessors return: a loaded path keeps its file's bit for bit.
    std::vector<std::array<double, 14>> replaced7(path->replaced.size());
    for (size_t i = 0; i < path->replaced.size(); ++i) {
      std::copy_n(path->replaced[i].original, 7, replaced7[i].data());
      std::copy_n(path->replaced[i].replacement, 7, replaced7[i].data() + 7);
    }
    dp::io::write_path_json(path->result, {path->poses7, path->raw7, replaced7}, file);
  });
}

size_t dp_planner_count(void) { return dp::plan::planner_names().size(); }

const char *dp_planner_name(size_t i) {
  const auto &names = dp::plan::planner_names();
  return i < names.size() ? names[i].c_str() : nullptr;
}

}  // extern "C"
