// Progress counted by work on a worker thread (core/worker.hpp) and handed to the
// caller's dp_frame_progress_fn on the calling thread, as run_on_worker's on_poll: every
// count once and in order, as without a worker (in bursts: the worker may have gone
// several steps since the last poll).
#pragma once

#include <atomic>
#include <functional>
#include <memory>

#include "demoplan.h"

namespace dp::capi {

class ProgressRelay {
 public:
  ProgressRelay(dp_frame_progress_fn progress, void *user, long total)
      : progress_(progress), user_(user), counts_(std::make_shared<Counts>(total)) {}

  // For the work: records its counts. Keeps the counts alive on its own, so an abandoned
  // worker may go on reporting after the call has returned.
  std::function<void(long, long)> recorder() const {
    return [counts = counts_](long done, long total) {
      counts->total.store(total);
      counts->done.store(done);
    };
  }

  // On the calling thread: the counts recorded since the last call.
  void forward() {
    const long done = counts_->done.load();
    while (progress_ && reported_ < done) progress_(++reported_, counts_->total.load(), user_);
  }

 private:
  struct Counts {
    explicit Counts(long t) : total(t) {}
    std::atomic<long> done{0}, total;
  };
  dp_frame_progress_fn progress_;
  void *user_;
  std::shared_ptr<Counts> counts_;
  long reported_ = 0;
};

}  // namespace dp::capi
