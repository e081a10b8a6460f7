// The vision module as libdemoplan.so reaches it (capi/vision_module.hpp): loaded on
// the first call that needs it; the outcome, success or failure, is kept for the process.
#pragma once

#include <string>

#include "capi/vision_module.hpp"

namespace dp::vision_module {

// "libdemoplan-vision.so.<major>": the file looked for next to libdemoplan.
std::string module_file_name();

// Loads the module if no call did yet, and sets *table. DP_OK, or DP_ERR_UNSUPPORTED
// (*table NULL) with dp_last_error naming `function`, the file tried and why it failed:
// missing, not loadable (dlerror's text), not the module, another version.
dp_status get(const char *function, const Table **table) noexcept;

}  // namespace dp::vision_module
