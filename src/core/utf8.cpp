#include "core/utf8.hpp"

#include <cstdio>

#include "core/error.hpp"

namespace dp {

void require_utf8(const std::string &text, const std::string &source) {
  const auto *s = reinterpret_cast<const unsigned char *>(text.data());
  const size_t n = text.size();
  size_t line = 1;
  for (size_t i = 0; i < n;) {
    const unsigned char b = s[i];
    size_t more = 0;
    bool lead = true;
    unsigned char lo = 0x80, hi = 0xBF;  // the allowed range of the first continuation byte
    if (b < 0x80)
      more = 0;
    else if (b >= 0xC2 && b <= 0xDF)
      more = 1;
    else if (b >= 0xE0 && b <= 0xEF)
      more = 2, lo = b == 0xE0 ? 0xA0 : 0x80, hi = b == 0xED ? 0x9F : 0xBF;
    else if (b >= 0xF0 && b <= 0xF4)
      more = 3, lo = b == 0xF0 ? 0x90 : 0x80, hi = b == 0xF4 ? 0x8F : 0xBF;
    else
      lead = false;  // a continuation byte, or never valid
    bool ok = lead && i + more < n;
    for (size_t k = 1; ok && k <= more; ++k) {
      const unsigned char c = s[i + k];
      ok = k == 1 ? c >= lo && c <= hi : c >= 0x80 && c <= 0xBF;
    }
    if (!ok) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02X", b);
      throw Error(DP_ERR_PARSE, source + ": line " + std::to_string(line) + ": byte " + hex +
                                    " is not UTF-8 (the file must be UTF-8 text)");
    }
    if (b == '\n') ++line;
    i += more + 1;
  }
}

}  // namespace dp
