// The interface between libdemoplan.so and libdemoplan-vision.so, the vision stage
// (everything that needs OpenCV and the AprilTag library), which the shared library loads
// on the first vision call so that a process that never calls one never loads OpenCV
// (vision_loader.cpp). The module exports one function, kVisionGetter; given the
// core's services it returns its table of the public vision entry points. Both sides are
// built from one source tree, so the version check is equality.
//
// Process state lives in the core only and reaches the module through Services: the
// calling thread's last error, the log sink, the input limits, the live handles. The module's
// definitions of dp::capi::fail, dp::log and dp::input_limit forward to them
// (vision_module_entry.cpp); the static library has no module and no forwarding.
#pragma once

#include <cstdint>

#include "demoplan.h"

// The vision entry points the table carries: all but the *_def_init functions, which
// stay in the core (filling a def needs no OpenCV, and task files use them).
#define DP_VISION_FUNCTIONS(X) \
  X(dp_detect_markers)         \
  X(dp_detect_markers_file)    \
  X(dp_detect_markers_ex)      \
  X(dp_tracker_create)         \
  X(dp_capture)                \
  X(dp_tracker_destroy)        \
  X(dp_tracker_check)          \
  X(dp_tracker_camera_report)  \
  X(dp_tracker_push_frame)     \
  X(dp_tracker_push_file)      \
  X(dp_tracker_flush)          \
  X(dp_tracker_camera_count)   \
  X(dp_tracker_object_count)   \
  X(dp_tracker_frame_count)    \
  X(dp_tracker_object_name)    \
  X(dp_tracker_object_pose)    \
  X(dp_tracker_object_cameras) \
  X(dp_tracker_sightings)      \
  X(dp_tracker_demo)           \
  X(dp_calibrate_rig)

namespace dp::vision_module {

// Plain C function pointers: nothing thrown may cross, so each one catches.
struct Services {
  uint32_t struct_size;
  uint32_t version;  // DP_VERSION_NUMBER of the core
  dp_status (*fail)(dp_status status, const char *message);
  void (*log)(int32_t level, const char *message);
  uint64_t (*input_limit)(int32_t kind);  // 0 for an unknown kind
  dp_status (*set_input_limit)(int32_t kind, uint64_t max_bytes);
  // The record of live handles (capi/handle_registry.hpp): a tracker or demonstration
  // the module makes is recorded in the core's, where every other entry point checks it.
  int32_t (*register_handle)(const void *handle, int32_t kind);    // DP_OK or OUT_OF_MEMORY
  int32_t (*unregister_handle)(const void *handle, int32_t kind);  // 1 if it was live
  int32_t (*live_handle_kind)(const void *handle);
};

struct Table {
  uint32_t struct_size;
  uint32_t version;  // DP_VERSION_NUMBER of the module
#define DP_VISION_FIELD(name) decltype(&::name) name;
  DP_VISION_FUNCTIONS(DP_VISION_FIELD)
#undef DP_VISION_FIELD
};

// The module's only export: its table (never NULL) once services are recorded.
using Getter = const Table *(*)(const Services *services);
constexpr const char *kVisionGetter = "demoplan_vision_module";

}  // namespace dp::vision_module
