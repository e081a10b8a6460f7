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

// User data quoted in a message: at most max_bytes of it, control bytes (NUL included,
// which would end the C string) as \xNN, and the full length when cut. An 8 MB cell
// or key must not travel whole into dp_last_error().
inline std::string excerpt(const std::string &s, std::size_t max_bytes = 80) {
  static const char hex[] = "0123456789abcdef";
  std::string out;
  const std::size_t n = s.size() < max_bytes ? s.size() : max_bytes;
  for (std::size_t i = 0; i < n; ++i) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c < 0x20 || c == 0x7f) {
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 15];
    } else {
      out += static_cast<char>(c);
    }
  }
  if (n < s.size()) out += "... (" + std::to_string(s.size()) + " bytes)";
  return out;
}

}  // namespace dp
