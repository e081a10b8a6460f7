// Internal error type: every failure inside the core throws dp::Error with a public
// status code and a message a user can act on. The C facade (src/capi) is the only
// place that catches it and turns it into a dp_status plus dp_last_error().
#pragma once

#include <stdexcept>
#include <string>

#include "demoplan.h"

namespace dp {

class Error : public std::runtime_error {
 public:
  Error(dp_status status, const std::string &message)
      : std::runtime_error(message), status_(status) {}
  dp_status status() const noexcept { return status_; }

 private:
  dp_status status_;
};

// Throws Error(status, message) when cond is false. Keeps checks on one line.
inline void require(bool cond, dp_status status, const std::string &message) {
  if (!cond) throw Error(status, message);
}

}  // namespace dp
