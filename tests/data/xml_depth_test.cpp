#include <gtest/gtest.h>

#include <strata/data/xml_depth.hpp>
#include <string>

namespace strata::data {
namespace {

std::string nested(int depth) {
  std::string s = "<?xml version=\"1.0\"?>\n";
  for (int i = 0; i < depth; ++i) s += "<e a=\"1\">\n";
  for (int i = 0; i < depth; ++i) s += "</e>";
  return s;
}

TEST(XmlDepth, NamesTheLineWhereNestingGoesTooDeep) {
  EXPECT_EQ(xml_too_deep_at(nested(10), 10), 0u);
  // Element k opens on line k + 1 (the declaration is line 1).
  EXPECT_EQ(xml_too_deep_at(nested(11), 10), 12u);
  EXPECT_EQ(xml_too_deep_at(nested(100000)), static_cast<std::size_t>(kMaxXmlDepth) + 2);
}

TEST(XmlDepth, SiblingsSelfClosingTagsCommentsAndQuotesDoNotNest) {
  std::string flat = "<r>";
  for (int i = 0; i < 1000; ++i) flat += "<c/><d x='a>b'></d><!-- <e><e><e> --><![CDATA[<f><f>]]>";
  flat += "</r>";
  EXPECT_EQ(xml_too_deep_at(flat, 3), 0u);
  EXPECT_EQ(xml_too_deep_at("<a><b><c>", 2), 1u);
  // Malformed or unterminated input is the parser's to report.
  EXPECT_EQ(xml_too_deep_at("<a", 0), 0u);
  EXPECT_EQ(xml_too_deep_at("<!-- never closed <a><a><a>", 1), 0u);
  EXPECT_EQ(xml_too_deep_at("", 0), 0u);
}

}  // namespace
}  // namespace strata::data
