#include "core/worker.hpp"

namespace dp {

namespace {

// The live workers. Its destructor (at exit, or when the library is unloaded) waits for
// them.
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

}  // namespace

namespace detail {

[[noreturn]] void worker_stopped(dp_status s, const std::string &while_doing) {
  throw Error(s, std::string(s == DP_ERR_CANCELLED ? "cancelled by should_stop"
                                                   : "the time limit ran out") +
                     " while " + while_doing);
}

void enter_worker(CallLimits &limits) {
  Workers &w = workers();
  std::unique_lock<std::mutex> lock(w.mutex);
  while (w.running >= kMaxWorkers) {
    w.changed.wait_for(lock, kWorkerPoll);
    lock.unlock();
    if (const dp_status s = limits.poll(); s != DP_OK)
      worker_stopped(s, "waiting for earlier abandoned work to end");
    lock.lock();
  }
  ++w.running;
}

void leave_worker() {
  Workers &w = workers();
  std::lock_guard<std::mutex> lock(w.mutex);
  --w.running;
  w.changed.notify_all();
}

}  // namespace detail

size_t workers_running() {
  Workers &w = workers();
  std::lock_guard<std::mutex> lock(w.mutex);
  return w.running;
}

void wait_for_workers() {
  Workers &w = workers();
  std::unique_lock<std::mutex> lock(w.mutex);
  w.changed.wait(lock, [&w] { return w.running == 0; });
}

}  // namespace dp
