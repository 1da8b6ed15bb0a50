#include "systems/render/stroke_font.hpp"

#include <gtest/gtest.h>

namespace sks::render {
namespace {

TEST(StrokeFont, EveryPrintableAsciiCharacterHasAGlyphOrIsASpace) {
  for (char c = ' '; c <= '~'; ++c) {
    if (c == ' ') EXPECT_TRUE(glyph_strokes(c).empty());
    else EXPECT_FALSE(glyph_strokes(c).empty()) << "'" << c << "'";
  }
  for (const char c : {'\t', '\n', '\x7f', '\xe9'}) EXPECT_TRUE(glyph_strokes(c).empty()) << "advance as spaces";
}

TEST(StrokeFont, EveryGlyphStaysInItsCell) {
  for (char c = '!'; c <= '~'; ++c)
    for (const auto& line : glyph_strokes(c)) {
      EXPECT_FALSE(line.empty()) << "'" << c << "' has an empty polyline";
      for (const glm::vec2 p : line) {
        EXPECT_GE(p.x, 0.0f) << c;
        EXPECT_LE(p.x, 0.6f) << c;
        EXPECT_GE(p.y, 0.0f) << c;
        EXPECT_LE(p.y, 1.2f + 1e-6f) << c;
      }
    }
}

TEST(StrokeFont, NoTwoCharactersShareAGlyph) {
  for (char a = '!'; a <= '~'; ++a)
    for (char b = static_cast<char>(a + 1); b <= '~'; ++b) EXPECT_NE(glyph_strokes(a), glyph_strokes(b)) << a << " " << b;
}

TEST(StrokeFont, DigitsLightTheirSevenSegments) {
  EXPECT_EQ(glyph_strokes('8').size(), 7u);
  EXPECT_EQ(glyph_strokes('1').size(), 2u);
  EXPECT_EQ(glyph_strokes('0').size(), 6u);
  for (const char c : std::string("0123456789Mmrw+-"))
    for (const auto& line : glyph_strokes(c))
      for (const glm::vec2 p : line) {
        EXPECT_GE(p.x, 0.0f);
        EXPECT_LE(p.x, 0.6f);
        EXPECT_GE(p.y, 0.0f);
        EXPECT_LE(p.y, 1.0f);
      }
}

TEST(StrokeFont, TextSitsInItsBoxAtItsHeight) {
  std::vector<ShapeVertex> out;
  append_text("M+ 90", {100, 50}, 10.0f, 0.5f, 1.0f, out);
  ASSERT_FALSE(out.empty());
  const float width = text_width("M+ 90", 10.0f);
  EXPECT_FLOAT_EQ(width, 10.0f * (glyph_advance * 4.0f + 0.6f));
  for (const ShapeVertex& v : out) {
    for (const glm::vec2 p : {v.start, v.end}) {
      EXPECT_GE(p.x, 100.0f);
      EXPECT_LE(p.x, 100.0f + width);
      EXPECT_GE(p.y, 50.0f);
      EXPECT_LE(p.y, 60.0f);
    }
  }
  std::vector<ShapeVertex> spaces;
  append_text("   ", {0, 0}, 10.0f, 0.5f, 1.0f, spaces);
  EXPECT_TRUE(spaces.empty());
}

}  // namespace
}  // namespace sks::render
