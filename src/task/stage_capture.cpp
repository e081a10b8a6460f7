// The capture stage: a recording through dp_capture, the demonstration fixed_T_moving
// from dp_tracker_demo, placed in the scene frame by the recording's fixed_pose.
#include <algorithm>
#include <memory>

#include "core/error.hpp"
#include "task/task_run.hpp"

namespace dp::task {

namespace {

// dp_capture's should_stop and progress: the caller's stop and the run's deadline
// (dp_capture has no time limit of its own), remembering which one stopped it.
struct CaptureWatch {
  const Run *run;
  bool cancelled = false, timed_out = false;

  static int should_stop(void *user) {
    auto *w = static_cast<CaptureWatch *>(user);
    if (!w->cancelled && w->run->user_stop()) w->cancelled = true;
    if (!w->timed_out && w->run->timed_out()) w->timed_out = true;
    return w->cancelled || w->timed_out;
  }
  static void progress(int64_t done, int64_t total, void *user) {
    static_cast<CaptureWatch *>(user)->run->progress("capture", done, total);
  }
};

bool is_identity(const double p[7]) {
  static const double id[7] = {0, 0, 0, 1, 0, 0, 0};
  return std::equal(p, p + 7, id);  // by value: -0 is 0
}

// fixed_T_moving -> scene_T_moving.
dp_demo *placed(const dp_demo *demo, const double scene_T_fixed[7]) {
  size_t n = 0;
  check(dp_demo_poses(demo, nullptr, 0, &n));
  std::vector<double> poses(7 * n), times(n), out(7 * n);
  check(dp_demo_poses(demo, poses.data(), n, &n));
  check(dp_demo_times(demo, times.data(), n, &n));
  for (size_t i = 0; i < n; ++i) check(dp_pose_compose(scene_T_fixed, &poses[7 * i], &out[7 * i]));
  dp_demo *result = nullptr;
  check(dp_demo_from_poses(out.data(), times.data(), n, &result));
  return result;
}

// Counts and warnings of the tracker: frames, cameras that dropped out or disagreed.
void describe(const dp_tracker *t, size_t poses, StageReport &report) {
  const size_t frames = dp_tracker_frame_count(t), cameras = dp_tracker_camera_count(t);
  report.count("frames", static_cast<double>(frames));
  report.count("cameras", static_cast<double>(cameras));
  report.count("poses", static_cast<double>(poses));
  report.count("frames_missing", static_cast<double>(frames - poses));
  for (size_t c = 0; c < cameras; ++c) {
    dp_camera_report r;
    check(dp_tracker_camera_report(t, c, &r));
    if (r.frames_without > 0)
      report.warnings.push_back("camera " + std::to_string(c) + " has no image in " +
                                std::to_string(r.frames_without) + " frame(s)");
    if (r.disagreed > 0)
      report.warnings.push_back("camera " + std::to_string(c) + " disagreed with the others in " +
                                std::to_string(r.disagreed) + " of " + std::to_string(r.compared) +
                                " shared sightings and was dropped there");
  }
  if (frames > poses)
    report.warnings.push_back(std::to_string(frames - poses) + " of " + std::to_string(frames) +
                              " frames lack the moving or the fixed object");
}

}  // namespace

void stage_capture(Run &run, StageReport &report) {
  run.stage_limit(DP_NO_TIME_LIMIT);
  const Recording &r = *run.task.recording;
  dp_tracker_def def = r.tracker;
  def.moving = r.moving.c_str();
  def.fixed = r.fixed.c_str();
  CaptureWatch watch{&run};
  dp_tracker *raw = nullptr;
  const dp_status s = dp_capture(r.rig.c_str(), r.objects.c_str(), &def, CaptureWatch::progress,
                                 CaptureWatch::should_stop, &watch, &raw);
  const std::unique_ptr<dp_tracker, void (*)(dp_tracker *)> tracker(raw, dp_tracker_destroy);
  if (s == DP_ERR_CANCELLED && watch.timed_out && !watch.cancelled)
    throw Error(DP_ERR_TIMEOUT, "the run's time limit ran out during the capture");
  check(s);
  dp_demo *demo = nullptr;
  check(dp_tracker_demo(tracker.get(), r.moving.c_str(), r.fixed.c_str(), r.smoothing_sigma_s,
                        &demo));
  run.result.demo.reset(demo);
  const size_t poses = dp_demo_count(demo);
  // The old demonstration is freed only after its placed copy is made.
  if (!is_identity(r.scene_T_fixed)) run.result.demo.reset(placed(demo, r.scene_T_fixed));
  describe(tracker.get(), poses, report);
  report.message = std::to_string(poses) + " poses of " + r.moving + " relative to " + r.fixed +
                   " from " + std::to_string(dp_tracker_frame_count(tracker.get())) +
                   " frames of " + std::to_string(dp_tracker_camera_count(tracker.get())) +
                   " camera(s)";
}

}  // namespace dp::task
