// The XML nesting check that runs before TinyXML (core/xml_depth.hpp).
#include "core/xml_depth.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"

namespace {

std::string nested(int depth, const std::string &inner = "") {
  std::string s;
  for (int i = 0; i < depth; ++i) s += "<a x='1'>";
  s += inner;
  for (int i = 0; i < depth; ++i) s += "</a>";
  return s;
}

TEST(XmlDepth, TheLimitItselfIsAcceptedOneMoreIsNot) {
  EXPECT_NO_THROW(dp::require_xml_depth(nested(dp::max_xml_depth), "f"));
  try {
    dp::require_xml_depth("<?xml version='1.0'?>\n" + nested(dp::max_xml_depth + 1), "f.urdf");
    ADD_FAILURE() << "accepted";
  } catch (const dp::Error &e) {
    EXPECT_EQ(e.status(), DP_ERR_PARSE);
    EXPECT_STREQ(e.what(), "f.urdf: line 2: elements nested deeper than 256 levels");
  }
}

TEST(XmlDepth, SiblingsSelfClosingTagsCommentsAndQuotesDoNotNest) {
  std::string flat = "<robot>";
  for (int i = 0; i < 1000; ++i)
    flat += "<link name='a>b'/><!-- <x> --><![CDATA[<y>]]><?pi <z>?><c></c>";
  flat += "</robot>";
  EXPECT_NO_THROW(dp::require_xml_depth(flat, "f"));
}

}  // namespace
