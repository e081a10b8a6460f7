// The input limits as text for the isolated loader's helpers (core/input_limits.hpp).
// Apart from input_limits.cpp, which holds the process's caps: libdemoplan-vision reads
// the core's caps through its services (capi/vision_module.hpp) and links only this.
#include <cstdlib>

#include "core/input_limits.hpp"

namespace dp {
namespace {
constexpr int32_t first_kind = DP_INPUT_CSV, last_kind = DP_INPUT_IMAGE;
}  // namespace

std::string encode_input_limits() {
  std::string s;
  for (int32_t k = first_kind; k <= last_kind; ++k)
    s += (s.empty() ? "" : ",") + std::to_string(input_limit(k));
  return s;
}

void apply_input_limits(const std::string &text) {
  const char *p = text.c_str();
  for (int32_t k = first_kind; k <= last_kind && *p; ++k) {
    char *end = nullptr;
    const unsigned long long v = std::strtoull(p, &end, 10);
    if (end == p || (*end != ',' && *end != '\0')) return;
    set_input_limit(k, v);
    p = *end ? end + 1 : end;
  }
}

}  // namespace dp
