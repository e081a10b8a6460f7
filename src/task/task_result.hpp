// What dp_task_run made: the stages' objects (C handles, owned here) and one report per
// stage. Built by run_task (task_run.cpp), read through the C API (capi_task.cpp).
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "demoplan.h"

namespace dp::task {

// A C handle owned by the result, freed by its destroy function.
template <class T, void (*Destroy)(T *)>
struct HandleDeleter {
  void operator()(T *p) const { Destroy(p); }
};
template <class T, void (*Destroy)(T *)>
using Owned = std::unique_ptr<T, HandleDeleter<T, Destroy>>;

// A C handle the result made (owned), shares with the task, or borrows from the caller
// (a handle given to dp_task_set_scene / _robot).
template <class T, void (*Destroy)(T *)>
class Held {
 public:
  void reset(T *p) { p_ = std::shared_ptr<T>(p, Destroy); }
  void share(std::shared_ptr<T> p) { p_ = std::move(p); }
  void borrow(const T *p) { p_ = std::shared_ptr<T>(std::shared_ptr<T>(), const_cast<T *>(p)); }
  T *get() const { return p_.get(); }
  explicit operator bool() const { return p_.get() != nullptr; }

 private:
  std::shared_ptr<T> p_;
};

struct StageReport {
  std::string name;
  int32_t state = DP_STAGE_NOT_RUN;
  dp_status status = DP_OK;
  std::string outcome = "not_run", message;
  double seconds = 0;
  std::vector<std::pair<std::string, double>> counters;  // in the order they were set
  std::vector<std::string> warnings;

  void count(const std::string &key, double value) { counters.emplace_back(key, value); }
};

struct TaskResult {
  std::string task_file;
  dp_status status = DP_OK;
  std::string failed_stage, message;  // the failed stage and what it said
  double seconds = 0;
  std::vector<StageReport> stages;  // every stage of the task, in run order
  std::string report_json;          // made once the run ended (task_report.cpp)

  Held<dp_scene, dp_scene_destroy> scene;
  Held<dp_robot, dp_robot_destroy> robot;
  Held<dp_demo, dp_demo_destroy> demo;
  Owned<dp_ranking, dp_ranking_destroy> ranking;
  Owned<dp_path, dp_path_destroy> path;
  Owned<dp_trajectory, dp_trajectory_destroy> trajectory;
};

// The report as JSON text (format "demoplan.report", docs/file-formats.md).
std::string report_json(const TaskResult &result);

}  // namespace dp::task
