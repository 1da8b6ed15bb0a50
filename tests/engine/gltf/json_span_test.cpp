#include "engine/gltf/json_span.hpp"

#include <gtest/gtest.h>

namespace sks::gltf {
namespace {

std::string_view at(std::string_view text, JsonSpan s) { return text.substr(s.begin, s.end - s.begin); }

TEST(JsonSpan, FindsMembersAndElementsAsWritten) {
  const std::string text = R"(  {"nodes": [ {"name": "a \"q\" b", "extras": {"z": 1.50, "a": [1, {"}": 2}]}}, 7 ], "n": null} )";
  const JsonSpan doc = document_span(text);
  EXPECT_EQ(at(text, doc).front(), '{');
  const auto nodes = find_member(text, doc, "nodes");
  ASSERT_TRUE(nodes);
  const std::vector<JsonSpan> elements = array_elements(text, *nodes);
  ASSERT_EQ(elements.size(), 2u);
  EXPECT_EQ(at(text, elements[1]), "7");
  const auto extras = find_member(text, elements[0], "extras");
  ASSERT_TRUE(extras);
  EXPECT_EQ(at(text, *extras), R"({"z": 1.50, "a": [1, {"}": 2}]})");
  EXPECT_EQ(at(text, *find_member(text, *extras, "z")), "1.50");
  EXPECT_EQ(at(text, *find_member(text, doc, "n")), "null");
  EXPECT_FALSE(find_member(text, doc, "missing"));
  const std::string twice = R"({"a": 1, "a": 2})";
  EXPECT_EQ(at(twice, *find_member(twice, document_span(twice), "a")), "2") << "the last, as the parser takes it";
  EXPECT_EQ(with_member(twice, document_span(twice), "a", "3"), R"({"a": 1, "a": 3})");
}

TEST(JsonSpan, SetsAMemberChangingNothingElse) {
  const std::string compact = R"({"a": 1, "b": {"c": 2}})";
  EXPECT_EQ(with_member(compact, document_span(compact), "a", "[3]"), R"({"a": [3], "b": {"c": 2}})");
  EXPECT_EQ(with_member(compact, document_span(compact), "d", "4"), R"({"a": 1, "b": {"c": 2}, "d": 4})");
  EXPECT_EQ(with_member("{}", {0, 2}, "d", "4"), R"({"d": 4})");
  const std::string pretty = "{\n    \"a\": 1,\n    \"b\": 2\n}";
  EXPECT_EQ(with_member(pretty, document_span(pretty), "c", "3"), "{\n    \"a\": 1,\n    \"b\": 2,\n    \"c\": 3\n}");
}

}  // namespace
}  // namespace sks::gltf
