#include "core/stop_check.hpp"

#include <utility>

namespace dp {

StopCheck::StopCheck(SteadyClock::time_point deadline, std::function<bool()> should_stop,
                     std::chrono::microseconds poll_interval, std::function<bool()> work_done)
    : deadline_(deadline),
      should_stop_(std::move(should_stop)),
      work_done_(std::move(work_done)),
      poll_interval_(poll_interval),
      owner_(std::this_thread::get_id()),
      last_poll_(SteadyClock::now() - poll_interval) {}  // the first call polls

bool StopCheck::operator()() const {
  if (cancelled_.load(std::memory_order_relaxed)) return true;
  const SteadyClock::time_point now = SteadyClock::now();
  if (should_stop_ && std::this_thread::get_id() == owner_ && now - last_poll_ >= poll_interval_) {
    last_poll_ = now;
    if (should_stop_()) {
      cancelled_.store(true, std::memory_order_relaxed);
      return true;
    }
  }
  return now >= deadline_ || out_of_work();
}

}  // namespace dp
