#include "plan/ompl_log.hpp"

#include <ompl/util/Console.h>

#include <mutex>
#include <string>

#include "core/log.hpp"
#include "demoplan.h"

namespace dp::plan {

namespace {

class ForwardToDpLog : public ompl::msg::OutputHandler {
 public:
  void log(const std::string &text, ompl::msg::LogLevel level, const char *, int) override {
    int32_t l = DP_LOG_DEBUG;
    if (level == ompl::msg::LOG_WARN) l = DP_LOG_WARNING;
    if (level >= ompl::msg::LOG_ERROR) l = DP_LOG_ERROR;
    dp::log(l, "OMPL: " + text);
  }
};

}  // namespace

void route_ompl_log_once() {
  static std::once_flag once;
  std::call_once(once, [] {
    static ForwardToDpLog handler;  // lives as long as the process, as OMPL requires
    ompl::msg::useOutputHandler(&handler);
  });
}

}  // namespace dp::plan
