// The calling thread's last error (dp_last_error). Apart from barrier.cpp because it is
// process state: libdemoplan-vision defines fail() as a call into the core's copy
// (capi/vision_module.hpp) and must not link this one.
#include <string>

#include "capi/barrier.hpp"

namespace dp::capi {
namespace {
thread_local std::string last_error;
}

dp_status fail(dp_status status, const std::string &message) {
  try {
    last_error = message;
  } catch (...) {
    // Out of memory while recording the message: keep the status, lose the text.
  }
  return status;
}

const char *last_error_text() { return last_error.c_str(); }
void clear_last_error() { last_error.clear(); }

}  // namespace dp::capi
