// When to stop a planning call: a deadline and an optional user should_stop callback.
// OMPL evaluates termination conditions from helper threads too (PRM checks for a
// solution in a second thread), but a user's callback must only run on the thread that
// called us, so it is polled there only and its answer is latched for everyone else.
#pragma once

#include <atomic>
#include <chrono>
#include <functional>
#include <thread>

#include "core/deadline.hpp"

namespace dp {

class StopCheck {
 public:
  // should_stop may be empty. It is polled at most every `poll_interval` (default
  // 100 microseconds, well under the 1 ms the API promises) on the constructing thread.
  // work_done (optional, thread-safe, cheap) ends the call like the deadline: a budget
  // of work, e.g. collision checks, that makes a call reproducible on any machine.
  StopCheck(SteadyClock::time_point deadline, std::function<bool()> should_stop,
            std::chrono::microseconds poll_interval = std::chrono::microseconds(100),
            std::function<bool()> work_done = {});

  // True once the deadline has passed, the work is done or should_stop returned true.
  // Thread-safe.
  bool operator()() const;

  bool cancelled() const { return cancelled_.load(std::memory_order_relaxed); }
  bool expired() const { return SteadyClock::now() >= deadline_ || out_of_work(); }
  bool out_of_work() const { return work_done_ && work_done_(); }
  SteadyClock::time_point deadline() const { return deadline_; }

 private:
  SteadyClock::time_point deadline_;
  std::function<bool()> should_stop_;
  std::function<bool()> work_done_;
  std::chrono::microseconds poll_interval_;
  std::thread::id owner_;
  mutable SteadyClock::time_point last_poll_;  // owner thread only
  mutable std::atomic<bool> cancelled_{false};
};

}  // namespace dp
