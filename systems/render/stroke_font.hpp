#pragma once
// A stroke font for overlays and the presentation's HUD line: every printable ASCII character,
// digits in seven-segment style (the studio's node weights). Each glyph is a few polylines drawn
// as capsules, so text needs no texture and stays sharp at any zoom. A space, control characters
// and anything outside ASCII advance as spaces.

#include <span>
#include <string_view>
#include <vector>

#include <glm/vec2.hpp>

#include "systems/render/stroke_geometry.hpp"

namespace sks::render {

inline constexpr float glyph_advance = 0.85f;  // per character, in glyph heights

// The glyph's polylines in a cell 0.6 wide, capitals 1 high from the top, y down (descenders reach
// 1.2); empty for a space or a character without a glyph.
std::vector<std::vector<glm::vec2>> glyph_strokes(char c);

// Width of `text` at `height` canvas pixels.
float text_width(std::string_view text, float height);

// `text` with its top-left corner at `origin`, `height` canvas pixels high, lines `half_width` thick.
void append_text(std::string_view text, glm::vec2 origin, float height, float half_width, float feather,
                 std::vector<ShapeVertex>& out);

}  // namespace sks::render
