#pragma once
// A tiny stroke font for the studio's overlays (node weights, edge ranks, the codon word): digits
// in seven-segment style, + - . and the letters M m r w. Each glyph is a few polylines drawn as
// capsules, so text needs no texture and stays sharp at any zoom. Other characters advance as spaces.

#include <span>
#include <string_view>
#include <vector>

#include <glm/vec2.hpp>

#include "systems/render/stroke_geometry.hpp"

namespace sks::render {

inline constexpr float glyph_advance = 0.85f;  // per character, in glyph heights

// The glyph's polylines in a cell 0.6 wide and 1 high, y down; empty for a space or an unknown character.
std::vector<std::vector<glm::vec2>> glyph_strokes(char c);

// Width of `text` at `height` canvas pixels.
float text_width(std::string_view text, float height);

// `text` with its top-left corner at `origin`, `height` canvas pixels high, lines `half_width` thick.
void append_text(std::string_view text, glm::vec2 origin, float height, float half_width, float feather,
                 std::vector<ShapeVertex>& out);

}  // namespace sks::render
