// The run's report as JSON (format "demoplan.report", docs/file-formats.md).
#include <cmath>
#include <nlohmann/json.hpp>

#include "task/task_result.hpp"

namespace dp::task {

namespace {

using ordered = nlohmann::ordered_json;

// "DP_ERR_TIMEOUT" of "DP_ERR_TIMEOUT: time limit reached".
std::string status_name(dp_status s) {
  const std::string text = dp_status_string(s);
  return text.substr(0, text.find(':'));
}

const char *state_name(int32_t state) {
  return state == DP_STAGE_DONE ? "done" : state == DP_STAGE_FAILED ? "failed" : "not_run";
}

}  // namespace

std::string report_json(const TaskResult &r) {
  ordered stages = ordered::array();
  for (const StageReport &s : r.stages) {
    ordered counters = ordered::object();
    for (const auto &[key, value] : s.counters)  // counts print as whole numbers
      counters[key] = std::floor(value) == value && std::fabs(value) < 9e15
                          ? ordered(static_cast<int64_t>(value))
                          : ordered(value);
    stages.push_back({{"name", s.name},
                      {"state", state_name(s.state)},
                      {"status", status_name(s.status)},
                      {"code", s.status},
                      {"outcome", s.outcome},
                      {"message", s.message},
                      {"seconds", s.seconds},
                      {"counters", counters},
                      {"warnings", s.warnings}});
  }
  const ordered doc = {
      {"format", "demoplan.report"},
      {"version", 1},
      {"task", r.task_file},
      {"ok", r.status == DP_OK},
      {"status", status_name(r.status)},
      {"code", r.status},
      {"failed_stage", r.failed_stage.empty() ? ordered(nullptr) : ordered(r.failed_stage)},
      {"message", r.message},
      {"seconds", r.seconds},
      {"stages", stages}};
  // Messages quote user files: invalid UTF-8 is replaced rather than thrown on.
  return doc.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

}  // namespace dp::task
