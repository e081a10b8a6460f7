#include "core/log.hpp"

#include <mutex>

namespace dp {
namespace {
struct Sink {
  dp_log_fn fn = nullptr;
  void *user = nullptr;
  int32_t min_level = DP_LOG_WARNING;
};
std::mutex sink_mutex;
Sink sink;
}  // namespace

void set_log_sink(dp_log_fn fn, void *user, int32_t min_level) {
  std::lock_guard<std::mutex> lock(sink_mutex);
  sink = Sink{fn, user, min_level};
}

void log(int32_t level, const std::string &message) {
  Sink s;
  {
    std::lock_guard<std::mutex> lock(sink_mutex);
    s = sink;
  }
  // Called outside the lock so a sink may itself call into demoplan.
  if (s.fn && level >= s.min_level) s.fn(level, message.c_str(), s.user);
}

}  // namespace dp
