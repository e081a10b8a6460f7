// Live handles: every handle the library hands out is recorded with its type until it is
// destroyed, and every entry point checks a handle argument against the record before it
// touches it (SQLite's idea of a magic number, kept outside the object so that checking a
// freed handle reads no freed memory). A destroyed, never-created or other-type handle is
// then DP_ERR_INVALID_ARGUMENT with a message instead of undefined behaviour; a freed
// address reused by a new handle of the same type cannot be told apart.
//
// The record is process state: libdemoplan-vision reaches the core's through its
// services (capi/vision_module.hpp), like the last error.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <type_traits>

#include "capi/barrier.hpp"
#include "core/log.hpp"
#include "demoplan.h"

namespace dp::capi {

// The handle types; 0 is "not a live handle".
enum HandleKind : int32_t {
  kNoHandle = 0,
  kDemoHandle,
  kRankingHandle,
  kMeshHandle,
  kSceneHandle,
  kPathHandle,
  kRobotHandle,
  kTrajectoryHandle,
  kTrackerHandle,
  kTaskHandle,
  kTaskResultHandle,
};

// "dp_demo", ...; "no handle" for kNoHandle.
const char *handle_type_name(int32_t kind);

// The record (handle_registry.cpp; in the vision module, calls into the core's).
void register_handle(const void *handle, int32_t kind);
// Removes the record; false when `handle` was not live as `kind` (then nothing changes).
bool unregister_handle(const void *handle, int32_t kind);
// The kind `handle` is live as, kNoHandle if none.
int32_t live_handle_kind(const void *handle);

template <class T>
struct HandleTraits : std::integral_constant<int32_t, kNoHandle> {};
#define DP_HANDLE_KIND(type, kind) \
  template <>                      \
  struct HandleTraits<type> : std::integral_constant<int32_t, kind> {};
DP_HANDLE_KIND(dp_demo, kDemoHandle)
DP_HANDLE_KIND(dp_ranking, kRankingHandle)
DP_HANDLE_KIND(dp_mesh, kMeshHandle)
DP_HANDLE_KIND(dp_scene, kSceneHandle)
DP_HANDLE_KIND(dp_path, kPathHandle)
DP_HANDLE_KIND(dp_robot, kRobotHandle)
DP_HANDLE_KIND(dp_trajectory, kTrajectoryHandle)
DP_HANDLE_KIND(dp_tracker, kTrackerHandle)
DP_HANDLE_KIND(dp_task, kTaskHandle)
DP_HANDLE_KIND(dp_task_result, kTaskResultHandle)
#undef DP_HANDLE_KIND

template <class T>
constexpr bool is_handle_v = HandleTraits<std::remove_cv_t<T>>::value != kNoHandle;

template <class T>
constexpr int32_t handle_kind_v = HandleTraits<std::remove_cv_t<T>>::value;

// Why `handle` (named `name` in messages) is not a live T: "" when it is.
std::string handle_problem(const void *handle, int32_t kind, const char *name);

// The entry check of a handle argument: NULL_POINTER for NULL, INVALID_ARGUMENT naming
// what it is instead (destroyed or never created, or a live handle of another type).
// Chosen over barrier.hpp's require_ptr(const void *) for every handle type.
template <class T, std::enable_if_t<is_handle_v<T>, int> = 0>
void require_ptr(const T *handle, const char *name) {
  if (!handle) throw Error(DP_ERR_NULL_POINTER, std::string(name) + " is NULL");
  if (live_handle_kind(handle) != handle_kind_v<T>)
    throw Error(DP_ERR_INVALID_ARGUMENT, handle_problem(handle, handle_kind_v<T>, name));
}

// For getters that return a value, not a status: true when `handle` is a live T; else
// records why for dp_last_error (the getter then returns its documented NULL answer).
template <class T, std::enable_if_t<is_handle_v<T>, int> = 0>
bool live(const T *handle, const char *function) noexcept {
  if (handle && live_handle_kind(handle) == handle_kind_v<T>) return true;
  try {
    fail(handle ? DP_ERR_INVALID_ARGUMENT : DP_ERR_NULL_POINTER,
         std::string(function) + ": " +
             (handle ? handle_problem(handle, handle_kind_v<T>, "the handle")
                     : std::string("the handle is NULL")));
  } catch (...) {
  }
  return false;
}

// Hands a new handle out: records it and releases ownership to the caller.
template <class T>
T *hand_out(std::unique_ptr<T> handle) {
  register_handle(handle.get(), handle_kind_v<T>);
  return handle.release();
}

// dp_*_destroy: deletes a live T; NULL is ignored, and so is anything else (a second
// destroy, a foreign pointer), with a warning in the log, instead of freeing it again.
template <class T>
void destroy_handle(T *handle, const char *function) noexcept {
  if (!handle) return;
  if (unregister_handle(handle, handle_kind_v<T>)) {
    delete handle;
    return;
  }
  try {
    log(DP_LOG_WARNING, std::string(function) +
                            ": ignored: " + handle_problem(handle, handle_kind_v<T>, "the handle"));
  } catch (...) {
  }
}

}  // namespace dp::capi
