// The record of live handles (capi/handle_registry.hpp). Process state, apart from the
// templates for the same reason as last_error.cpp: libdemoplan-vision defines these
// functions as calls into the core's record and must not link this one.
#include "capi/handle_registry.hpp"

#include <mutex>
#include <shared_mutex>
#include <unordered_map>

namespace dp::capi {
namespace {

// Readers (every entry point) share the lock; only creation and destruction write. Both
// are never destroyed: a handle held by some static object may be destroyed after this
// file's statics would have been, at exit.
std::shared_mutex &record_mutex() {
  static auto *m = new std::shared_mutex;
  return *m;
}

std::unordered_map<const void *, int32_t> &record() {
  static auto *live = new std::unordered_map<const void *, int32_t>;
  return *live;
}

}  // namespace

void register_handle(const void *handle, int32_t kind) {
  std::unique_lock<std::shared_mutex> lock(record_mutex());
  record()[handle] = kind;  // may throw bad_alloc: the caller still owns the handle
}

bool unregister_handle(const void *handle, int32_t kind) {
  std::unique_lock<std::shared_mutex> lock(record_mutex());
  const auto it = record().find(handle);
  if (it == record().end() || it->second != kind) return false;
  record().erase(it);
  return true;
}

int32_t live_handle_kind(const void *handle) {
  std::shared_lock<std::shared_mutex> lock(record_mutex());
  const auto it = record().find(handle);
  return it == record().end() ? kNoHandle : it->second;
}

}  // namespace dp::capi
