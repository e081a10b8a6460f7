#include "core/xml_depth.hpp"

#include <algorithm>

#include "core/error.hpp"

namespace dp {
namespace {

// Position just past `close` from `from`, or the end of the text.
size_t skip_past(const std::string &s, size_t from, const char *close) {
  const size_t at = s.find(close, from);
  return at == std::string::npos ? s.size() : at + std::char_traits<char>::length(close);
}

// Position just past the '>' ending the tag at `from`, '>' inside quotes not counting;
// `self_closing` tells whether it ended with "/>".
size_t tag_end(const std::string &s, size_t from, bool &self_closing) {
  char quote = 0;
  for (size_t i = from; i < s.size(); ++i) {
    const char c = s[i];
    if (quote) {
      if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '>') {
      self_closing = i > from && s[i - 1] == '/';
      return i + 1;
    }
  }
  self_closing = false;
  return s.size();
}

}  // namespace

void require_xml_depth(const std::string &xml, const std::string &source) {
  int depth = 0;
  size_t i = 0;
  while ((i = xml.find('<', i)) != std::string::npos) {
    if (xml.compare(i, 4, "<!--") == 0) {
      i = skip_past(xml, i + 4, "-->");
    } else if (xml.compare(i, 9, "<![CDATA[") == 0) {
      i = skip_past(xml, i + 9, "]]>");
    } else if (xml.compare(i, 2, "<?") == 0) {
      i = skip_past(xml, i + 2, "?>");
    } else if (xml.compare(i, 2, "<!") == 0 || xml.compare(i, 2, "</") == 0) {
      if (xml[i + 1] == '/') depth = std::max(0, depth - 1);
      bool ignored = false;
      i = tag_end(xml, i + 2, ignored);
    } else {
      bool self_closing = false;
      const size_t end = tag_end(xml, i + 1, self_closing);
      if (!self_closing && ++depth > max_xml_depth)
        throw Error(DP_ERR_PARSE,
                    source + ": line " +
                        std::to_string(1 + std::count(xml.begin(), xml.begin() + i, '\n')) +
                        ": elements nested deeper than " + std::to_string(max_xml_depth) +
                        " levels");
      i = end;
    }
  }
}

}  // namespace dp
