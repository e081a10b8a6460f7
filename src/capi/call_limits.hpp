// The time_limit_s / should_stop / user fields of a def struct as the call's limits
// (core/deadline.hpp): validated once, the clock started at the call.
#pragma once

#include <cmath>
#include <functional>

#include "core/deadline.hpp"
#include "core/error.hpp"
#include "demoplan.h"

namespace dp::capi {

// Throws NOT_FINITE (NaN) or OUT_OF_RANGE (<= 0) naming def->time_limit_s. started: when
// the call's clock started (default: now).
inline CallLimits call_limits(double time_limit_s, dp_should_stop_fn should_stop, void *user,
                              SteadyClock::time_point started = SteadyClock::now()) {
  require(!std::isnan(time_limit_s), DP_ERR_NOT_FINITE, "def->time_limit_s is NaN");
  require(time_limit_s > 0, DP_ERR_OUT_OF_RANGE,
          "def->time_limit_s must be > 0 (s; DP_NO_TIME_LIMIT or +inf: no limit)");
  std::function<bool()> stop;
  if (should_stop) stop = [should_stop, user] { return should_stop(user) != 0; };
  return CallLimits(deadline_after(started, time_limit_s), std::move(stop));
}

// True when a call has a limit or a should_stop, i.e. work that runs long must go to a
// worker it can stop waiting for (core/worker.hpp).
inline bool has_limits(double time_limit_s, dp_should_stop_fn should_stop) {
  return should_stop != nullptr || cap_seconds(time_limit_s) < kNoTimeLimitSeconds;
}

}  // namespace dp::capi
