// C entry point dp_path_load_json: a path file (dp_path_write_json's output) back into
// a dp_path, so that every dp_path_* accessor returns what the writer wrote.
#include "capi/barrier.hpp"
#include "capi/handles_plan.hpp"
#include "io/path_json.hpp"

using dp::capi::guard;
using dp::capi::require_ptr;

extern "C" {

dp_status dp_path_load_json(const char *file, dp_path **out) {
  if (out) *out = nullptr;
  return guard(__func__, [&] {
    require_ptr(out, "out");
    require_ptr(file, "file");
    *out = dp::capi::hand_out(dp::capi::make_path(dp::io::read_path_json(file)));
  });
}

}  // extern "C"
