#include "systems/render/stroke_font.hpp"

#include <array>
#include <stdexcept>
#include <string>

namespace sks::render {

namespace {

using Polyline = std::vector<glm::vec2>;

// One entry per printable ASCII character from '!' (33) to '~' (126). A glyph is polylines
// separated by '|'; a point is two characters, x then y, in tenths of the glyph height: x '0'-'6'
// across the 0.6-wide cell, y '0'-'9' then 'a' (1.0, the baseline) to 'c' (descenders), y down.
// A polyline of one point is a dot. Capitals and ascenders start at 0, the x-height is 0.4.
// Digits are seven-segment (a top, b c right, d bottom, e f left, g middle), one polyline per segment,
// as the studio's node weights have always been drawn.
constexpr std::array<const char*, 94> glyph_table{{
    "30 37|3a",                                        // !
    "20 22|40 42",                                     // "
    "20 1a|50 4a|03 63|07 67",                         // #
    "62 51 11 02 04 15 55 66 68 59 19 08|30 3a",       // $
    "0a 60|00 20 22 02 00|48 68 6a 4a 48",             // %
    "6a 13 11 20 31 33 05 08 1a 3a 57 66",             // &
    "30 32",                                           // '
    "40 21 29 4a",                                     // (
    "20 41 49 2a",                                     // )
    "31 37|02 66|06 62",                               // *
    "32 38|05 65",                                     // +
    "39 3a 2b",                                        // ,
    "15 55",                                           // -
    "3a",                                              // .
    "60 0a",                                           // /
    "00 60|60 65|65 6a|0a 6a|05 0a|00 05",             // 0: a b c d e f
    "60 65|65 6a",                                     // 1: b c
    "00 60|60 65|0a 6a|05 0a|05 65",                   // 2: a b d e g
    "00 60|60 65|65 6a|0a 6a|05 65",                   // 3: a b c d g
    "60 65|65 6a|00 05|05 65",                         // 4: b c f g
    "00 60|65 6a|0a 6a|00 05|05 65",                   // 5: a c d f g
    "00 60|65 6a|0a 6a|05 0a|00 05|05 65",             // 6: a c d e f g
    "00 60|60 65|65 6a",                               // 7: a b c
    "00 60|60 65|65 6a|0a 6a|05 0a|00 05|05 65",       // 8: all
    "00 60|60 65|65 6a|0a 6a|00 05|05 65",             // 9: a b c d f g
    "33|39",                                           // :
    "33|38 39 2b",                                     // ;
    "61 05 69",                                        // <
    "03 63|07 67",                                     // =
    "01 65 09",                                        // >
    "01 10 50 61 63 35 37|3a",                         // ?
    "53 57|53 33 24 26 37 57|57 68 61 40 10 01 09 1a 5a",  // @
    "0a 30 6a|16 56",                                  // A
    "0a 00 40 51 54 45 05|45 66 69 5a 0a",             // B
    "61 50 10 01 09 1a 5a 69",                         // C
    "00 40 62 68 4a 0a 00",                            // D
    "60 00 0a 6a|05 45",                               // E
    "60 00 0a|05 45",                                  // F
    "61 50 10 01 09 1a 5a 69 66 36",                   // G
    "00 0a|60 6a|05 65",                               // H
    "10 50|30 3a|1a 5a",                               // I
    "10 60|50 59 4a 1a 08",                            // J
    "00 0a|60 06|24 6a",                               // K
    "00 0a 6a",                                        // L
    "0a 00 35 60 6a",                                  // M
    "0a 00 6a 60",                                     // N
    "10 50 61 69 5a 1a 09 01 10",                      // O
    "0a 00 50 61 64 55 05",                            // P
    "10 50 61 69 5a 1a 09 01 10|37 6a",                // Q
    "0a 00 50 61 64 55 05|35 6a",                      // R
    "61 50 10 01 04 15 55 66 69 5a 1a 09",             // S
    "00 60|30 3a",                                     // T
    "00 09 1a 5a 69 60",                               // U
    "00 3a 60",                                        // V
    "00 1a 34 5a 60",                                  // W
    "00 6a|60 0a",                                     // X
    "00 35 60|35 3a",                                  // Y
    "00 60 0a 6a",                                     // Z
    "40 20 2a 4a",                                     // [
    "00 6a",                                           // backslash
    "20 40 4a 2a",                                     // ]
    "13 30 53",                                        // ^
    "0a 6a",                                           // _
    "20 42",                                           // `
    "64 6a|65 54 14 05 09 1a 5a 69",                   // a
    "00 0a|05 14 54 65 69 5a 1a 09",                   // b
    "65 54 14 05 09 1a 5a 69",                         // c
    "60 6a|65 54 14 05 09 1a 5a 69",                   // d
    "07 67 65 54 14 05 09 1a 5a 69",                   // e
    "61 50 30 21 2a|04 54",                            // f
    "64 6b 5c 1c 0b|65 54 14 05 08 19 59 68",          // g
    "00 0a|05 14 54 65 6a",                            // h
    "32|34 3a",                                        // i
    "42|44 4b 3c 1c 0b",                               // j
    "00 0a|54 07|26 6a",                               // k
    "20 29 3a 5a",                                     // l
    "04 0a|05 14 24 35 3a|35 44 54 65 6a",             // m
    "04 0a|05 14 54 65 6a",                            // n
    "14 54 65 69 5a 1a 09 05 14",                      // o
    "04 0c|05 14 54 65 69 5a 1a 09",                   // p
    "64 6c|65 54 14 05 09 1a 5a 69",                   // q
    "04 0a|06 24 64",                                  // r
    "65 54 14 05 06 17 57 68 69 5a 1a 09",             // s
    "20 29 3a 5a|04 54",                               // t
    "04 09 1a 5a 69|64 6a",                            // u
    "04 3a 64",                                        // v
    "04 1a 36 5a 64",                                  // w
    "04 6a|64 0a",                                     // x
    "04 39|64 1c",                                     // y
    "04 64 0a 6a",                                     // z
    "40 30 21 24 15 26 29 3a 4a",                      // {
    "30 3a",                                           // |
    "20 30 41 44 55 46 49 3a 2a",                      // }
    "06 24 46 64",                                     // ~
}};

float coordinate(char c, char highest, const char* glyph) {
  if (c >= '0' && c <= '9' && c <= highest) return 0.1f * static_cast<float>(c - '0');
  if (c >= 'a' && c <= highest) return 0.1f * static_cast<float>(c - 'a' + 10);
  throw std::logic_error(std::string("stroke font: bad coordinate '") + c + "' in glyph \"" + glyph + "\"");
}

std::vector<Polyline> parse_glyph(const char* glyph) {
  std::vector<Polyline> out(1);
  for (const char* p = glyph; *p != '\0';) {
    if (*p == ' ') {
      ++p;
    } else if (*p == '|') {
      out.emplace_back();
      ++p;
    } else {
      if (p[1] == '\0') throw std::logic_error(std::string("stroke font: half a point in glyph \"") + glyph + "\"");
      out.back().push_back({coordinate(p[0], '6', glyph), coordinate(p[1], 'c', glyph)});
      p += 2;
    }
  }
  return out;
}

}  // namespace

std::vector<std::vector<glm::vec2>> glyph_strokes(char c) {
  if (c <= ' ' || c > '~') return {};
  return parse_glyph(glyph_table[static_cast<std::size_t>(c - '!')]);
}

float text_width(std::string_view text, float height) {
  if (text.empty()) return 0.0f;
  return height * (glyph_advance * static_cast<float>(text.size() - 1) + 0.6f);
}

void append_text(std::string_view text, glm::vec2 origin, float height, float half_width, float feather,
                 std::vector<ShapeVertex>& out) {
  std::vector<CentrePoint> line;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const glm::vec2 cell = origin + glm::vec2(height * glyph_advance * static_cast<float>(i), 0.0f);
    for (const std::vector<glm::vec2>& stroke : glyph_strokes(text[i])) {
      line.clear();
      for (const glm::vec2 p : stroke) line.push_back({cell + height * p, half_width});
      append_capsule_quads(line, feather, out);
    }
  }
}

}  // namespace sks::render
