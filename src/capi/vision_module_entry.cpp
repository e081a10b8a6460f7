// libdemoplan-vision's side of capi/vision_module.hpp: its one export, and the process
// state functions that the rest of its code calls, defined here as calls into the core
// (so that a vision call's error reaches the caller's dp_last_error, its messages the
// log sink, dp_set_input_limit its file reads, and the handles it makes the core's record
// of live handles). Linked into the module only.
#include <new>
#include <string>

#include "capi/barrier.hpp"
#include "capi/vision_module.hpp"
#include "core/input_limits.hpp"
#include "core/log.hpp"

namespace vm = dp::vision_module;

namespace {
// Set by the getter, which the core calls once before it calls anything of the table.
const vm::Services *services = nullptr;
}  // namespace

namespace dp::capi {
dp_status fail(dp_status status, const std::string &message) {
  return services->fail(status, message.c_str());
}

void register_handle(const void *handle, int32_t kind) {
  if (services->register_handle(handle, kind) != DP_OK) throw std::bad_alloc();
}
bool unregister_handle(const void *handle, int32_t kind) {
  return services->unregister_handle(handle, kind) != 0;
}
int32_t live_handle_kind(const void *handle) { return services->live_handle_kind(handle); }
}  // namespace dp::capi

namespace dp {

void log(int32_t level, const std::string &message) { services->log(level, message.c_str()); }

std::uint64_t input_limit(int32_t kind) {
  const std::uint64_t v = services->input_limit(kind);
  require(v != 0, DP_ERR_UNKNOWN_NAME,
          "input kind " + std::to_string(kind) + " is not one of DP_INPUT_CSV .. DP_INPUT_IMAGE");
  return v;
}

void set_input_limit(int32_t kind, std::uint64_t max_bytes) {
  const dp_status s = services->set_input_limit(kind, max_bytes);
  require(s == DP_OK, s, "input kind " + std::to_string(kind) + ": the limit could not be set");
}

}  // namespace dp

extern "C" __attribute__((visibility("default"))) const vm::Table *demoplan_vision_module(
    const vm::Services *core) {
  static const vm::Table table = {sizeof(vm::Table), DP_VERSION_NUMBER,
#define DP_VISION_ENTRY(name) &::name,
                                  DP_VISION_FUNCTIONS(DP_VISION_ENTRY)
#undef DP_VISION_ENTRY
  };
  // A core of another version gets the table only to read its version, and refuses it.
  if (core && core->struct_size == sizeof(vm::Services) && core->version == DP_VERSION_NUMBER)
    services = core;
  return &table;
}
