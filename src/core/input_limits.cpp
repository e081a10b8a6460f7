#include "core/input_limits.hpp"

#include <atomic>

#include "core/error.hpp"

namespace dp {
namespace {

constexpr int32_t first_kind = DP_INPUT_CSV, last_kind = DP_INPUT_IMAGE;
constexpr std::uint64_t defaults[] = {DP_MAX_CSV_BYTES,         DP_MAX_JSON_BYTES,
                                      DP_MAX_XML_BYTES,         DP_MAX_MESH_BYTES,
                                      DP_MAX_CALIBRATION_BYTES, DP_MAX_IMAGE_BYTES};
static_assert(sizeof defaults / sizeof defaults[0] == last_kind - first_kind + 1,
              "one default per kind");

// 0 means "the default", so zero-initialised statics need no constructor order.
std::atomic<std::uint64_t> caps[last_kind - first_kind + 1];

size_t slot(int32_t kind) {
  require(kind >= first_kind && kind <= last_kind, DP_ERR_UNKNOWN_NAME,
          "input kind " + std::to_string(kind) + " is not one of DP_INPUT_CSV .. DP_INPUT_IMAGE");
  return static_cast<size_t>(kind - first_kind);
}

}  // namespace

std::uint64_t input_limit(int32_t kind) {
  const size_t i = slot(kind);
  const std::uint64_t v = caps[i].load(std::memory_order_relaxed);
  return v ? v : defaults[i];
}

void set_input_limit(int32_t kind, std::uint64_t max_bytes) {
  caps[slot(kind)].store(max_bytes, std::memory_order_relaxed);
}

}  // namespace dp
