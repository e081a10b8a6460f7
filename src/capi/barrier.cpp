#include "capi/barrier.hpp"

namespace dp::capi {

size_t check_struct_size(uint32_t struct_size, size_t minimum, size_t known, const char *name) {
  if (struct_size < minimum || struct_size > known)
    throw Error(DP_ERR_BAD_STRUCT_SIZE,
                std::string(name) + "->struct_size is " + std::to_string(struct_size) +
                    "; this library accepts " + std::to_string(minimum) + ".." +
                    std::to_string(known) + " (call the matching *_def_init first)");
  return struct_size;
}

bool buffer_ready(const void *out, size_t capacity, size_t available, size_t *count,
                  const char *what) {
  require_ptr(count, "count");
  *count = available;
  if (!out) return false;
  if (capacity < available)
    throw Error(DP_ERR_BUFFER_TOO_SMALL, std::string(what) + ": capacity " +
                                             std::to_string(capacity) + " < " +
                                             std::to_string(available) + " needed");
  return true;
}

}  // namespace dp::capi
