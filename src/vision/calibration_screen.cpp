// What OpenCV's FileStorage mishandles, rejected before it sees the text: the isolated
// loader would contain the damage, but these features are never in a calibration or
// dictionary file that OpenCV or demoplan writes, so the user gets a precise message at
// once instead of a crash report or a time limit.
#include <cctype>

#include "core/error.hpp"
#include "vision/calibration_import.hpp"

namespace dp::vision {
namespace {

bool anchor_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
}

// A YAML anchor (&name) or alias (*name) begins a node: after a blank, ':', '-', '[',
// '{', ',' or at the start of a line, outside quotes and comments.
void screen_yaml_aliases(const std::string &t, const std::string &where) {
  int line = 1;
  char quote = 0;
  bool comment = false;
  char prev = '\n';
  for (size_t i = 0; i < t.size(); prev = t[i], ++i) {
    const char c = t[i];
    if (c == '\n') {
      ++line;
      quote = 0;
      comment = false;
      continue;
    }
    if (comment) continue;
    if (quote) {
      if (c == quote) quote = 0;
      continue;
    }
    const bool node_start = std::isspace(static_cast<unsigned char>(prev)) || prev == ':' ||
                            prev == '-' || prev == '[' || prev == '{' || prev == ',';
    if (c == '#' && std::isspace(static_cast<unsigned char>(prev)))
      comment = true;
    else if ((c == '"' || c == '\'') && node_start)
      quote = c;
    else if ((c == '&' || c == '*') && node_start && i + 1 < t.size() && anchor_char(t[i + 1]))
      throw Error(DP_ERR_PARSE, where + ": line " + std::to_string(line) + ": a YAML " +
                                    (c == '&' ? "anchor" : "alias") + " ('" +
                                    excerpt(t.substr(i, 16)) +
                                    "...'); calibration files hold plain values only");
  }
}

}  // namespace

void screen_filestorage_text(const std::string &text, const std::string &where) {
  const size_t nul = text.find('\0');
  require(nul == std::string::npos, DP_ERR_PARSE,
          where + ": contains a NUL byte at offset " + std::to_string(nul) + " (not a text file)");
  const size_t b64 = text.find("$base64$");
  require(b64 == std::string::npos, DP_ERR_PARSE,
          where + ": a base64 block ('$base64$' at offset " + std::to_string(b64) +
              "); write the matrices as plain numbers");
  const size_t first = text.find_first_not_of(" \t\r\n");
  const bool xml_or_json = first != std::string::npos && (text[first] == '<' || text[first] == '{');
  if (!xml_or_json) screen_yaml_aliases(text, where);
}

}  // namespace dp::vision
