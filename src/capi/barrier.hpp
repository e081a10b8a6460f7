// The exception barrier: every C entry point runs its body through guard(), which
// converts dp::Error, std::bad_alloc and anything else into a status code and the
// thread's last-error message. Nothing thrown inside ever crosses the C ABI.
#pragma once

#include <cstring>
#include <string>

#include "core/error.hpp"
#include "demoplan.h"

namespace dp::capi {

// Records a failure for dp_last_error() on this thread and returns status.
dp_status fail(dp_status status, const std::string &message);

template <class Body>
dp_status guard(const char *function, Body &&body) noexcept {
  try {
    body();
    return DP_OK;
  } catch (const Error &e) {
    return fail(e.status(), std::string(function) + ": " + e.what());
  } catch (const std::bad_alloc &) {
    return fail(DP_ERR_OUT_OF_MEMORY, std::string(function) + ": out of memory");
  } catch (const std::exception &e) {
    return fail(DP_ERR_INTERNAL, std::string(function) + ": internal error: " + e.what());
  } catch (...) {
    return fail(DP_ERR_INTERNAL, std::string(function) + ": internal error (unknown exception)");
  }
}

// Throws NULL_POINTER naming the parameter when p is NULL.
inline void require_ptr(const void *p, const char *name) {
  if (!p) throw Error(DP_ERR_NULL_POINTER, std::string(name) + " is NULL");
}

// Checks def->struct_size: it must be at least `minimum` (the first published size)
// and at most the size this library knows. Returns the size to copy.
size_t check_struct_size(uint32_t struct_size, size_t minimum, size_t known, const char *name);

// Copies a caller's def (possibly from an older, shorter header) over a default-filled
// one. Fields beyond the caller's struct_size keep their defaults.
template <class Def>
Def read_def(const Def *user, void (*init)(Def *), size_t minimum, const char *name) {
  Def def;
  init(&def);
  if (user) {
    const size_t n = check_struct_size(user->struct_size, minimum, sizeof(Def), name);
    std::memcpy(static_cast<void *>(&def), user, n);
    def.struct_size = sizeof(Def);
  }
  return def;
}

// Buffer protocol of the header: *count = available; NULL out asks for the size.
// Returns true when the caller's buffer should be filled.
bool buffer_ready(const void *out, size_t capacity, size_t available, size_t *count,
                  const char *what);

}  // namespace dp::capi

// The overloads of require_ptr for handles (and the rest of the handle check): with the
// generic one above, so that no entry point can check a handle as a mere pointer.
#include "capi/handle_registry.hpp"  // IWYU pragma: export
