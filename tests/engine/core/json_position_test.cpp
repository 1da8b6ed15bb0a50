#include "engine/core/json_position.hpp"

#include <gtest/gtest.h>

namespace sks {
namespace {

TEST(JsonPosition, NamesTheValueAByteLiesIn) {
  const std::string text = R"({"nodes": [{"name": "a,b"}, {"translation": [1, 2, 1e309]}], "x~/y": {"z": 5}})";
  EXPECT_EQ(pointer_at(text, text.find("1e309")), "/nodes/1/translation/2");
  EXPECT_EQ(pointer_at(text, text.find("5}")), "/x~0~1y/z");
  EXPECT_EQ(pointer_at(text, 0), "");
  EXPECT_EQ(pointer_at(R"({"nodes": [{"name": "x",}]})", 24), "/nodes/0") << "after a member, before the next key";
}

TEST(JsonPosition, FindsATokenOnlyWhereItStandsAlone) {
  const std::string text = R"({"a": "1e309", "b": 11e309, "c": 1e309})";
  EXPECT_EQ(find_value_token(text, "1e309"), text.rfind("1e309"));
  EXPECT_EQ(find_value_token(text, "2e309"), std::string::npos);
}

TEST(JsonPosition, ValuesAreCountedWithoutParsing) {
  EXPECT_EQ(json_value_count("5"), 1u);
  EXPECT_EQ(json_value_count(R"([1, 2, 3])"), 4u);  // the array and its three
  EXPECT_EQ(json_value_count(R"({"a,[{": [1, {"b": 2}]})"), 5u) << "commas and brackets inside strings do not count";
}

TEST(JsonPosition, ANumberBeyondADoubleIsNamedWhereItIs) {
  const std::string text = R"({"name": "1e999", "weights": [1, 1e999]})";
  EXPECT_EQ(number_overflow_fault(text, "[json.exception.out_of_range.406] number overflow parsing '1e999'"),
            "/weights/1: 1e999 is beyond the range of a number");
  EXPECT_EQ(number_overflow_fault(text, "something else"), "");
  EXPECT_EQ(json_pointer_token("a/b~c"), "a~1b~0c");
}

}  // namespace
}  // namespace sks
