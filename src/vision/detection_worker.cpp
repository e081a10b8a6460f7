#include "vision/detection_worker.hpp"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <memory>
#include <mutex>
#include <system_error>
#include <thread>

#include "core/error.hpp"

namespace dp::vision {

namespace {

constexpr auto kPollInterval = std::chrono::microseconds(500);

// The live workers. Its destructor (at exit, or when the library is unloaded) waits for
// them, so that none is still running library code when that goes away.
struct Workers {
  std::mutex mutex;
  std::condition_variable changed;
  size_t running = 0;
  ~Workers() {
    std::unique_lock<std::mutex> lock(mutex);
    changed.wait(lock, [this] { return running == 0; });
  }
};

Workers &workers() {
  static Workers w;
  return w;
}

struct Job {
  std::mutex mutex;
  std::condition_variable done_cv;
  bool done = false;
  std::vector<MarkerDetection> result;
  std::exception_ptr error;
  std::atomic<bool> abandoned{false};
};

[[noreturn]] void stopped(dp_status s, const char *waiting_for) {
  throw Error(s, std::string(s == DP_ERR_CANCELLED ? "cancelled by should_stop" : "the time limit ran out") +
                     " while " + waiting_for);
}

}  // namespace

std::vector<MarkerDetection> detect_on_worker(DetectionWork work, CallLimits &limits) {
  if (const dp_status s = limits.poll(); s != DP_OK) stopped(s, "detecting markers");
  Workers &w = workers();
  {
    std::unique_lock<std::mutex> lock(w.mutex);
    while (w.running >= kMaxDetectionWorkers) {
      w.changed.wait_for(lock, kPollInterval);
      lock.unlock();
      if (const dp_status s = limits.poll(); s != DP_OK)
        stopped(s, "waiting for earlier abandoned marker detections to end");
      lock.lock();
    }
    ++w.running;
  }
  auto job = std::make_shared<Job>();
  try {
    std::thread([job, work = std::move(work), &w]() mutable {
      try {
        std::vector<MarkerDetection> r = work([j = job.get()] { return j->abandoned.load(std::memory_order_relaxed); });
        std::lock_guard<std::mutex> lock(job->mutex);
        job->result = std::move(r);
      } catch (...) {
        std::lock_guard<std::mutex> lock(job->mutex);
        job->error = std::current_exception();
      }
      work = nullptr;  // its copies of the image and dictionary go before the count does
      {
        std::lock_guard<std::mutex> lock(job->mutex);
        job->done = true;
        job->done_cv.notify_all();
      }
      job.reset();
      std::lock_guard<std::mutex> lock(w.mutex);
      --w.running;
      w.changed.notify_all();
    }).detach();
  } catch (const std::system_error &e) {
    std::lock_guard<std::mutex> lock(w.mutex);
    --w.running;
    w.changed.notify_all();
    throw Error(DP_ERR_OUT_OF_MEMORY, std::string("could not start a marker detection thread: ") + e.what());
  }
  std::unique_lock<std::mutex> lock(job->mutex);
  while (!job->done) {
    job->done_cv.wait_for(lock, kPollInterval);
    if (job->done) break;
    lock.unlock();
    if (const dp_status s = limits.poll(); s != DP_OK) {
      job->abandoned.store(true, std::memory_order_relaxed);
      stopped(s, "detecting markers (the abandoned detection ends at its next step)");
    }
    lock.lock();
  }
  if (job->error) std::rethrow_exception(job->error);
  return std::move(job->result);
}

size_t detection_workers_running() {
  Workers &w = workers();
  std::lock_guard<std::mutex> lock(w.mutex);
  return w.running;
}

void wait_for_detection_workers() {
  Workers &w = workers();
  std::unique_lock<std::mutex> lock(w.mutex);
  w.changed.wait(lock, [&w] { return w.running == 0; });
}

}  // namespace dp::vision
