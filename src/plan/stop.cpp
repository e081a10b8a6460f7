#include "plan/stop.hpp"

#include <utility>

namespace dp::plan {

StopCheck::StopCheck(Clock::time_point deadline, std::function<bool()> should_stop,
                     std::chrono::microseconds poll_interval, std::function<bool()> work_done)
    : deadline_(deadline),
      should_stop_(std::move(should_stop)),
      work_done_(std::move(work_done)),
      poll_interval_(poll_interval),
      owner_(std::this_thread::get_id()),
      last_poll_(Clock::now() - poll_interval) {}  // the first call polls

bool StopCheck::operator()() const {
  if (cancelled_.load(std::memory_order_relaxed)) return true;
  const Clock::time_point now = Clock::now();
  if (should_stop_ && std::this_thread::get_id() == owner_ && now - last_poll_ >= poll_interval_) {
    last_poll_ = now;
    if (should_stop_()) {
      cancelled_.store(true, std::memory_order_relaxed);
      return true;
    }
  }
  return now >= deadline_ || out_of_work();
}

ompl::base::PlannerTerminationCondition StopCheck::ptc(Clock::time_point until) const {
  return ompl::base::PlannerTerminationCondition(
      [this, until] { return (*this)() || Clock::now() >= until; });
}

}  // namespace dp::plan
