// Throwing polls of a call's limits (core/deadline.hpp) for loops of the core that run
// under a C call's time_limit_s / should_stop: TIMEOUT or CANCELLED naming what was being
// done. A null CallLimits means no limit (internal callers, tests).
#pragma once

#include <cstddef>
#include <string>

#include "core/deadline.hpp"
#include "core/error.hpp"

namespace dp {

inline void stop_if(CallLimits *limits, const char *doing) {
  if (!limits) return;
  const dp_status s = limits->poll();
  if (s == DP_OK) return;
  throw Error(s, std::string(s == DP_ERR_CANCELLED ? "cancelled by should_stop"
                                                   : "the time limit ran out") +
                     " while " + doing);
}

// Every 1024th i: for loops whose step costs at most about a microsecond.
inline void stop_every(CallLimits *limits, std::size_t i, const char *doing) {
  if ((i & 1023) == 0) stop_if(limits, doing);
}

}  // namespace dp
