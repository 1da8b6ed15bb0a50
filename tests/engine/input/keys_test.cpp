#include "engine/input/keys.hpp"

#include <gtest/gtest.h>

namespace sks::input {
namespace {

TEST(Keys, NamesMapToGlfwCodesAndBack) {
  EXPECT_EQ(key_from_name("Z"), 'Z');
  EXPECT_EQ(key_from_name("z"), 'Z');
  EXPECT_EQ(key_from_name("7"), '7');
  EXPECT_EQ(key_from_name("escape"), key::escape);
  EXPECT_EQ(key_from_name("Escape"), key::escape);
  EXPECT_EQ(key_from_name("f5"), key::f1 + 4);
  EXPECT_EQ(key_from_name("f12"), key::f1 + 11);
  for (std::int32_t code : {std::int32_t{'A'}, std::int32_t{'9'}, key::space, key::page_down, key::f1 + 2})
    EXPECT_EQ(key_from_name(key_name(code)), code) << key_name(code);
}

TEST(Keys, UnknownNamesAreRejected) {
  EXPECT_FALSE(key_from_name("").has_value());
  EXPECT_FALSE(key_from_name("ctrlz").has_value());
  EXPECT_FALSE(key_from_name("f13").has_value());
  EXPECT_FALSE(key_from_name("f0").has_value());
  EXPECT_FALSE(key_from_name("!").has_value());
}

}  // namespace
}  // namespace sks::input
