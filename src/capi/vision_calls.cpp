// libdemoplan.so's vision entry points: each loads the vision module on first use
// (capi/vision_loader.hpp) and forwards to it, or returns DP_ERR_UNSUPPORTED with the
// reason when it cannot be loaded (every output handle then NULL, as for any failure).
// Calls on a NULL tracker answer here, loading nothing. Shared library only.
#include "capi/vision_loader.hpp"

namespace vm = dp::vision_module;

namespace {

template <class T>
void set_null(T **out) {
  if (out) *out = nullptr;
}

}  // namespace

extern "C" {

dp_status dp_detect_markers(const dp_image *image, const dp_detect_def *def, dp_marker *out,
                            size_t capacity, size_t *count) {
  const vm::Table *t;
  if (const dp_status s = vm::get(__func__, &t)) return s;
  return t->dp_detect_markers(image, def, out, capacity, count);
}

dp_status dp_detect_markers_file(const char *path, const dp_detect_def *def, dp_marker *out,
                                 size_t capacity, size_t *count) {
  const vm::Table *t;
  if (const dp_status s = vm::get(__func__, &t)) return s;
  return t->dp_detect_markers_file(path, def, out, capacity, count);
}

dp_status dp_detect_markers_ex(const dp_image *image, const char *path, const dp_detect_def *def,
                               dp_marker *out, dp_marker_quality *quality, size_t capacity,
                               size_t *count) {
  const vm::Table *t;
  if (const dp_status s = vm::get(__func__, &t)) return s;
  return t->dp_detect_markers_ex(image, path, def, out, quality, capacity, count);
}

dp_status dp_tracker_create(const char *const *camera_files, const double *world_T_cameras7,
                            size_t camera_count, const char *objects_file,
                            const dp_tracker_def *def, dp_tracker **out) {
  set_null(out);
  const vm::Table *t;
  if (const dp_status s = vm::get(__func__, &t)) return s;
  return t->dp_tracker_create(camera_files, world_T_cameras7, camera_count, objects_file, def, out);
}

dp_status dp_capture(const char *rig_file, const char *objects_file, const dp_tracker_def *def,
                     dp_frame_progress_fn progress, dp_should_stop_fn should_stop, void *user,
                     dp_tracker **out) {
  set_null(out);
  const vm::Table *t;
  if (const dp_status s = vm::get(__func__, &t)) return s;
  return t->dp_capture(rig_file, objects_file, def, progress, should_stop, user, out);
}

void dp_tracker_destroy(dp_tracker *tracker) {
  const vm::Table *t;
  if (tracker && vm::get(__func__, &t) == DP_OK) t->dp_tracker_destroy(tracker);
}

dp_status dp_tracker_check(const dp_tracker *tracker) {
  const vm::Table *t;
  if (const dp_status s = vm::get(__func__, &t)) return s;
  return t->dp_tracker_check(tracker);
}

dp_status dp_tracker_camera_report(const dp_tracker *tracker, size_t camera,
                                   dp_camera_report *out) {
  const vm::Table *t;
  if (const dp_status s = vm::get(__func__, &t)) return s;
  return t->dp_tracker_camera_report(tracker, camera, out);
}

dp_status dp_tracker_push_frame(dp_tracker *tracker, uint32_t camera, double time,
                                const dp_image *image) {
  const vm::Table *t;
  if (const dp_status s = vm::get(__func__, &t)) return s;
  return t->dp_tracker_push_frame(tracker, camera, time, image);
}

dp_status dp_tracker_push_file(dp_tracker *tracker, uint32_t camera, double time,
                               const char *path) {
  const vm::Table *t;
  if (const dp_status s = vm::get(__func__, &t)) return s;
  return t->dp_tracker_push_file(tracker, camera, time, path);
}

dp_status dp_tracker_flush(dp_tracker *tracker) {
  const vm::Table *t;
  if (const dp_status s = vm::get(__func__, &t)) return s;
  return t->dp_tracker_flush(tracker);
}

size_t dp_tracker_camera_count(const dp_tracker *tracker) {
  const vm::Table *t;
  return tracker && vm::get(__func__, &t) == DP_OK ? t->dp_tracker_camera_count(tracker) : 0;
}

size_t dp_tracker_object_count(const dp_tracker *tracker) {
  const vm::Table *t;
  return tracker && vm::get(__func__, &t) == DP_OK ? t->dp_tracker_object_count(tracker) : 0;
}

size_t dp_tracker_frame_count(const dp_tracker *tracker) {
  const vm::Table *t;
  return tracker && vm::get(__func__, &t) == DP_OK ? t->dp_tracker_frame_count(tracker) : 0;
}

const char *dp_tracker_object_name(const dp_tracker *tracker, size_t object) {
  const vm::Table *t;
  return tracker && vm::get(__func__, &t) == DP_OK ? t->dp_tracker_object_name(tracker, object)
                                                   : nullptr;
}

dp_status dp_tracker_object_pose(const dp_tracker *tracker, size_t frame, size_t object,
                                 double *time, dp_object_pose *out) {
  const vm::Table *t;
  if (const dp_status s = vm::get(__func__, &t)) return s;
  return t->dp_tracker_object_pose(tracker, frame, object, time, out);
}

dp_status dp_tracker_object_cameras(const dp_tracker *tracker, size_t frame, size_t object,
                                    uint64_t *used, uint64_t *dropped, int32_t *rejected) {
  const vm::Table *t;
  if (const dp_status s = vm::get(__func__, &t)) return s;
  return t->dp_tracker_object_cameras(tracker, frame, object, used, dropped, rejected);
}

dp_status dp_tracker_sightings(const dp_tracker *tracker, size_t camera, size_t object,
                               size_t *frames) {
  const vm::Table *t;
  if (const dp_status s = vm::get(__func__, &t)) return s;
  return t->dp_tracker_sightings(tracker, camera, object, frames);
}

dp_status dp_tracker_demo(const dp_tracker *tracker, const char *moving, const char *fixed,
                          double smoothing_sigma_s, dp_demo **out) {
  set_null(out);
  const vm::Table *t;
  if (const dp_status s = vm::get(__func__, &t)) return s;
  return t->dp_tracker_demo(tracker, moving, fixed, smoothing_sigma_s, out);
}

dp_status dp_calibrate_rig(const char *const *image_folders, size_t camera_count,
                           const dp_calibration_def *def, const char *output_dir,
                           dp_frame_progress_fn progress, void *user, dp_camera_calibration *out) {
  const vm::Table *t;
  if (const dp_status s = vm::get(__func__, &t)) return s;
  return t->dp_calibrate_rig(image_folders, camera_count, def, output_dir, progress, user, out);
}

}  // extern "C"
