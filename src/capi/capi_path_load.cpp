// C entry point dp_path_load_json: a path file (dp_path_write_json's output) back into
// a dp_path, so that every dp_path_* accessor returns what the writer wrote.
#include <algorithm>
#include <memory>

#include "capi/barrier.hpp"
#include "capi/handles_plan.hpp"
#include "plan/path_json.hpp"

using dp::capi::guard;
using dp::capi::require_ptr;

namespace {

// The C views of a path read from a file. They mirror make_path in capi_plan.cpp, except
// that the pose arrays are the file's numbers exactly (make_path converts isometries,
// which would change last bits). Keep the two in step when dp_path gains a view.
std::unique_ptr<dp_path> path_from_file(dp::plan::PathFile &&file) {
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

}  // namespace

extern "C" {

dp_status dp_path_load_json(const char *file, dp_path **out) {
  if (out) *out = nullptr;
  return guard(__func__, [&] {
    require_ptr(out, "out");
    require_ptr(file, "file");
    *out = path_from_file(dp::plan::read_path_json(file)).release();
  });
}

}  // extern "C"
