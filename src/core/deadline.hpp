// Seconds from the API to steady-clock deadlines, without overflow. chrono's conversion
// of a double number of seconds to the clock's int64 nanoseconds is undefined past about
// 292 years (9.2e9 s), and start + limit can overflow before that; an integrator passes
// 1e300, DBL_MAX or +inf to mean "no limit". Every time limit goes through here.
#pragma once

#include <chrono>
#include <cmath>
#include <functional>
#include <utility>

#include "demoplan.h"

namespace dp {

using SteadyClock = std::chrono::steady_clock;

// Time limits at or above this (about 31.7 years, +inf included) mean "no limit". It
// is small enough that now + it never overflows the clock (uptime below 260 years).
constexpr double kNoTimeLimitSeconds = 1e9;

// s capped to kNoTimeLimitSeconds (+inf included); NaN and s <= 0 give 0. For code
// that converts seconds to durations itself.
inline double cap_seconds(double s) {
  if (!(s > 0)) return 0.0;
  return s < kNoTimeLimitSeconds ? s : kNoTimeLimitSeconds;
}

// s seconds as a clock duration, saturating as cap_seconds.
inline SteadyClock::duration to_duration(double s) {
  return std::chrono::duration_cast<SteadyClock::duration>(
      std::chrono::duration<double>(cap_seconds(s)));
}

// start + s; time_point::max() for s >= kNoTimeLimitSeconds (no limit); start for NaN
// or s <= 0.
inline SteadyClock::time_point deadline_after(SteadyClock::time_point start, double s) {
  if (cap_seconds(s) >= kNoTimeLimitSeconds) return SteadyClock::time_point::max();
  return start + to_duration(s);
}

// The deadline and should_stop of one call, polled from loops that run before or
// outside the planner (ranking, candidate choice, IK). should_stop runs at most every
// 100 us; the answer latches. One thread (the caller's).
class CallLimits {
 public:
  CallLimits() = default;  // no limit, no cancel
  CallLimits(SteadyClock::time_point deadline, std::function<bool()> should_stop)
      : deadline_(deadline), should_stop_(std::move(should_stop)) {}

  // DP_OK to go on, else DP_ERR_TIMEOUT or DP_ERR_CANCELLED (from then on).
  dp_status poll() {
    if (status_ != DP_OK) return status_;
    const SteadyClock::time_point now = SteadyClock::now();
    if (should_stop_ && now - last_poll_ >= std::chrono::microseconds(100)) {
      last_poll_ = now;
      if (should_stop_()) return status_ = DP_ERR_CANCELLED;
    }
    if (now >= deadline_) status_ = DP_ERR_TIMEOUT;
    return status_;
  }
  dp_status status() const { return status_; }
  SteadyClock::time_point deadline() const { return deadline_; }

 private:
  SteadyClock::time_point deadline_ = SteadyClock::time_point::max();
  std::function<bool()> should_stop_;
  SteadyClock::time_point last_poll_{};  // the clock's epoch: the first poll calls should_stop
  dp_status status_ = DP_OK;
};

}  // namespace dp
