#include "systems/render/stroke_font.hpp"

#include <array>
#include <cstdint>

namespace sks::render {

namespace {

using Polyline = std::vector<glm::vec2>;

// Seven segments: a top, b upper right, c lower right, d bottom, e lower left, f upper left, g middle.
const std::array<Polyline, 7> segments{{
    {{0.0f, 0.0f}, {0.6f, 0.0f}},
    {{0.6f, 0.0f}, {0.6f, 0.5f}},
    {{0.6f, 0.5f}, {0.6f, 1.0f}},
    {{0.0f, 1.0f}, {0.6f, 1.0f}},
    {{0.0f, 0.5f}, {0.0f, 1.0f}},
    {{0.0f, 0.0f}, {0.0f, 0.5f}},
    {{0.0f, 0.5f}, {0.6f, 0.5f}},
}};

// Bit i lights segment i (a = bit 0).
constexpr std::array<std::uint8_t, 10> digit_segments{0x3F, 0x06, 0x5B, 0x4F, 0x66, 0x6D, 0x7D, 0x07, 0x7F, 0x6F};

std::vector<Polyline> digit(int d) {
  std::vector<Polyline> out;
  for (int s = 0; s < 7; ++s)
    if ((digit_segments[static_cast<std::size_t>(d)] >> s) & 1u) out.push_back(segments[static_cast<std::size_t>(s)]);
  return out;
}

}  // namespace

std::vector<std::vector<glm::vec2>> glyph_strokes(char c) {
  if (c >= '0' && c <= '9') return digit(c - '0');
  switch (c) {
    case '+': return {{{0.3f, 0.25f}, {0.3f, 0.75f}}, {{0.05f, 0.5f}, {0.55f, 0.5f}}};
    case '-': return {{{0.05f, 0.5f}, {0.55f, 0.5f}}};
    case '.': return {{{0.3f, 1.0f}}};
    case 'M': return {{{0.0f, 1.0f}, {0.0f, 0.0f}, {0.3f, 0.55f}, {0.6f, 0.0f}, {0.6f, 1.0f}}};
    case 'm':
      return {{{0.0f, 1.0f}, {0.0f, 0.45f}},
              {{0.0f, 0.55f}, {0.1f, 0.45f}, {0.3f, 0.45f}, {0.3f, 1.0f}},
              {{0.3f, 0.55f}, {0.4f, 0.45f}, {0.6f, 0.45f}, {0.6f, 1.0f}}};
    case 'r': return {{{0.05f, 1.0f}, {0.05f, 0.45f}}, {{0.05f, 0.65f}, {0.25f, 0.45f}, {0.55f, 0.45f}}};
    case 'w': return {{{0.0f, 0.45f}, {0.15f, 1.0f}, {0.3f, 0.6f}, {0.45f, 1.0f}, {0.6f, 0.45f}}};
    default: return {};
  }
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
