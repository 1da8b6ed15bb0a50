#pragma once
// How the presentation draws its site: shaded (lit, with materials), outlined (shaded, with
// silhouette and crease lines as SketchUp draws them) or sketch (wobbly graphite lines and
// hatched shadows on paper). The style a session starts in is a view option (--style), not
// simulation state; the simulation keeps only how many times V has moved it on, so a journal
// replays the same with any starting style.

#include <cstdint>
#include <tuple>

#include "components/component_ids.hpp"

namespace sks {

enum class DrawingStyle : std::uint8_t { shaded = 0, outlined = 1, sketch = 2 };
inline constexpr int drawing_style_count = 3;

struct PresentationStyle {
  static constexpr std::uint16_t component_id = component_ids::presentation_style;
  static constexpr const char* component_name = "PresentationStyle";

  std::uint32_t steps = 0;  // V presses so far

  static constexpr auto fields() { return std::make_tuple(&PresentationStyle::steps); }
};

// The style shown: `initial` moved on by the V presses.
inline DrawingStyle shown_style(DrawingStyle initial, const PresentationStyle* style) {
  const std::uint32_t steps = style != nullptr ? style->steps : 0;
  return static_cast<DrawingStyle>((static_cast<std::uint32_t>(initial) + steps) % drawing_style_count);
}

inline const char* style_name(DrawingStyle style) {
  switch (style) {
    case DrawingStyle::outlined: return "outlined";
    case DrawingStyle::sketch: return "sketch";
    case DrawingStyle::shaded: break;
  }
  return "shaded";
}

}  // namespace sks
