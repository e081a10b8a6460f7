// libdemoplan.so's side of capi/vision_module.hpp: finds and loads libdemoplan-vision
// once, on the first vision call, and hands it the core's process state. Linked into the
// shared library only (the static library contains the vision stage itself).
#include "capi/vision_loader.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "capi/barrier.hpp"
#include "core/input_limits.hpp"
#include "core/log.hpp"

namespace dp::vision_module {
namespace {

// The services: plain functions that never throw across the module boundary.
dp_status service_fail(dp_status status, const char *message) noexcept {
  try {
    return dp::capi::fail(status, message ? message : "");
  } catch (...) {
    return status;
  }
}

void service_log(int32_t level, const char *message) noexcept {
  try {
    dp::log(level, message ? message : "");
  } catch (...) {
  }
}

uint64_t service_input_limit(int32_t kind) noexcept {
  try {
    return dp::input_limit(kind);
  } catch (...) {
    return 0;
  }
}

dp_status service_set_input_limit(int32_t kind, uint64_t max_bytes) noexcept {
  try {
    dp::set_input_limit(kind, max_bytes);
    return DP_OK;
  } catch (const Error &e) {
    return e.status();
  } catch (...) {
    return DP_ERR_INTERNAL;
  }
}

int32_t service_register_handle(const void *handle, int32_t kind) noexcept {
  try {
    dp::capi::register_handle(handle, kind);
    return DP_OK;
  } catch (...) {
    return DP_ERR_OUT_OF_MEMORY;
  }
}

int32_t service_unregister_handle(const void *handle, int32_t kind) noexcept {
  return dp::capi::unregister_handle(handle, kind) ? 1 : 0;
}

int32_t service_live_handle_kind(const void *handle) noexcept {
  return dp::capi::live_handle_kind(handle);
}

const Services services = {sizeof(Services),
                           DP_VERSION_NUMBER,
                           service_fail,
                           service_log,
                           service_input_limit,
                           service_set_input_limit,
                           service_register_handle,
                           service_unregister_handle,
                           service_live_handle_kind};

// $DEMOPLAN_VISION_MODULE when set (the only place tried), else the file next to this
// library, as installed and as in the build tree.
std::string module_path() {
  if (const char *e = std::getenv("DEMOPLAN_VISION_MODULE"); e && *e) return e;
  Dl_info info{};
  if (dladdr(reinterpret_cast<void *>(&module_path), &info) == 0 || !info.dli_fname)
    return module_file_name();
  std::error_code ec;
  std::filesystem::path self = std::filesystem::canonical(info.dli_fname, ec);
  if (ec) self = info.dli_fname;
  return (self.parent_path() / module_file_name()).string();
}

struct Loaded {
  const Table *table = nullptr;
  std::string error;  // why table is NULL
};

Loaded load() {
  Loaded r;
  const std::string path = module_path();
  // RTLD_LOCAL: OpenCV's symbols stay out of the process's global scope. The handle is
  // never closed: trackers and demonstrations that the module made run its code.
  void *handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char *why = dlerror();
    r.error = "cannot load " + path + ": " + (why ? why : "unknown dlopen error");
    return r;
  }
  const auto getter = reinterpret_cast<Getter>(dlsym(handle, kVisionGetter));
  if (!getter) {
    r.error = path + " is not demoplan's vision module (it has no " + kVisionGetter + ")";
    return r;
  }
  const Table *table = getter(&services);
  if (!table || table->struct_size != sizeof(Table) || table->version != DP_VERSION_NUMBER) {
    r.error = path + " is the vision module of another demoplan version (" +
              (table ? std::to_string(table->version) : std::string("none")) +
              "; this library is " + std::to_string(DP_VERSION_NUMBER) + ")";
    return r;
  }
  r.table = table;
  return r;
}

}  // namespace

std::string module_file_name() {
  return "libdemoplan-vision.so." + std::to_string(DP_VERSION_MAJOR);
}

dp_status get(const char *function, const Table **table) noexcept {
  *table = nullptr;
  try {
    static const Loaded loaded = load();  // once per process, thread-safe
    *table = loaded.table;
    if (loaded.table) return DP_OK;
    return dp::capi::fail(DP_ERR_UNSUPPORTED,
                          std::string(function) +
                              ": the vision module is not available: " + loaded.error +
                              " (it is installed next to libdemoplan; DEMOPLAN_VISION_MODULE "
                              "names another file)");
  } catch (...) {
    return dp::capi::fail(DP_ERR_OUT_OF_MEMORY,
                          std::string(function) + ": out of memory loading the vision module");
  }
}

}  // namespace dp::vision_module
