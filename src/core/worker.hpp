// Work that a call's time limit and should_stop must be able to cut short, but that
// contains single third-party calls too long to poll around (OpenCV's contour passes,
// cv::calibrateCamera): it runs on a worker thread, and the calling thread waits for it,
// polling the call's limits (so the user's should_stop only ever runs on the calling
// thread) every half millisecond. When they say stop, the call returns at once; the
// worker is told it was abandoned and ends at the next point where its work asks, having
// touched nothing of the caller's: the work must own copies of everything it reads. At
// most kMaxWorkers workers live at a time; a call that finds them all busy (abandoned
// work still finishing a step) waits for one, under its own limits. The registry of
// workers waits for them at exit, so that none runs library code as it goes away.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <system_error>
#include <thread>

#include "core/deadline.hpp"
#include "core/error.hpp"

namespace dp {

constexpr size_t kMaxWorkers = 8;

// Asked by the work between its steps (thread-safe, cheap): true once the caller stopped
// waiting.
using Abandoned = std::function<bool()>;

namespace detail {
// Counts a worker in, waiting (polling limits) while kMaxWorkers are alive. Throws
// TIMEOUT / CANCELLED.
void enter_worker(CallLimits &limits);
// Counts a worker out.
void leave_worker();
[[noreturn]] void worker_stopped(dp_status status, const std::string &while_doing);
constexpr auto kWorkerPoll = std::chrono::microseconds(500);
}  // namespace detail

// work(abandoned) on a worker thread: its result, or its exception rethrown. Throws
// TIMEOUT / CANCELLED (limits, naming `doing`), OUT_OF_MEMORY (no thread could be
// started). on_poll (may be empty) runs on the calling thread at every poll and once
// after the work is done (e.g. to forward the work's progress to a user callback).
template <class T>
T run_on_worker(std::function<T(const Abandoned &)> work, CallLimits &limits,
                const std::string &doing, const std::function<void()> &on_poll = {}) {
  if (const dp_status s = limits.poll(); s != DP_OK) detail::worker_stopped(s, doing);
  struct Job {
    std::mutex mutex;
    std::condition_variable done_cv;
    bool done = false;
    std::optional<T> result;
    std::exception_ptr error;
    std::atomic<bool> abandoned{false};
  };
  detail::enter_worker(limits);
  auto job = std::make_shared<Job>();
  try {
    std::thread([job, work = std::move(work)]() mutable {
      try {
        T r = work([j = job.get()] { return j->abandoned.load(std::memory_order_relaxed); });
        std::lock_guard<std::mutex> lock(job->mutex);
        job->result.emplace(std::move(r));
      } catch (...) {
        std::lock_guard<std::mutex> lock(job->mutex);
        job->error = std::current_exception();
      }
      work = nullptr;  // the work's copies of its inputs go before the worker is counted out
      {
        std::lock_guard<std::mutex> lock(job->mutex);
        job->done = true;
        job->done_cv.notify_all();
      }
      job.reset();
      detail::leave_worker();
    }).detach();
  } catch (const std::system_error &e) {
    detail::leave_worker();
    throw Error(DP_ERR_OUT_OF_MEMORY, std::string("could not start a worker thread: ") + e.what());
  }
  std::unique_lock<std::mutex> lock(job->mutex);
  while (!job->done) {
    job->done_cv.wait_for(lock, detail::kWorkerPoll);
    if (job->done) break;
    lock.unlock();
    if (on_poll) on_poll();
    if (const dp_status s = limits.poll(); s != DP_OK) {
      job->abandoned.store(true, std::memory_order_relaxed);
      detail::worker_stopped(s, doing + " (the abandoned work ends at its next step)");
    }
    lock.lock();
  }
  lock.unlock();
  if (on_poll) on_poll();
  if (job->error) std::rethrow_exception(job->error);
  return std::move(*job->result);
}

// Workers alive now, finished or not (for tests and benchmarks: abandoned work ends).
size_t workers_running();

// Blocks until no worker is alive.
void wait_for_workers();

}  // namespace dp
