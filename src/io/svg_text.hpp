// Text pieces of an SVG document: XML escaping and locale-independent number formatting,
// so the same plot data always gives the same bytes (std::to_chars, never printf with
// the caller's locale).
#pragma once

#include <string>
#include <string_view>

namespace dp::svg {

// Text or an attribute value made safe for XML 1.0: & < > " ' as entities; control
// bytes other than tab and newline (which XML forbids) as U+FFFD; a byte that is not
// part of valid UTF-8 as U+FFFD too, so the document always parses.
std::string escape(std::string_view text);

// v with at most `decimals` digits after the point, trailing zeros dropped, "-0" as "0"
// (a coordinate: 2 decimals are 0.01 px). v must be finite.
std::string num(double v, int decimals = 2);

}  // namespace dp::svg
