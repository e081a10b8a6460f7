// TinyXML (behind urdfdom and our URDF/SRDF passes) parses and frees elements
// recursively, so a 20,000-deep document overflows the stack. The nesting is measured
// here first, with a scan that keeps no stack of its own.
#pragma once

#include <string>

namespace dp {

// URDF and SRDF files nest a handful of levels; 256 leaves room and keeps TinyXML's
// recursion far from any thread's stack limit.
constexpr int max_xml_depth = 256;

// Throws PARSE ("`source`: line L: elements nested deeper than 256 levels") when an
// element opens deeper than max_xml_depth. Comments, CDATA, processing instructions,
// declarations and quoted attribute values are skipped; nothing else is checked.
void require_xml_depth(const std::string &xml, const std::string &source);

}  // namespace dp
