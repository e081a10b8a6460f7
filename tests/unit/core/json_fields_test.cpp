// parse_json (issue 16): a number beyond the range of a double is DP_ERR_PARSE naming
// its field, and syntax errors quote only a short excerpt of the input.
#include "core/json_fields.hpp"

#include <gtest/gtest.h>

#include <string>

#include "core/error.hpp"

namespace {

std::string parse_error(const std::string &text, dp_status expected = DP_ERR_PARSE) {
  try {
    dp::json_fields::parse_json(text);
  } catch (const dp::Error &e) {
    EXPECT_EQ(e.status(), expected) << e.what();
    return e.what();
  }
  ADD_FAILURE() << "no error for " << text.substr(0, 80);
  return "";
}

TEST(ParseJson, OverflowNamesTheField) {
  std::string m =
      parse_error(R"({"cameras": [{"a": 1}, {"world_T_camera": {"xyz": [0, 1e400, 0]}}]})");
  EXPECT_NE(
      m.find("cameras[1].world_T_camera.xyz[1]: the number 1e400 is beyond the range of a double"),
      std::string::npos)
      << m;
  m = parse_error(R"({"side": -1e999})");
  EXPECT_NE(m.find("side: the number -1e999"), std::string::npos) << m;
  m = parse_error("1e400");
  EXPECT_NE(m.find("the document"), std::string::npos) << m;
}

TEST(ParseJson, ValidDocumentsAndSmallNumbers) {
  const auto j = dp::json_fields::parse_json(R"({"a": [1, 2.5, 5e-324, {"b": null}], "c": "x"})");
  EXPECT_EQ(j["a"][2].get<double>(), 5e-324);
  EXPECT_TRUE(j["a"][3]["b"].is_null());
  EXPECT_EQ(j["c"], "x");
}

TEST(ParseJson, SyntaxErrorsQuoteShortExcerpts) {
  const std::string m = parse_error("[\"" + std::string(8 << 20, 'x') + "\x01\"]");
  EXPECT_NE(m.find("invalid JSON"), std::string::npos) << m;
  EXPECT_LT(m.size(), 400u);
  EXPECT_EQ(parse_error("{\"a\": tru}", DP_ERR_PARSE).find("invalid JSON"), 0u);
}

}  // namespace
