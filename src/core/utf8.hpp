// TinyXML (our URDF/SRDF passes, urdfdom) trusts UTF-8 lead bytes: a name holding 0xF8
// makes it copy past the end of the text (a heap over-read found by fuzz_urdf). The text
// is checked here first.
#pragma once

#include <string>

namespace dp {

// Throws PARSE ("`source`: line L: byte 0xNN is not UTF-8") unless `text` is well-formed
// UTF-8 (no overlong forms, surrogates, code points above U+10FFFF or cut sequences).
void require_utf8(const std::string &text, const std::string &source);

}  // namespace dp
