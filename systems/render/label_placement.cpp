#include "systems/render/label_placement.hpp"

#include <array>

namespace sks::render {

namespace {

// Around the anchor: right, left, below, above and the four diagonals, at growing distances.
constexpr std::array<glm::vec2, 8> directions{{{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {-1, 1}, {1, -1}, {-1, -1}}};
constexpr std::array<float, 4> distances{6.0f, 14.0f, 24.0f, 38.0f};
constexpr float gap = 1.0f;  // between two labels' boxes

}  // namespace

bool LabelPlacer::free(const Box& box) const {
  for (const Box& b : placed_)
    if (box.low.x < b.high.x + gap && b.low.x < box.high.x + gap && box.low.y < b.high.y + gap && b.low.y < box.high.y + gap)
      return false;
  return true;
}

std::optional<glm::vec2> LabelPlacer::place(glm::vec2 preferred, glm::vec2 size, glm::vec2 anchor) {
  const auto take = [&](glm::vec2 corner) -> std::optional<glm::vec2> {
    const Box box{corner, corner + size};
    if (!free(box)) return std::nullopt;
    placed_.push_back(box);
    return corner;
  };
  if (const auto at = take(preferred)) return at;
  for (const float d : distances)
    for (const glm::vec2 dir : directions) {
      // The label's near side at distance d from the anchor, centred across the direction.
      const glm::vec2 centre = anchor + dir * (d + 0.5f * glm::vec2(size.x * (dir.x != 0.0f ? 1.0f : 0.0f),
                                                                      size.y * (dir.y != 0.0f ? 1.0f : 0.0f)));
      if (const auto at = take(centre - 0.5f * size)) return at;
    }
  return std::nullopt;
}

}  // namespace sks::render
